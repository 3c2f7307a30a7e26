#pragma once
// A convergence study: one case run at a list of fixed steps or tolerances, each run compared
// with the finest run and with NASA's participant median on the 0.1 s grid.
#include <functional>
#include <string>
#include <vector>

#include "simulator/scenario.hpp"
#include "solvers/integrator.hpp"
#include "validation/table.hpp"

namespace gnomon::harness {

enum class Sweep { fixed_step, tolerance };

// Printed with every study, so a reader of the table knows exactly what each number is.
extern const char* const kConvergenceDefinitions;

struct ConvergenceRun {
  double value = 0.0;  // fixed step [s] or rtol (= atol)
  bool ok = false;
  std::string error;  // one line when !ok
  solvers::IntegratorStats stats;
  double wall_time_s = 0.0;
};

// One column's errors; every vector has one entry per run, coarse to fine (NaN if the run
// failed or the column has no value).
struct ColumnConvergence {
  std::string column;
  std::vector<double> finest_final;  // |y_i(T) - y_finest(T)|
  std::vector<double> finest_max;    // max_k |y_i(t_k) - y_finest(t_k)|
  std::vector<double> finest_r;      // max_k |y_i(t_k) - y_finest(t_k)| / envelope(t_k)
  std::vector<double> median_final;  // |y_i(T) - participant median(T)|
  std::vector<double> median_max;    // max_k |y_i(t_k) - median(t_k)|
  // order[i] between runs i and i+1 from finest_max; NaN where undefined (the last two runs,
  // or a zero error).
  std::vector<double> order;
  int coarsest_converged = -1;  // run index, or -1 if no run coarser than the finest qualifies
  double roundoff = 0.0;        // errors at or below this are rounding, not integration error
};

struct ConvergenceStudy {
  std::string case_id;
  std::string reference_id;
  std::string method;
  Sweep sweep = Sweep::fixed_step;
  double t_end = 0.0;  // last grid time compared
  int participant_files = 0;
  std::vector<ConvergenceRun> runs;  // coarse to fine
  std::vector<ColumnConvergence> columns;
};

// The key columns that both our output and at least one participant have, in report order.
std::vector<std::string> default_columns(const validation::Table& ours,
                                         const std::vector<validation::Table>& participants);

using ConvergenceProgress = std::function<void(std::size_t index, std::size_t total, double value)>;

// Runs the scenario (a copy with the swept setting each time) at every value, sorted coarse to
// fine.
// `columns` empty means default_columns(). Throws std::invalid_argument for fewer than two
// values, a repeated value, a fixed step on a method that cannot take one, or an unknown
// column; SolverError if the finest run fails (nothing to compare with).
ConvergenceStudy run_convergence(const simulator::Scenario& scenario, Sweep sweep,
                                 std::vector<double> values, std::vector<std::string> columns,
                                 const ConvergenceProgress& progress = {});

// The observed order between two runs: log(e_a / e_b) / log(h_a / h_b); NaN unless both errors
// are positive and finite.
double observed_order(double e_a, double e_b, double h_a, double h_b);

}  // namespace gnomon::harness
