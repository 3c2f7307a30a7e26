#include "studies/bench_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studies/csv_writer.hpp"
#include "studies/format.hpp"
#include "studies/json_writer.hpp"
#include "studies/stats_json.hpp"

namespace gnomon::harness {

double total_run_time(const std::vector<BenchRecord>& records) {
  double total = 0.0;
  for (const auto& r : records) {
    if (r.ok) total += r.wall_min_s;
  }
  return total;
}

std::vector<std::string> bench_cases(const std::vector<BenchRecord>& records) {
  std::vector<std::string> ids;
  for (const auto& r : records) {
    if (std::find(ids.begin(), ids.end(), r.case_id) == ids.end()) ids.push_back(r.case_id);
  }
  return ids;
}

void write_bench_json(const std::string& path, const std::vector<BenchRecord>& records,
                      const BenchMeta& meta) {
  JsonWriter j;
  j.begin_object();
  j.key("gnomon_version");
  j.value(meta.version);
  j.key("suite");
  j.value(meta.suite);
  j.key("repeat");
  j.value(meta.repeat);
  j.key("timing");
  j.value("wall time of run_case only, rows stored in memory; min and median of repeat runs");
  j.key("total_run_time_s");
  j.value(meta.total_run_time_s);
  j.key("elapsed_s");
  j.value(meta.elapsed_s);
  j.key("failed");
  j.value(static_cast<long>(
      std::count_if(records.begin(), records.end(), [](const auto& r) { return !r.ok; })));
  j.key("runs");
  j.begin_array();
  for (const auto& r : records) {
    j.begin_object();
    j.key("case");
    j.value(r.case_id);
    j.key("solver");
    j.value(r.solver);
    j.key("rtol");
    j.value(r.rtol);
    j.key("atol");
    j.value(r.atol);
    j.key("linear_solver");
    j.value(r.linear_solver);
    j.key("jacobian");
    j.value(r.jacobian);
    j.key("status");
    j.value(r.ok ? "ok" : "failed");
    if (!r.error.empty()) {
      j.key("error");
      j.value(r.error);
    }
    j.key("wall_time_s");
    j.begin_object();
    j.key("min");
    j.value(r.ok ? r.wall_min_s : std::nan(""));
    j.key("median");
    j.value(r.ok ? r.wall_median_s : std::nan(""));
    j.key("all");
    j.begin_array();
    for (double t : r.wall_times_s) j.value(t);
    j.end_array();
    j.end_object();
    write_integrator_stats(j, r.stats);
    j.key("rows");
    j.value(r.rows);
    j.key("max_key_r");
    j.value(r.max_key_r);
    j.key("inside");
    j.value(r.ok && r.inside);
    j.key("max_altitude_error_ft");
    j.value(r.max_altitude_error_ft);
    j.key("max_altitude_diff_tightest_ft");
    j.value(r.max_altitude_diff_tightest_ft);
    j.key("tightest_run");
    j.value(r.tightest_run);
    j.key("max_altitude_error_reference_ft");
    j.value(r.max_altitude_error_reference_ft);
    j.key("reference_run");
    j.value(r.reference_run);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  write_file_atomically(path, j.str() + "\n");
}

void write_bench_csv(const std::string& path, const std::vector<BenchRecord>& records) {
  CsvWriter csv({"case",
                 "solver",
                 "rtol",
                 "atol",
                 "linear_solver",
                 "jacobian",
                 "status",
                 "wall_min_s",
                 "wall_median_s",
                 "repeats",
                 "steps",
                 "rhs_evals",
                 "jac_evals",
                 "linear_setups",
                 "linear_solves",
                 "newton_iters",
                 "rows",
                 "max_key_r",
                 "inside",
                 "max_altitude_error_ft",
                 "max_altitude_diff_tightest_ft",
                 "tightest_run",
                 "max_altitude_error_reference_ft",
                 "reference_run",
                 "error"});
  for (const auto& r : records) {
    csv.row({r.case_id,
             r.solver,
             exact(r.rtol),
             exact(r.atol),
             r.linear_solver,
             r.jacobian,
             r.ok ? "ok" : "failed",
             r.ok ? exact(r.wall_min_s) : "",
             r.ok ? exact(r.wall_median_s) : "",
             std::to_string(r.wall_times_s.size()),
             std::to_string(r.stats.steps),
             std::to_string(r.stats.rhs_evals),
             std::to_string(r.stats.jac_evals),
             std::to_string(r.stats.linear_setups),
             std::to_string(r.stats.linear_solves),
             std::to_string(r.stats.newton_iters),
             std::to_string(r.rows),
             exact(r.max_key_r),
             r.ok && r.inside ? "yes" : "no",
             exact(r.max_altitude_error_ft),
             exact(r.max_altitude_diff_tightest_ft),
             r.tightest_run,
             exact(r.max_altitude_error_reference_ft),
             r.reference_run,
             r.error});
  }
  csv.write(path);
}

void print_bench_table(std::ostream& out, const std::vector<BenchRecord>& records) {
  out << pad_right("case", 16) << pad_right("solver", 15) << pad_left("rtol", 8)
      << pad_left("min [s]", 10) << pad_left("median [s]", 11) << pad_left("steps", 8)
      << pad_left("rhs", 9) << pad_left("jac", 7) << pad_left("lin solves", 11)
      << pad_left("max key r", 11) << pad_left("alt err [ft]", 13) << "  inside\n";
  for (const auto& r : records) {
    out << pad_right(r.case_id, 16) << pad_right(r.solver, 15) << pad_left(fmt("%.0e", r.rtol), 8);
    if (!r.ok) {
      out << "  FAILED: " << r.error << "\n";
      continue;
    }
    out << pad_left(fmt("%.4f", r.wall_min_s), 10) << pad_left(fmt("%.4f", r.wall_median_s), 11)
        << pad_left(std::to_string(r.stats.steps), 8)
        << pad_left(std::to_string(r.stats.rhs_evals), 9)
        << pad_left(std::to_string(r.stats.jac_evals), 7)
        << pad_left(std::to_string(r.stats.linear_solves), 11)
        << pad_left(fmt("%.3g", r.max_key_r), 11)
        << pad_left(fmt("%.3e", r.max_altitude_error_ft), 13) << "  "
        << (std::isnan(r.max_key_r) ? "-"
            : r.inside              ? "yes"
                                    : "no")
        << "\n";
  }
}

namespace {

// A log range that shows every value with some room, and never collapses to one decade of
// nothing: [lo/3, hi*3] rounded out to whole decades.
std::string log_range(double lo, double hi) {
  if (!(lo > 0.0) || !std::isfinite(hi)) return "[*:*]";
  const double a = std::pow(10.0, std::floor(std::log10(lo / 3.0)));
  const double b = std::pow(10.0, std::ceil(std::log10(hi * 3.0)));
  // Appended piece by piece: GCC 12 at -O3 reports a false -Wrestrict on "[" + std::string&&
  // (GCC bug 105329), which GNOMON_WERROR would turn into a build failure.
  std::string range = "[";
  range += exact(a);
  range += ":";
  range += exact(b);
  range += "]";
  return range;
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  void add(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool any() const { return hi > 0.0; }
};

// The solvers that finished a run of the case, in order of first appearance.
std::vector<std::string> solvers_of(const std::string& case_id,
                                    const std::vector<BenchRecord>& records, bool& have_reference) {
  std::vector<std::string> solvers;
  for (const auto& r : records) {
    if (r.case_id != case_id || !r.ok) continue;
    if (std::isfinite(r.max_altitude_error_reference_ft)) have_reference = true;
    if (std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end()) {
      solvers.push_back(r.solver);
    }
  }
  return solvers;
}

std::string reference_of(const std::string& case_id, const std::vector<BenchRecord>& records,
                         bool have_reference) {
  std::string reference;
  for (const auto& r : records) {
    if (r.case_id == case_id && r.ok) {
      reference = have_reference ? r.reference_run : r.tightest_run;
      if (!reference.empty()) break;
    }
  }
  return reference;
}

// The error is against the reference run when there is one (a tolerance sweep), otherwise
// against the tightest run of the bench. A log axis cannot show zero, so zero is not drawn.
double plotted_error(const BenchRecord& r, bool have_reference) {
  const double e =
      have_reference ? r.max_altitude_error_reference_ft : r.max_altitude_diff_tightest_ft;
  return e > 0.0 && std::isfinite(e) ? e : std::nan("");
}

// Loosest tolerance first, so each line runs from cheap and coarse to dear and fine.
std::vector<const BenchRecord*> solver_runs(const std::string& case_id, const std::string& solver,
                                            const std::vector<BenchRecord>& records) {
  std::vector<const BenchRecord*> mine;
  for (const auto& r : records) {
    if (r.case_id == case_id && r.ok && r.solver == solver) mine.push_back(&r);
  }
  std::sort(mine.begin(), mine.end(),
            [](const auto* a, const auto* b) { return a->rtol > b->rtol; });
  return mine;
}

struct WorkPrecisionPlot {
  Extent wall, rhs, err, key_r;
  std::string rtols, plot_err_wall, plot_err_rhs, plot_r;
};

std::string solver_rows(const std::vector<const BenchRecord*>& mine, bool have_reference,
                        WorkPrecisionPlot& w) {
  std::string rows;
  for (const auto* r : mine) {
    const double e = plotted_error(*r, have_reference);
    w.wall.add(r->wall_min_s);
    w.rhs.add(static_cast<double>(r->stats.rhs_evals));
    w.err.add(e);
    w.key_r.add(r->max_key_r);
    // wall, rhs, error, r, and the tolerance's exponent as the point's label
    rows += exact(r->wall_min_s, "NaN") + " " + std::to_string(r->stats.rhs_evals) + " " +
            exact(e, "NaN") + " " + exact(r->max_key_r > 0.0 ? r->max_key_r : std::nan(""), "NaN") +
            " " + fmt("%.0f", std::log10(r->rtol)) + "\n";
    const std::string tol = fmt("%.0e", r->rtol);
    if (w.rtols.find(tol) == std::string::npos) w.rtols += (w.rtols.empty() ? "" : ", ") + tol;
  }
  return rows;
}

void add_solver_plots(const std::string& block, const std::string& solver, std::size_t s,
                      WorkPrecisionPlot& w) {
  const std::string style =
      std::string(" ").append(line_style(static_cast<int>(s))) + " title " + gp_quote(solver);
  const auto sep = [](const std::string& p) { return p.empty() ? "$" : ", $"; };
  // Each point carries its tolerance: "-8" for rtol = 1e-8, next to the marker.
  const std::string labels = " with labels offset char 0.9,0.5 font ',8' notitle";
  w.plot_err_wall += sep(w.plot_err_wall) + block + " using 1:3" + style + ", $" + block +
                     " using 1:3:(stringcolumn(5))" + labels;
  w.plot_err_rhs += sep(w.plot_err_rhs) + block + " using 2:3" + style + ", $" + block +
                    " using 2:3:(stringcolumn(5))" + labels;
  w.plot_r += sep(w.plot_r) + block + " using 1:4" + style;
}

void write_work_precision_script(PlotScript& script, const std::string& png_path,
                                 const std::string& case_id, const std::string& reference,
                                 const WorkPrecisionPlot& w) {
  const int panels = w.err.any() ? 3 : 1;
  script.begin_png(png_path, 620 * panels, 560);
  script << "set datafile missing 'NaN'\nset multiplot layout 1," << std::to_string(panels)
         << " title "
         << gp_quote(case_id + ": work-precision, rtol = atol in {" + w.rtols +
                     "} (point labels: log10 rtol); error against " + reference)
         << "\nset logscale xy\nset grid\nset format y '1e%T'\nset format x '%g'\n"
         << "set key inside top right opaque box\n";
  if (w.err.any()) {
    const std::string ylabel = "max |altitude - " + reference + "| [ft]";
    script << "set xrange " << log_range(w.wall.lo, w.wall.hi) << "\nset yrange "
           << log_range(w.err.lo, w.err.hi)
           << "\nset xlabel 'wall time of the run [s] (min of repeats)'"
           << "\nset ylabel " << gp_quote(ylabel) << "\nplot " << w.plot_err_wall << "\n"
           << "set xrange " << log_range(w.rhs.lo, w.rhs.hi)
           << "\nset xlabel 'right-hand-side evaluations'\nplot " << w.plot_err_rhs << "\n";
  }
  // r against NASA's participants: flat when the model, not the integrator, sets it; its axis
  // still spans the data and the r = 1 envelope line.
  script << "set xrange " << log_range(w.wall.lo, w.wall.hi) << "\nset yrange "
         << log_range(w.key_r.lo, w.key_r.hi)
         << "\nset xlabel 'wall time of the run [s] (min of repeats)'\n"
         << "set ylabel 'max key r (participant envelope: r = 1)'\nset format y '%g'\n"
         << "plot " << w.plot_r << ", 1 with lines dt 2 lw 2 lc 'black' title 'r = 1'\n"
         << "unset multiplot\n";
}

}  // namespace

bool add_work_precision_plot(PlotScript& script, const std::string& png_path,
                             const std::string& case_id, const std::vector<BenchRecord>& records) {
  bool have_reference = false;
  const std::vector<std::string> solvers = solvers_of(case_id, records, have_reference);
  if (solvers.empty()) return false;
  const std::string reference = reference_of(case_id, records, have_reference);
  WorkPrecisionPlot w;
  w.key_r.add(1.0);  // the r = 1 line is always in view
  for (std::size_t s = 0; s < solvers.size(); ++s) {
    const std::string rows =
        solver_rows(solver_runs(case_id, solvers[s], records), have_reference, w);
    const std::string block = std::string("s").append(std::to_string(s));
    script.datablock(block, rows);
    add_solver_plots(block, solvers[s], s, w);
  }
  write_work_precision_script(script, png_path, case_id, reference, w);
  return true;
}

}  // namespace gnomon::harness
