// The rows a run keeps must not change its integration: the final state of a case is the same
// to the last bit whether it writes a row every 0.1 s, every 1 s, or none at all. Monte Carlo
// summaries and runs without output rely on it.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {

struct Outcome {
  std::vector<double> y_final;
  std::vector<std::vector<double>> rows;
};

// output_interval_s 1e9 is far beyond every case's end: only the row at t = 0 exists, and
// keep_rows = false drops even that one.
Outcome fly(const std::string& id, solvers::Method method, double output_interval_s,
            bool keep_rows) {
  simulator::Scenario c = load_case(id);
  c.solver.method = method;
  c.output_interval_s = output_interval_s;
  Outcome out;
  const simulator::RunSummary s = simulator::run(c, [&](std::span<const double> row) {
    if (keep_rows) out.rows.emplace_back(row.begin(), row.end());
  });
  out.y_final = s.result.y_final;
  return out;
}

// Bitwise, so that -0.0 against 0.0 or any last-bit difference fails.
void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << "component " << i << ": " << a[i] << " against " << b[i];
  }
}

class OutputGrid : public ::testing::TestWithParam<std::tuple<std::string, solvers::Method>> {};

TEST_P(OutputGrid, FinalStateIsBitIdenticalWhateverRowsAreKept) {
  const auto& [id, method] = GetParam();
  const Outcome fine = fly(id, method, 0.1, true);
  const Outcome coarse = fly(id, method, 1.0, true);
  const Outcome none = fly(id, method, 1e9, false);
  ASSERT_TRUE(none.rows.empty());
  expect_same_bits(fine.y_final, coarse.y_final);
  expect_same_bits(fine.y_final, none.y_final);
  // The rows both grids share (every whole second) come from the same steps too.
  ASSERT_GT(coarse.rows.size(), 10u);
  for (std::size_t k = 0; k < coarse.rows.size(); ++k) {
    SCOPED_TRACE("t = " + std::to_string(k) + " s");
    expect_same_bits(coarse.rows[k], fine.rows[10 * k]);
  }
}

// 13.1: the closed-loop F-16 with its altitude-command time event; 17: the rocket, whose
// burnouts are state events located by root finding.
INSTANTIATE_TEST_SUITE_P(Cases, OutputGrid,
                         ::testing::Combine(::testing::Values("atmos_13p1", "atmos_17"),
                                            ::testing::ValuesIn(test::all_methods())),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  test::method_test_name(std::get<1>(param_info.param));
                         });

}  // namespace
}  // namespace gnomon::runner
