// Observed orders from the convergence study: Dormand-Prince 5(4) and Radau IIA are fifth
// order, so halving a fixed step must cut the error about 32-fold on a smooth case.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "studies/convergence.hpp"

namespace gnomon::harness {
namespace {

simulator::Scenario factory(const std::string& id, solvers::Method m) {
  simulator::Scenario c = runner::load_case(id);
  c.solver.method = m;
  return c;
}

const ColumnConvergence& column(const ConvergenceStudy& s, const std::string& name) {
  for (const auto& c : s.columns) {
    if (c.column == name) return c;
  }
  throw std::runtime_error("no column " + name);
}

// The cannonball (case 9) is launched at 1414 ft/s, so its right-hand side is smooth from t = 0.
// (A case dropped from rest is not: |v| is not differentiable at v = 0, which costs a fixed-step
// method its order in the first step.)
TEST(Convergence, DormandPrinceIsFifthOrderOnTheCannonball) {
  const auto s = run_convergence(factory("atmos_09", solvers::Method::arkode_erk),
                                 Sweep::fixed_step, {0.4, 1.6, 0.8, 0.2}, {"altitudeMsl_ft"});
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs.front().value, 1.6);  // sorted coarse to fine
  const auto& alt = column(s, "altitudeMsl_ft");
  // Orders from (1.6, 0.8) and (0.8, 0.4); (0.4, 0.2) measures 0.4 against the finest itself.
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(alt.order[static_cast<std::size_t>(i)], 5.0, 0.5) << "pair " << i;
  }
  EXPECT_TRUE(std::isnan(alt.order.back()));
  EXPECT_GT(alt.finest_max[0], alt.finest_max[1]);
  // Every run is far inside the participants' spread of the finest: converged from the start.
  EXPECT_EQ(alt.coarsest_converged, 0);
  // The NASA median is about 0.9 ft away whatever the step: a model difference, not step error.
  EXPECT_GT(alt.median_max[0], 0.1);
}

TEST(Convergence, RadauIIAIsFifthOrderOnTheTumblingBrick) {
  const auto s = run_convergence(factory("atmos_02", solvers::Method::radau5), Sweep::fixed_step,
                                 {0.8, 0.4, 0.2, 0.1}, {"eulerAngle_deg_Pitch"});
  const auto& pitch = column(s, "eulerAngle_deg_Pitch");
  EXPECT_NEAR(pitch.order[0], 5.0, 0.7);
  EXPECT_NEAR(pitch.order[1], 5.0, 0.7);
}

TEST(Convergence, DefaultColumnsAreTheKeyColumns) {
  const auto s = run_convergence(factory("atmos_01", solvers::Method::cvode_bdf), Sweep::tolerance,
                                 {1e-6, 1e-9}, {});
  ASSERT_FALSE(s.columns.empty());
  EXPECT_EQ(s.columns.front().column, "altitudeMsl_ft");
  EXPECT_EQ(s.runs.back().value, 1e-9);
}

TEST(Convergence, RejectsBadRequests) {
  const auto bdf = factory("atmos_01", solvers::Method::cvode_bdf);
  EXPECT_THROW(run_convergence(bdf, Sweep::fixed_step, {0.2, 0.1}, {}), std::invalid_argument);
  const auto erk = factory("atmos_01", solvers::Method::arkode_erk);
  EXPECT_THROW(run_convergence(erk, Sweep::fixed_step, {0.2}, {}), std::invalid_argument);
  EXPECT_THROW(run_convergence(erk, Sweep::fixed_step, {0.2, 0.2}, {}), std::invalid_argument);
  EXPECT_THROW(run_convergence(erk, Sweep::fixed_step, {0.2, 0.1}, {"nonsense"}),
               std::invalid_argument);
}

TEST(Convergence, ObservedOrder) {
  EXPECT_NEAR(observed_order(32.0, 1.0, 0.2, 0.1), 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(observed_order(0.0, 1.0, 0.2, 0.1)));
  EXPECT_TRUE(std::isnan(observed_order(1.0, std::nan(""), 0.2, 0.1)));
}

}  // namespace
}  // namespace gnomon::harness
