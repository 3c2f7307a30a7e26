// The benchmark loop on one case with two solvers: every record is complete and plausible, a
// failing run is recorded rather than thrown, and the JSON carries the fields.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "studies/bench_loop.hpp"
#include "studies/bench_output.hpp"

namespace gnomon::harness {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

BenchSpec two_solvers() {
  BenchSpec spec;
  spec.cases = {"atmos_01"};
  spec.methods = {solvers::Method::cvode_bdf, solvers::Method::arkode_erk};
  spec.repeat = 1;
  return spec;
}

TEST(Bench, RecordsAreCompleteAndSane) {
  std::vector<std::string> labels;
  const auto records =
      run_bench(two_solvers(), [&](std::size_t i, std::size_t n, const std::string& label) {
        EXPECT_LT(i, n);
        labels.push_back(label);
      });
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(labels, (std::vector<std::string>{"atmos_01 cvode-bdf", "atmos_01 arkode-erk"}));
  for (const auto& r : records) {
    SCOPED_TRACE(r.solver);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.case_id, "atmos_01");
    EXPECT_EQ(r.rtol, 1e-12);  // the case's own tolerance when none is given
    ASSERT_EQ(r.wall_times_s.size(), 1u);
    EXPECT_GT(r.wall_min_s, 0.0);
    EXPECT_LE(r.wall_min_s, r.wall_median_s);
    EXPECT_GT(r.stats.steps, 10);
    EXPECT_GE(r.stats.rhs_evals, r.stats.steps);
    EXPECT_EQ(r.rows, 301u);
    // At its validated defaults the case is inside the envelope with either solver.
    EXPECT_TRUE(r.inside);
    EXPECT_GT(r.max_key_r, 0.0);
    EXPECT_LE(r.max_key_r, 1.0);
    EXPECT_GT(r.max_altitude_error_ft, 0.0);
    EXPECT_LT(r.max_altitude_error_ft, 1.0);
  }
  EXPECT_EQ(records[0].solver, "cvode-bdf");
  EXPECT_GT(records[0].stats.jac_evals, 0);  // implicit: uses the Jacobian
  EXPECT_EQ(records[1].stats.jac_evals, 0);  // explicit: never
}

TEST(Bench, LooserToleranceDoesLessWorkAndIsLessAccurate) {
  BenchSpec spec = two_solvers();
  spec.methods = {solvers::Method::cvode_bdf};
  spec.rtols = {1e-6, 1e-12};
  const auto records = run_bench(spec);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].rtol, 1e-6);
  EXPECT_EQ(records[0].atol, 1e-6);
  EXPECT_LT(records[0].stats.steps, records[1].stats.steps);
  EXPECT_GT(records[0].max_key_r, records[1].max_key_r);
}

TEST(Bench, FailedRunIsRecordedNotThrown) {
  BenchSpec spec = two_solvers();
  spec.methods = {solvers::Method::cvode_bdf};
  spec.cases = {"no_such_case_anywhere"};
  const auto records = run_bench(spec);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_FALSE(records[0].ok);
  EXPECT_NE(records[0].error.find("no_such_case_anywhere"), std::string::npos);
}

TEST(Bench, JsonHasTheFields) {
  auto records = run_bench(two_solvers());
  BenchRecord failed;
  failed.case_id = "atmos_01";
  failed.solver = "ida";
  failed.error = "solver failed at t = 1";
  records.push_back(failed);
  const fs::path dir =
      fs::temp_directory_path() / ("gnomon_bench_test_" + std::to_string(::getpid()));
  BenchMeta meta;
  meta.version = "test";
  meta.total_run_time_s = total_run_time(records);
  write_bench_json((dir / "bench.json").string(), records, meta);
  write_bench_csv((dir / "bench.csv").string(), records);
  const std::string json = slurp(dir / "bench.json");
  const std::string csv = slurp(dir / "bench.csv");
  fs::remove_all(dir);

  for (const char* field :
       {"\"case\": \"atmos_01\"", "\"solver\": \"cvode-bdf\"", "\"solver\": \"arkode-erk\"",
        "\"status\": \"ok\"", "\"status\": \"failed\"", "\"error\": \"solver failed at t = 1\"",
        "\"failed\": 1", "\"tightest_run\": \"cvode-bdf rtol=1e-12\""}) {
    EXPECT_NE(json.find(field), std::string::npos) << field;
  }
  // Numbers where they must be numbers; a failed run's accuracy is null, not a made-up value.
  for (const char* pattern :
       {"\"min\": [0-9.e-]+,", "\"median\": [0-9.e-]+,", "\"steps\": [1-9][0-9]*,",
        "\"rhs_evals\": [1-9][0-9]*,", "\"jac_evals\": [0-9]+,", "\"linear_solves\": [0-9]+,",
        "\"max_key_r\": 0\\.[0-9e-]+,", "\"max_altitude_error_ft\": [0-9.e-]+,",
        "\"max_altitude_diff_tightest_ft\": 0,",
        "\"max_altitude_diff_tightest_ft\": [1-9][0-9.e-]+,", "\"max_key_r\": null",
        "\"total_run_time_s\": [0-9.e-]+,"}) {
    EXPECT_TRUE(std::regex_search(json, std::regex(pattern))) << pattern << "\n" << json;
  }
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_EQ(csv.rfind("case,solver,rtol,", 0), 0u);
}

}  // namespace
}  // namespace gnomon::harness

namespace gnomon::harness {
namespace {

// The work-precision error is measured against a separate, 100 times tighter cvode-bdf run:
// it falls with the tolerance, and (unlike the distance to the tightest run) it is not zero for
// the tightest run of the sweep.
TEST(Bench, ReferenceRunIsTighterThanEverySweptTolerance) {
  BenchSpec spec;
  spec.cases = {"atmos_01"};
  spec.methods = {solvers::Method::cvode_bdf};
  spec.rtols = {1e-5, 1e-9};
  const auto records = run_bench(spec);
  ASSERT_EQ(records.size(), 2u);
  for (const auto& r : records) {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.reference_run, "cvode-bdf rtol=1e-11");
  }
  const auto& loose = records[0].rtol == 1e-5 ? records[0] : records[1];
  const auto& tight = records[0].rtol == 1e-5 ? records[1] : records[0];
  EXPECT_EQ(tight.max_altitude_diff_tightest_ft, 0.0);
  EXPECT_GT(tight.max_altitude_error_reference_ft, 0.0);
  // Four decades of tolerance buy at least two decades of altitude error.
  EXPECT_GT(loose.max_altitude_error_reference_ft, 100.0 * tight.max_altitude_error_reference_ft);
}

}  // namespace
}  // namespace gnomon::harness
