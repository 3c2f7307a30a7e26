// One scenario, loaded once, run many times: sequentially and in eight threads at once, every
// run gives the same rows, final state and event log, bit for bit. This is what Monte Carlo in
// threads relies on; it fails if a run leaves anything behind in the vehicle or the scenario
// (a command event that changed the vehicle, a shared work vector). Run under ThreadSanitizer
// too (docs/architecture.md says how), where a shared write is reported even if the numbers
// happen to agree.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace gnomon::simulator {
namespace {

struct Outcome {
  std::vector<double> rows;  // every output row, flattened
  std::vector<double> y_final;
  std::vector<std::string> log;  // "t name note"
  std::string error;
};

Outcome run_once(const Scenario& sc) {
  Outcome out;
  try {
    const RunSummary s = run(sc, [&](std::span<const double> row) {
      out.rows.insert(out.rows.end(), row.begin(), row.end());
    });
    out.y_final = s.result.y_final;
    for (const auto& e : s.result.log) {
      out.log.push_back(std::to_string(e.t) + " " + e.name + " " + e.note);
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

// Bitwise, so -0.0 against 0.0 or two different NaNs count as differences.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_identical(const Outcome& reference, const Outcome& other, const std::string& what) {
  EXPECT_EQ(other.error, "") << what;
  EXPECT_TRUE(same_bits(reference.rows, other.rows)) << what << ": rows differ";
  EXPECT_TRUE(same_bits(reference.y_final, other.y_final)) << what << ": final state differs";
  EXPECT_EQ(reference.log, other.log) << what;
}

class OneScenario : public ::testing::TestWithParam<std::string> {};

// Case 13.1 has command events (an altitude step) and an F-16 with trim feed-forwards; case 17
// has vehicle events (burnout, staging) and a cache of the inertia model.
TEST_P(OneScenario, SequentialRunsAreBitIdentical) {
  const Scenario sc = runner::load_case(GetParam());
  const Outcome first = run_once(sc);
  ASSERT_EQ(first.error, "");
  ASSERT_FALSE(first.rows.empty());
  ASSERT_FALSE(first.log.empty()) << "the case should exercise events";
  for (int k = 1; k < 3; ++k)
    expect_identical(first, run_once(sc), "sequential run " + std::to_string(k));
}

TEST_P(OneScenario, EightConcurrentRunsMatchTheSequentialOne) {
  const Scenario sc = runner::load_case(GetParam());
  const Outcome sequential = run_once(sc);
  ASSERT_EQ(sequential.error, "");
  constexpr int kThreads = 8;
  std::vector<Outcome> outcomes(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back(
        [&sc, &outcomes, i] { outcomes[static_cast<std::size_t>(i)] = run_once(sc); });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) {
    expect_identical(sequential, outcomes[static_cast<std::size_t>(i)],
                     "thread " + std::to_string(i));
  }
  // And the scenario is still the one that was loaded: a run after them agrees too.
  expect_identical(sequential, run_once(sc), "run after the threads");
}

INSTANTIATE_TEST_SUITE_P(Cases, OneScenario, ::testing::Values("atmos_13p1", "atmos_17"),
                         [](const auto& param_info) { return std::string(param_info.param); });

}  // namespace
}  // namespace gnomon::simulator
