// Case 17's discrete events through the whole runner: stage-1 burnout found by root finding,
// staging and stage-2 ignition exactly 96.79 s later, stage-2 burnout by root finding, with the
// masses around each, for every integrator.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "simulator/output_columns.hpp"
#include "tests/rocket/rocket_run.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::rocket_test {
namespace {

// Burn times from the prop and inertia models: 180 t at 17 MN / (360 s * 9.8066 m/s^2), 80 t at
// 5 MN / (390 s * 9.8066 m/s^2).
const double kBurnout1 = 180000.0 / (17e6 / (360.0 * 9.8066));
const double kStaging = kBurnout1 + 96.79;
const double kBurnout2 = kStaging + 80000.0 / (5e6 / (390.0 * 9.8066));

std::pair<double, double> mass_change(const std::string& note) {
  const auto at = note.find("mass ");
  double a = -1, b = -1;
  if (at == std::string::npos ||
      std::sscanf(note.c_str() + at, "mass %lf -> %lf kg", &a, &b) != 2) {
    ADD_FAILURE() << "no mass change in note: " << note;
  }
  return {a, b};
}

void expect_events(const CaseRun& r) {
  ASSERT_EQ(r.log.size(), 3u);
  EXPECT_EQ(r.log[0].name, "stage1_burnout");
  EXPECT_EQ(r.log[1].name, "staging_stage2_ignition");
  EXPECT_EQ(r.log[2].name, "stage2_burnout");
  // Issue 12, item 5(a): the event times from the mass-flow arithmetic, to 1e-9 s.
  EXPECT_NEAR(r.log[0].t, kBurnout1, 1e-9);
  EXPECT_NEAR(r.log[1].t, kStaging, 1e-9);
  EXPECT_NEAR(r.log[2].t, kBurnout2, 1e-9);
  // The figures, these cut to five decimals (195.3636358 appears as 195.36363).
  EXPECT_NEAR(r.log[0].t, 37.38045, 1e-5);
  EXPECT_NEAR(r.log[1].t, 134.17045, 1e-5);
  EXPECT_NEAR(r.log[2].t, 195.36363, 1e-5);

  auto m = mass_change(r.log[0].note);
  EXPECT_NEAR(m.first, 134000.0, 1e-6);  // root finding lands within rounding of empty
  EXPECT_EQ(m.second, 134000.0);         // stage 1 is kept through the coast
  m = mass_change(r.log[1].note);
  EXPECT_EQ(m.first, 134000.0);
  EXPECT_EQ(m.second, 99000.0);  // the 35 t stage-1 dry mass goes at staging
  m = mass_change(r.log[2].note);
  EXPECT_NEAR(m.first, 19000.0, 1e-6);
  EXPECT_EQ(m.second, 19000.0);
}

// The mass the equations used, from the vehicle's extra output column.
double mass_kg(const CaseRun& r, long k) {
  return r.rows.at(k)[runner::nasa_columns().size()];
}

TEST(RocketEvents, DaveMlCaseTimesAndMasses) {
  const CaseRun r = run("atmos_17");
  expect_events(r);
  const double mdot1 = 17e6 / (360.0 * 9.8066), mdot2 = 5e6 / (390.0 * 9.8066);
  EXPECT_NEAR(mass_kg(r, 200), 314000.0 - 20.0 * mdot1, 1e-6);  // t = 20 s
  EXPECT_EQ(mass_kg(r, 374), 134000.0);
  EXPECT_EQ(mass_kg(r, 1341), 134000.0);
  EXPECT_NEAR(mass_kg(r, 1500), 99000.0 - (150.0 - kStaging) * mdot2, 1e-6);
  EXPECT_EQ(mass_kg(r, 1954), 19000.0);
  EXPECT_EQ(mass_kg(r, 2000), 19000.0);
}

// A run whose inertia model carries an offset of the stage-1 capacity (as --set, a Monte Carlo
// sample or a sensitivity's perturbed scenario gives it) burns out when that much is used: the
// run loop's events read the model through the run's perturbation. Staging keeps its coast, and
// the burnout's mass is what the offset model computes for an empty stage 1.
TEST(RocketEvents, AnOffsetFuelCapacityMovesTheBurnout) {
  const double mdot1 = 17e6 / (360.0 * 9.8066);
  const simulator::Scenario sc = runner::build_scenario(
      runner::parse_case("atmos_17", {{"twostage_inertia:stg1maxFuel", "-1000"}}));
  const auto summary = simulator::run(sc, [](std::span<const double>) {});
  const auto& log = summary.result.log;
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0].name, "stage1_burnout");
  EXPECT_NEAR(log[0].t, 179000.0 / mdot1, 1e-9);
  EXPECT_NEAR(log[1].t, 179000.0 / mdot1 + 96.79, 1e-9);
  EXPECT_NE(log[0].note.find("stage1_fuel_used 179000 -> 179000"), std::string::npos)
      << log[0].note;
  const auto m = mass_change(log[0].note);
  EXPECT_NEAR(m.first, 135000.0, 1e-6);
}

class RocketEachSolver : public ::testing::TestWithParam<solvers::Method> {};

// Every method finds the same events at the same times (the final state is compared across
// methods and tolerances in test_rocket_convergence).
TEST_P(RocketEachSolver, Events) {
  expect_events(run("atmos_17", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Rocket, RocketEachSolver, ::testing::ValuesIn(test::all_methods()),
                         [](const auto& param_info) {
                           return test::method_test_name(param_info.param);
                         });

}  // namespace
}  // namespace gnomon::rocket_test
