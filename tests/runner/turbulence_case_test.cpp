// Turbulence in a whole case (cases/examples/f16_turbulence.case): its states are part of the state
// the solvers and the exact Jacobian see, and the held noise makes the trajectory a property of the
// case rather than of the integrator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "tests/support/count_allocations.hpp"

namespace gnomon::runner {
namespace {

struct Flown {
  simulator::Scenario c;
  std::vector<double> y;
  double t = 0.0;
};

Flown fly(double seconds, solvers::Method method = solvers::Method::cvode_bdf) {
  Flown f{load_case(data_dir() + "/cases/examples/f16_turbulence.case"), {}, 0.0};
  f.c.end_time_s = seconds;
  f.c.solver.method = method;
  const auto run = simulator::run(f.c, [](std::span<const double>) {});
  f.y = run.result.y_final;
  f.t = run.result.t_final;
  return f;
}

TEST(TurbulenceCase, StateCarriesTheFilterAndNoise) {
  const Flown f = fly(0.35);
  const std::size_t first = eom::kRigidBodyStates + f.c.vehicle->num_vehicle_states();
  ASSERT_EQ(f.y.size(), first + environment::kTurbulenceStates);
  // The held noise at 0.35 s is sample 3 (10 Hz), exactly as the generator gives it.
  std::vector<double> sample(3);
  environment::dryden_noise_sample(f.c.environment.turbulence, 3, sample);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(f.y[first + environment::kGustNoise + k], sample[k]);
}

// AD against central differences, every entry: the filter rows depend on the airspeed (so on
// position and velocity) and the rigid body on the filter states through the air data.
TEST(TurbulenceCase, ExactJacobianMatchesFiniteDifferences) {
  const Flown f = fly(1.0);
  const models::VehicleRunState state = f.c.vehicle->make_run_state(f.c.vehicle_parameters);
  const solvers::OdeSystem sys = simulator::make_system(f.c.environment, f.c.vehicle, state);
  Eigen::MatrixXd jac;
  ASSERT_EQ(sys.jacobian(f.t, f.y, jac), 0);
  const std::size_t n = f.y.size();
  const std::size_t first = n - environment::kTurbulenceStates;
  std::vector<double> yp = f.y, ym = f.y, fp(n), fm(n);
  double coupling = 0.0;  // |d(v')/d(gust states)|: the gusts must move the aircraft
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(std::abs(f.y[j]), 1.0);
    yp[j] = f.y[j] + h;
    ym[j] = f.y[j] - h;
    sys.rhs(f.t, yp, fp);
    sys.rhs(f.t, ym, fm);
    yp[j] = ym[j] = f.y[j];
    for (std::size_t i = 0; i < n; ++i) {
      // Only what involves turbulence is new here; the rest has its own tests.
      if (i < first && j < first) continue;
      const double fd = (fp[i] - fm[i]) / (2.0 * h);
      const double ad = jac(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      // 1e-5: central differences of the F-16's piecewise-linear tables lose a few digits
      // where a perturbation crosses a breakpoint.
      EXPECT_NEAR(ad, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "row " << i << " col " << j;
      if (i >= eom::kVelocity && i < eom::kVelocity + 3 && j >= first) {
        coupling = std::max(coupling, std::abs(ad));
      }
    }
  }
  EXPECT_GT(coupling, 1e-3);
}

// Explicit Runge-Kutta and BDF take entirely different steps; with the noise held between
// events both integrate the same piecewise-smooth system, so they agree to their tolerances.
TEST(TurbulenceCase, TrajectoryDoesNotDependOnTheIntegrator) {
  const Flown bdf = fly(5.0, solvers::Method::cvode_bdf);
  const Flown erk = fly(5.0, solvers::Method::arkode_erk);
  ASSERT_EQ(bdf.y.size(), erk.y.size());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(bdf.y[i], erk.y[i], 1e-4) << i;  // m
  for (std::size_t i = 3; i < 6; ++i) EXPECT_NEAR(bdf.y[i], erk.y[i], 1e-6) << i;  // m/s
  for (std::size_t i = 6; i < 13; ++i) EXPECT_NEAR(bdf.y[i], erk.y[i], 1e-7) << i;
}

// With turbulence, an atmosphere table and a wind table all at once, a right-hand side still
// allocates nothing: every lookup is a search in vectors built when the case was loaded.
TEST(TurbulenceCase, RightHandSideWithTablesAllocatesNothing) {
  Flown f = fly(1.0);
  auto table = std::make_shared<environment::AtmosphereTable>();
  auto wind = std::make_shared<environment::WindTable>();
  for (double z = 0.0; z <= 20000.0; z += 1000.0) {
    const auto s = environment::us1976(z);
    table->altitude_m.push_back(z);
    table->temperature_K.push_back(s.temperature_K);
    table->log_pressure.push_back(std::log(s.pressure_Pa));
    table->log_density.push_back(std::log(s.density_kg_m3));
    wind->altitude_m.push_back(z);
    wind->ned_m_s.emplace_back(0.0, 0.001 * z, 0.0);
  }
  f.c.environment.atmosphere.model = environment::AtmosphereModel::table;
  f.c.environment.atmosphere.table = table;
  f.c.environment.wind.table = wind;
  const models::VehicleRunState state = f.c.vehicle->make_run_state(f.c.vehicle_parameters);
  const solvers::OdeSystem sys = simulator::make_system(f.c.environment, f.c.vehicle, state);
  std::vector<double> ydot(f.y.size());
  ASSERT_EQ(sys.rhs(f.t, f.y, ydot), 0);  // warm up
  const long before = test::allocations();
  for (int k = 0; k < 10; ++k) sys.rhs(f.t + 0.001 * k, f.y, ydot);
  EXPECT_EQ(test::allocations() - before, 0);
}

}  // namespace
}  // namespace gnomon::runner
