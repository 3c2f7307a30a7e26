// The exact Jacobian of make_system is taken in slices of at most kMaxDerivatives columns, so a
// state wider than the AD type still gets every column. A vehicle with 40 states of its own
// (53 in all, two slices) whose rates are a known linear chain checks each entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "models/eom/initial_state.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace gnomon::runner {
namespace {

constexpr std::size_t kOwnStates = 40;

// x_i' = -(i + 1) x_i + x_{i-1}: each row has two entries whose values name their place.
class Chain : public models::VehicleBase<Chain> {
 public:
  std::string name() const override { return "chain"; }
  std::size_t num_vehicle_states() const override { return kOwnStates; }
  std::vector<double> initial_vehicle_states() const override {
    std::vector<double> x(kOwnStates);
    for (std::size_t i = 0; i < kOwnStates; ++i) x[i] = 1.0 + 0.1 * static_cast<double>(i);
    return x;
  }

  template <class T>
  void compute(const models::FlightCondition<T>& fc, models::VehicleLoads<T>& out) const {
    const auto& x = fc.vehicle_states;
    out.mass_kg = T(1.0) + 0.0 * x[0];
    out.inertia_kg_m2 = Mat3<T>::Identity();
    for (std::size_t i = 0; i < kOwnStates; ++i) {
      out.vehicle_state_rates[i] = -static_cast<double>(i + 1) * x[i];
      if (i > 0) out.vehicle_state_rates[i] += x[i - 1];
    }
  }
};

TEST(JacobianSlices, WiderThanTheAdTypeGetsEveryColumn) {
  static_assert(eom::kRigidBodyStates + kOwnStates > kMaxDerivatives);
  auto vehicle = std::make_shared<Chain>();
  eom::InitialCondition ic;
  ic.altitude_m = 1000.0;
  const std::vector<double> y = eom::initial_state(ic, *vehicle, eom::Environment{});
  ASSERT_EQ(y.size(), eom::kRigidBodyStates + kOwnStates);

  const models::VehicleRunState state = vehicle->make_run_state();
  const solvers::OdeSystem sys = simulator::make_system(eom::Environment{}, vehicle, state);
  Eigen::MatrixXd jac;
  ASSERT_EQ(sys.jacobian(0.0, y, jac), 0);
  ASSERT_EQ(jac.rows(), static_cast<Eigen::Index>(y.size()));
  ASSERT_EQ(jac.cols(), static_cast<Eigen::Index>(y.size()));

  const auto base = static_cast<Eigen::Index>(eom::kRigidBodyStates);
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(kOwnStates); ++i) {
    for (Eigen::Index j = 0; j < jac.cols(); ++j) {
      double expected = 0.0;
      if (j == base + i) expected = -static_cast<double>(i + 1);
      if (i > 0 && j == base + i - 1) expected = 1.0;
      ASSERT_EQ(jac(base + i, j), expected) << "row " << base + i << ", column " << j;
    }
  }
  // r' = v in the rigid-body rows, whichever slice the column falls in.
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_EQ(jac(static_cast<Eigen::Index>(eom::kPosition) + k,
                  static_cast<Eigen::Index>(eom::kVelocity) + k),
              1.0);
  }
}

}  // namespace
}  // namespace gnomon::runner

namespace gnomon::runner {
namespace {

// The structure make_system declares (KLU's pattern, the colouring of finite differences) must
// hold every entry the exact Jacobian can have: checked for every bundled case after 1 s of its
// own flight, when the aerodynamics, the control laws and a rocket's burn are all active.
TEST(SystemJacobian, DeclaredStructureCoversEveryNonzero) {
  for (const auto& [id, title] : bundled_cases()) {
    SCOPED_TRACE(id);
    simulator::Scenario flight = load_case(id);
    flight.end_time_s = std::min(1.0, flight.end_time_s);
    const auto run = simulator::run(flight, [](std::span<const double>) {});
    const simulator::Scenario c = load_case(id);
    const models::VehicleRunState state = c.vehicle->make_run_state(c.vehicle_parameters);
    const solvers::OdeSystem sys = simulator::make_system(c.environment, c.vehicle, state);
    Eigen::MatrixXd jac;
    ASSERT_EQ(sys.jacobian(run.result.t_final, run.result.y_final, jac), 0);
    Eigen::MatrixXi declared = Eigen::MatrixXi::Zero(jac.rows(), jac.cols());
    for (const auto& [row, col] : sys.sparsity) declared(row, col) = 1;
    int outside = 0;
    for (Eigen::Index i = 0; i < jac.rows(); ++i) {
      for (Eigen::Index j = 0; j < jac.cols(); ++j) {
        if (jac(i, j) != 0.0 && declared(i, j) == 0) {
          ++outside;
          ADD_FAILURE() << "d(ydot " << i << ")/d(y " << j << ") = " << jac(i, j)
                        << " is outside the declared structure";
        }
      }
    }
    EXPECT_EQ(outside, 0);
  }
}

}  // namespace
}  // namespace gnomon::runner
