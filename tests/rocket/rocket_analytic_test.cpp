// Issue 12 (5c): the case-17 rocket straight up with no aerodynamics over a flat Earth with
// uniform gravity and no atmosphere, against the closed-form rocket equation with gravity loss,
// piecewise over the stage-1 burn, the coast, the staging mass drop and the stage-2 burn. With
// exhaust velocity c = Isp g0 and mass flow mdot = F / c, from a phase start (t_a, m_a, v_a, h_a):
//   m = m_a - mdot tau,  v = v_a + c ln(m_a / m) - g tau,
//   h = h_a + v_a tau + c (tau + (m / mdot) ln(m / m_a)) - g tau^2 / 2.
// The constants are those of the DAVE-ML definition (twostage_prop.dml: 17 MN / 360 s and 5 MN /
// 390 s, with g0 = 9.8066 in its mass-flow formula; twostage_inertia.dml: 314 t at lift-off,
// 134 t at stage-1 burnout, 99 t after staging, 19 t at stage-2 burnout; README: 96.79 s coast).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"

#ifndef GNOMON_ROCKET_TEST_DIR
#error "GNOMON_ROCKET_TEST_DIR must be defined by the build"
#endif

namespace gnomon {
namespace {

constexpr double kG = 9.80665;
constexpr double kG0Isp = 9.8066;

struct Phase {
  double t0, m0, mdot, c;  // mdot = 0: coast
};

struct State {
  double v = 0.0, h = 0.0;
};

State propagate(const Phase& p, const State& s, double t) {
  const double tau = t - p.t0;
  if (p.mdot == 0.0) return {s.v - kG * tau, s.h + s.v * tau - 0.5 * kG * tau * tau};
  const double m = p.m0 - p.mdot * tau;
  return {s.v + p.c * std::log(p.m0 / m) - kG * tau,
          s.h + s.v * tau + p.c * (tau + (m / p.mdot) * std::log(m / p.m0)) - 0.5 * kG * tau * tau};
}

TEST(RocketAnalytic, VerticalVacuumFlightMatchesTheRocketEquation) {
  const double c1 = 360.0 * kG0Isp, c2 = 390.0 * kG0Isp;
  const double mdot1 = 17e6 / c1, mdot2 = 5e6 / c2;
  const double t1 = (314000.0 - 134000.0) / mdot1;  // stage-1 burnout
  const double ts = t1 + 96.79;                     // staging and stage-2 ignition
  const double t2 = ts + (99000.0 - 19000.0) / mdot2;
  const std::vector<Phase> phases = {{0.0, 314000.0, mdot1, c1},
                                     {t1, 134000.0, 0.0, 0.0},
                                     {ts, 99000.0, mdot2, c2},
                                     {t2, 19000.0, 0.0, 0.0}};
  std::vector<State> starts(phases.size());
  for (std::size_t i = 1; i < phases.size(); ++i) {
    starts[i] = propagate(phases[i - 1], starts[i - 1], phases[i].t0);
  }
  auto expected = [&](double t) {
    std::size_t i = 0;
    while (i + 1 < phases.size() && t >= phases[i + 1].t0) ++i;
    return propagate(phases[i], starts[i], t);
  };
  // The vehicle states at t from the same closed form: fuel used and the stage flags.
  auto vehicle_states = [&](double t) {
    const double f1 = std::min(t, t1) * mdot1;
    const double f2 = t < ts ? 0.0 : (std::min(t, t2) - ts) * mdot2;
    return std::vector<double>{f1, f2, t < t1 ? 1.0 : 0.0, t >= ts && t < t2 ? 1.0 : 0.0,
                               t >= ts ? 1.0 : 0.0};
  };

  simulator::Scenario c =
      runner::load_case(std::string(GNOMON_ROCKET_TEST_DIR) + "/analytic_vertical.case");
  const auto& cols = runner::nasa_columns();
  auto col = [&](const std::string& si) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (cols[i].si_name == si) return i;
    }
    throw std::out_of_range(si);
  };
  const std::size_t alt = col("altitudeMsl_m"), vd = col("feVelocity_m_s_Z");
  const models::VehicleRunState state = c.vehicle->make_run_state(c.vehicle_parameters);
  double worst_h = 0.0, worst_v = 0.0;
  std::size_t rows = 0;
  const auto summary = simulator::run(c, [&](std::span<const double> row) {
    const double t = row[0];
    ++rows;
    if (t < 1.0) return;
    const State e = expected(t);
    // The altitude column is the CM's: the body point that the equations follow plus the CM's
    // shift along body x (up), which the inertia model gives for these fuel states.
    const auto x = vehicle_states(t);
    const double shift = c.vehicle->cm_shift_body_m(std::span<const double>(x), state).x();
    worst_h = std::max(worst_h, std::abs((row[alt] - shift) / e.h - 1.0));
    worst_v = std::max(worst_v, std::abs(-row[vd] / e.v - 1.0));
  });
  ASSERT_EQ(summary.result.log.size(), 3u);
  EXPECT_NEAR(summary.result.log[0].t, t1, 1e-9);
  EXPECT_NEAR(summary.result.log[1].t, ts, 1e-9);
  EXPECT_NEAR(summary.result.log[2].t, t2, 1e-9);
  EXPECT_EQ(rows, 2001u);
  std::printf("  worst relative error from t = 1 s: altitude %.3e, speed %.3e; at 200 s %.3f m\n",
              worst_h, worst_v, expected(200.0).h);
  EXPECT_LE(worst_h, 1e-8);
  EXPECT_LE(worst_v, 1e-8);
}

}  // namespace
}  // namespace gnomon
