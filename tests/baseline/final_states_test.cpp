// A refactor must not change results: every bundled case's final output row and its r per
// column against tests/baseline/final_states.csv, captured by scripts/capture_baseline.sh from
// the code before the refactor (regenerate it there, e.g. `--rev main`, when case files change
// on purpose). The final state to 1e-12 relative; r to max(1e-12 r, 1e-12), since r values near
// 1e-9 are pure noise and a relative bound alone would mean nothing there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "scenario/validate_case.hpp"
#include "validation/compare.hpp"

namespace gnomon::runner {
namespace {

// case -> quantity -> value ("r:COLUMN" for an r).
using Baseline = std::map<std::string, std::map<std::string, double>>;

Baseline read_baseline() {
  std::ifstream in(GNOMON_BASELINE_CSV);
  if (!in) throw std::runtime_error(std::string(GNOMON_BASELINE_CSV) + ": cannot open");
  Baseline b;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string id, quantity, value;
    std::getline(ss, id, ',');
    std::getline(ss, quantity, ',');
    std::getline(ss, value);
    b[id][quantity] = std::stod(value);
  }
  return b;
}

const Baseline& baseline() {
  static const Baseline b = read_baseline();
  return b;
}

std::vector<std::string> baseline_cases() {
  std::vector<std::string> ids;
  for (const auto& [id, values] : baseline()) ids.push_back(id);
  return ids;
}

TEST(Baseline, CoversEveryBundledCase) {
  auto all = bundled_cases();
  for (const auto& example : example_cases()) all.push_back(example);
  for (const auto& [id, title] : all) {
    EXPECT_TRUE(baseline().count(id))
        << id << " is not in " << GNOMON_BASELINE_CSV << " (run scripts/capture_baseline.sh)";
  }
}

class FinalState : public ::testing::TestWithParam<std::string> {};

TEST_P(FinalState, MatchesTheBaseline) {
  const std::string& id = GetParam();
  const auto& expected = baseline().at(id);
  const simulator::Scenario sc = load_case(id);
  const validation::Table ours = run_to_table(sc);
  int finals = 0, rs = 0;
  for (std::size_t i = 0; i < ours.names.size(); ++i) {
    const auto it = expected.find(ours.names[i]);
    ASSERT_NE(it, expected.end()) << ours.names[i] << " is not in the baseline";
    const double want = it->second, got = ours.columns[i].back();
    EXPECT_LE(std::abs(got - want), 1e-12 * std::max(std::abs(want), std::abs(got)))
        << ours.names[i] << ": " << got << " against " << want;
    ++finals;
  }
  std::size_t expected_finals = 0;
  for (const auto& [q, v] : expected) expected_finals += q.starts_with("r:") ? 0 : 1;
  EXPECT_EQ(static_cast<std::size_t>(finals), expected_finals) << "output columns changed";

  // The examples (cases/examples/) have no participants, so no r.
  bool is_example = false;
  for (const auto& [example, title] : example_cases()) is_example = is_example || example == id;
  if (is_example) return;
  const validation::Report report =
      validation::compare(sc.reference_id, ours, participants(sc.reference_id));
  for (const auto& col : report.columns) {
    const auto it = expected.find("r:" + col.column);
    if (std::isnan(col.r)) {
      EXPECT_EQ(it, expected.end()) << col.column << ": r is NaN, the baseline has one";
      continue;
    }
    ASSERT_NE(it, expected.end()) << "r of " << col.column << " is not in the baseline";
    EXPECT_LE(std::abs(col.r - it->second), std::max(1e-12 * std::abs(it->second), 1e-12))
        << "r of " << col.column << ": " << col.r << " against " << it->second;
    ++rs;
  }
  std::size_t expected_rs = 0;
  for (const auto& [q, v] : expected) expected_rs += q.starts_with("r:") ? 1 : 0;
  EXPECT_EQ(static_cast<std::size_t>(rs), expected_rs) << "compared columns changed";
}

INSTANTIATE_TEST_SUITE_P(Cases, FinalState, ::testing::ValuesIn(baseline_cases()),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace gnomon::runner
