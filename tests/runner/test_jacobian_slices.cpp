// The exact Jacobian of make_system is taken in slices of at most kMaxDerivatives columns, so a
// state wider than the AD type still gets every column. A vehicle with 40 states of its own
// (53 in all, two slices) whose rates are a known linear chain checks each entry.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "apps/runner/simulation.hpp"
#include "models/eom/initial_state.hpp"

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
  const std::vector<double> y = eom::initial_state(ic, *vehicle);
  ASSERT_EQ(y.size(), eom::kRigidBodyStates + kOwnStates);

  const solvers::OdeSystem sys = make_system(eom::Environment{}, vehicle);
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
