#pragma once
// The benchmark loop: every case x solver x tolerance, timed in process and scored against the
// NASA participants.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "solvers/integrator.hpp"

namespace gnomon::harness {

struct BenchSpec {
  std::vector<std::string> cases;
  // Empty: each case's own method (the validated default).
  std::vector<solvers::Method> methods;
  // Empty: each case's own tolerances. Otherwise rtol = atol = each value.
  std::vector<double> rtols;
  int repeat = 1;
  std::optional<solvers::LinearSolver> linear_solver;
  std::optional<solvers::JacobianKind> jacobian;
};

struct BenchRecord {
  std::string case_id;
  std::string solver;
  double rtol = 0.0;
  double atol = 0.0;
  std::string linear_solver;
  std::string jacobian;
  bool ok = false;
  std::string error;  // one line when !ok (the case did not load, or the solver failed)
  // Seconds of run_case alone: the sink only stores rows (no conversion, no file I/O).
  std::vector<double> wall_times_s;
  double wall_min_s = 0.0;
  double wall_median_s = 0.0;
  solvers::IntegratorStats stats;
  std::size_t rows = 0;
  // Against the participants of the case's reference data (NaN when not scored).
  double max_key_r = std::numeric_limits<double>::quiet_NaN();
  bool inside = false;
  // max over the 0.1 s grid of |ours - participant median|
  double max_altitude_error_ft = std::numeric_limits<double>::quiet_NaN();
  // max over the grid of |ours - the case's tightest run in this bench| (smallest rtol, first
  // solver listed): the integration error itself, which the distance to the participant median
  // hides once it falls below the modelling differences between participants.
  double max_altitude_diff_tightest_ft = std::numeric_limits<double>::quiet_NaN();
  std::string tightest_run;  // "cvode-bdf rtol=1e-12"
  // max over the grid of |ours - a reference run| made with cvode-bdf at a tolerance 100 times
  // tighter than the tightest of a tolerance sweep, at most 1e-13 (NaN without --rtols): the
  // error of the work-precision diagrams, free of the tightest run's own error.
  double max_altitude_error_reference_ft = std::numeric_limits<double>::quiet_NaN();
  std::string reference_run;                // "cvode-bdf rtol=1e-13"
  std::vector<double> altitude_on_grid_ft;  // kept in memory only, for the comparison above
};

using BenchProgress =
    std::function<void(std::size_t index, std::size_t total, const std::string& label)>;

// The (case, solver, rtol) combinations in order, as labels ("atmos_09 radau5 rtol=1e-10").
std::size_t bench_size(const BenchSpec& spec);

// Runs everything; a case that does not load or a run that fails becomes a record with ok =
// false, never an exception.
std::vector<BenchRecord> run_bench(const BenchSpec& spec, const BenchProgress& progress = {});

double median(std::vector<double> v);

}  // namespace gnomon::harness
