// The slow sweep (CTest label `slow`, left out of CI): every bundled case with an envelope, with
// every integrator at its defaults and CVODE-BDF over a range of tolerances, gets the verdict it
// gets at its defaults, outside on the same key columns: the verdict belongs to the model, not to
// the integrator or the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "scenario/validate_case.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {

std::vector<std::string> cases_with_envelope() {
  std::vector<std::string> ids;
  for (const auto& [id, title] : bundled_cases()) {
    if (participants(load_case(id).reference_id).size() >= 2) ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> outside_key_columns(const validation::Report& r) {
  std::vector<std::string> out;
  for (const auto& c : r.columns) {
    if (r.judged(c) && !(c.r <= 1.0)) out.push_back(c.column);
  }
  return out;
}

const std::vector<std::string>& default_outside(const std::string& id) {
  static std::map<std::string, std::vector<std::string>> cache;
  auto it = cache.find(id);
  if (it == cache.end()) {
    simulator::Scenario c = load_case(id);
    it = cache.emplace(id, outside_key_columns(validate_case(c))).first;
  }
  return it->second;
}

void expect_default_verdict(simulator::Scenario& c) {
  const validation::Report r = validate_case(c);
  std::ostringstream os;
  validation::print_report(os, r);
  EXPECT_EQ(outside_key_columns(r), default_outside(c.id)) << os.str();
}

class EverySolver : public ::testing::TestWithParam<std::tuple<std::string, solvers::Method>> {};

TEST_P(EverySolver, DefaultVerdict) {
  simulator::Scenario c = load_case(std::get<0>(GetParam()));
  c.solver.method = std::get<1>(GetParam());
  expect_default_verdict(c);
}

INSTANTIATE_TEST_SUITE_P(Sweep, EverySolver,
                         ::testing::Combine(::testing::ValuesIn(cases_with_envelope()),
                                            ::testing::ValuesIn(test::all_methods())),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  test::method_test_name(std::get<1>(param_info.param));
                         });

class Tolerance : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

// A decade either side of the default rtol (1e-12) every case keeps its verdict: the default is
// not a knife edge. (At 1e-10 the sphere cases 1 and 6 leave the envelope: their participants
// agree on altitude to a few thousandths of a foot.)
TEST_P(Tolerance, DefaultVerdict) {
  simulator::Scenario c = load_case(std::get<0>(GetParam()));
  c.solver.rtol = std::get<1>(GetParam());
  expect_default_verdict(c);
}

INSTANTIATE_TEST_SUITE_P(Sweep, Tolerance,
                         ::testing::Combine(::testing::ValuesIn(cases_with_envelope()),
                                            ::testing::Values(1e-11, 1e-13)),
                         [](const auto& param_info) {
                           std::ostringstream os;
                           os << std::get<0>(param_info.param) << "_rtol_"
                              << std::get<1>(param_info.param);
                           std::string n = os.str();
                           std::replace(n.begin(), n.end(), '-', 'm');
                           std::replace(n.begin(), n.end(), '.', 'p');
                           return n;
                         });

}  // namespace
}  // namespace gnomon::runner
