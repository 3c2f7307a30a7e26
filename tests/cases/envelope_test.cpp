// The acceptance bar: each case, run at its default settings (and with each integrator where
// the issue asks for it), lies inside the spread of NASA's participants on every key column.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <tuple>

#include "scenario/validate_case.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {

std::string describe(const validation::Report& r) {
  std::ostringstream os;
  validation::print_report(os, r);
  return os.str();
}

void expect_inside(const std::string& id, std::optional<solvers::Method> method = {}) {
  simulator::Scenario c = load_case(id);
  if (method) c.solver.method = *method;
  simulator::RunSummary summary;
  const validation::Table ours = run_to_table(c, &summary);
  const validation::Report r =
      validation::compare(c.reference_id, ours, participants(c.reference_id));
  EXPECT_TRUE(r.inside()) << describe(r);
  EXPECT_LE(r.max_key_r(), 1.0);
  // The DAE keeps the quaternion on the unit sphere by construction, not by luck.
  if (c.solver.method == solvers::Method::ida) {
    EXPECT_LE(summary.result.stats.max_quaternion_norm_error, 1e-10);
  }
}

class DefaultSolver : public ::testing::TestWithParam<std::string> {};

TEST_P(DefaultSolver, InsideEnvelope) {
  expect_inside(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cases, DefaultSolver,
                         ::testing::Values("atmos_01", "atmos_02", "atmos_03", "atmos_06",
                                           "atmos_07", "atmos_08", "atmos_09", "atmos_10"),
                         [](const auto& param_info) { return param_info.param; });

// Every integrator at its default settings on the cases that exercise translation, rotation,
// drag and a launch from the ground.
class EachSolver : public ::testing::TestWithParam<std::tuple<std::string, solvers::Method>> {};

TEST_P(EachSolver, InsideEnvelope) {
  expect_inside(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Cases, EachSolver,
                         ::testing::Combine(::testing::Values("atmos_01", "atmos_02", "atmos_06",
                                                              "atmos_09"),
                                            ::testing::ValuesIn(test::all_methods())),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  test::method_test_name(std::get<1>(param_info.param));
                         });

}  // namespace
}  // namespace gnomon::runner
