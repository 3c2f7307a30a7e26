#include "studies/convergence.hpp"
#include "simulator/output_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenario/validate_case.hpp"
#include "solvers/registry.hpp"
#include "studies/grid.hpp"
#include "validation/columns.hpp"

namespace gnomon::harness {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundoffRelative = 1e-12;
constexpr double kRoundoffFloorFraction = 1e-6;

simulator::Scenario with_value(const simulator::Scenario& scenario, Sweep sweep, double value) {
  simulator::Scenario c = scenario;
  if (sweep == Sweep::fixed_step) {
    c.solver.fixed_step_s = value;
    // At a fixed step the tolerances only stop the implicit methods' Newton iterations; keep
    // them far below the truncation error so a step study measures the method, not Newton.
    c.solver.rtol = std::min(c.solver.rtol, 1e-13);
    c.solver.atol = std::min(c.solver.atol, 1e-13);
  } else {
    // atol follows rtol so one number sets the accuracy of every state, including those near 0.
    c.solver.rtol = value;
    c.solver.atol = value;
  }
  return c;
}

struct Errors {
  double final_error = kNaN;
  double max_error = kNaN;
  double max_r = kNaN;
};

// |a - b| at the last grid time and over the grid; r against `envelope` when given.
Errors errors_between(const validation::ColumnSpec& spec, const std::vector<double>& a,
                      const std::vector<double>& b, const std::vector<double>* envelope) {
  Errors e;
  if (a.empty()) return e;
  e.final_error = std::abs(difference(spec, a.back(), b.back()));
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(difference(spec, a[k], b[k]));
    if (std::isnan(d)) continue;
    e.max_error = std::isnan(e.max_error) ? d : std::max(e.max_error, d);
    if (envelope) {
      const double r = d / (*envelope)[k];
      e.max_r = std::isnan(e.max_r) ? r : std::max(e.max_r, r);
    }
  }
  return e;
}

// Differences this small are the output pipeline's own rounding (geodetic conversion, Euler
// extraction), not integration error; an order computed from them would be noise.
double roundoff_level(const validation::ColumnSpec& spec, const std::vector<double>& finest) {
  double scale = 0.0;
  for (double v : finest) {
    if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
  }
  return kRoundoffRelative * scale + kRoundoffFloorFraction * spec.floor;
}

}  // namespace

const char* const kConvergenceDefinitions =
    "definitions (all on the 0.1 s grid from t = 0 to T, the last time every participant and "
    "the finest run reach):\n"
    "  err_fin(T), max err_fin  |y_i - y_finest| at T, and its max over the grid\n"
    "  err_med(T), max err_med  |y_i - median of the NASA participants| at T, and its max\n"
    "  envelope(t)              running max over [0, t] of the participants' spread (max - "
    "min),\n"
    "                           at least the column floor: the width `gnomon validate` uses\n"
    "  r_fin                    max over the grid of |y_i - y_finest| / envelope(t)\n"
    "  order                    log(E_i / E_i+1) / log(h_i / h_i+1) with E = max err_fin, "
    "between a run\n"
    "                           and the next finer one (slope vs rtol for a tolerance sweep);\n"
    "                           '-' when either E is at round-off (< 1e-12 max|y| + 1e-6 floor)\n"
    "  converged from           the coarsest h (or rtol) from which every finer run has r_fin "
    "<= 1:\n"
    "                           refining further changes the result by less than the "
    "participants' spread\n"
    "  wrapped angles (longitude, yaw, roll) are differenced modulo 360 deg";

std::vector<std::string> default_columns(const validation::Table& ours,
                                         const std::vector<validation::Table>& participants) {
  std::vector<std::string> out;
  for (const auto& spec : validation::column_specs()) {
    if (!spec.key || !ours.find(spec.name)) continue;
    const bool anyone = std::any_of(participants.begin(), participants.end(),
                                    [&](const auto& p) { return p.find(spec.name) != nullptr; });
    if (anyone) out.emplace_back(spec.name);
  }
  return out;
}

double observed_order(double e_a, double e_b, double h_a, double h_b) {
  if (!(e_a > 0.0) || !(e_b > 0.0) || !std::isfinite(e_a) || !std::isfinite(e_b)) return kNaN;
  return std::log(e_a / e_b) / std::log(h_a / h_b);
}

namespace {

// Throws std::invalid_argument for a fixed-step sweep of an adaptive method or a column the
// case does not output.
void check_request(const simulator::Scenario& c, Sweep sweep,
                   const std::vector<std::string>& columns) {
  if (sweep == Sweep::fixed_step && !solvers::method_info(c.solver.method).fixed_step) {
    throw std::invalid_argument(
        solvers::method_name(c.solver.method) + " adapts its own step; --dt needs " +
        solvers::method_names(" or ", [](const solvers::MethodInfo& m) { return m.fixed_step; }) +
        " (use --rtol for a tolerance sweep)");
  }
  const auto ours = runner::column_names(runner::UnitSystem::nasa, c.vehicle->extra_column_names());
  for (const auto& name : columns) {
    if (!validation::find_column_spec(name)) {
      throw std::invalid_argument("unknown column \"" + name + "\" (not a compared NASA column)");
    }
    if (std::find(ours.begin(), ours.end(), name) == ours.end()) {
      throw std::invalid_argument("column \"" + name + "\" is not in this case's output");
    }
  }
}

// Each run's errors in col.column against the finest run (ref) and the participants' median;
// NaN for a run that failed.
void add_run_errors(ColumnConvergence& col, const validation::ColumnSpec& spec,
                    const std::vector<ConvergenceRun>& runs,
                    const std::vector<validation::Table>& tables, const std::vector<double>& grid,
                    const std::vector<double>& ref, const Band& band) {
  for (std::size_t i = 0; i < tables.size(); ++i) {
    Errors vs_finest, vs_median;
    if (runs[i].ok) {
      const auto ours = sample(tables[i], col.column, grid, true);
      vs_finest = errors_between(spec, ours, ref, &band.envelope);
      vs_median = errors_between(spec, ours, band.median, nullptr);
    }
    col.finest_final.push_back(vs_finest.final_error);
    col.finest_max.push_back(vs_finest.max_error);
    col.finest_r.push_back(vs_finest.max_r);
    col.median_final.push_back(vs_median.final_error);
    col.median_max.push_back(vs_median.max_error);
  }
}

}  // namespace

ConvergenceStudy run_convergence(const simulator::Scenario& scenario, Sweep sweep,
                                 std::vector<double> values, std::vector<std::string> columns,
                                 const ConvergenceProgress& progress) {
  if (values.size() < 2)
    throw std::invalid_argument("a convergence study needs two or more values");
  std::sort(values.begin(), values.end(), std::greater<>());
  if (std::adjacent_find(values.begin(), values.end()) != values.end()) {
    throw std::invalid_argument("a value is repeated in the list");
  }

  ConvergenceStudy study;
  study.sweep = sweep;
  std::vector<validation::Table> tables;
  // Checked before the first run, so a typo costs no integration time.
  check_request(scenario, sweep, columns);
  study.case_id = scenario.id;
  study.reference_id = scenario.reference_id;
  study.method = solvers::method_name(scenario.solver.method);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const simulator::Scenario swept = with_value(scenario, sweep, values[i]);
    if (progress) progress(i, values.size(), values[i]);
    ConvergenceRun run;
    run.value = values[i];
    simulator::RunSummary summary;
    try {
      tables.push_back(runner::run_to_table(swept, &summary));
      run.ok = true;
      run.stats = summary.result.stats;
      run.wall_time_s = summary.wall_time_s;
    } catch (const solvers::SolverError& e) {
      run.error = e.what();
      tables.emplace_back();
    }
    study.runs.push_back(std::move(run));
  }
  if (!study.runs.back().ok) {
    throw solvers::SolverError("the finest run failed: " + study.runs.back().error);
  }

  const auto parts = runner::participants(study.reference_id);
  study.participant_files = static_cast<int>(parts.size());
  const validation::Table& finest = tables.back();
  if (columns.empty()) columns = default_columns(finest, parts);
  const double t_end = std::min(common_end(parts), end_time(finest));
  const auto grid = grid_times(t_end);
  study.t_end = grid.empty() ? 0.0 : grid.back();

  for (const auto& name : columns) {
    const auto* spec = validation::find_column_spec(name);
    const Band band = participant_band(*spec, parts, grid);
    const auto ref = sample(finest, name, grid, true);
    ColumnConvergence col;
    col.column = name;
    add_run_errors(col, *spec, study.runs, tables, grid, ref, band);
    const double noise = roundoff_level(*spec, ref);
    col.roundoff = noise;
    for (std::size_t i = 0; i + 1 < tables.size(); ++i) {
      const bool above = col.finest_max[i] > noise && col.finest_max[i + 1] > noise;
      col.order.push_back(
          above ? observed_order(col.finest_max[i], col.finest_max[i + 1], values[i], values[i + 1])
                : kNaN);
    }
    col.order.push_back(kNaN);
    for (int i = static_cast<int>(tables.size()) - 2; i >= 0; --i) {
      if (!(col.finest_r[static_cast<std::size_t>(i)] <= 1.0)) break;
      col.coarsest_converged = i;
    }
    study.columns.push_back(std::move(col));
  }
  return study;
}

}  // namespace gnomon::harness
