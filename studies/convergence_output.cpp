#include "studies/convergence_output.hpp"

#include <algorithm>
#include <cmath>

#include "studies/csv_writer.hpp"
#include "studies/format.hpp"

namespace gnomon::harness {

namespace {

const char* value_name(Sweep s) {
  return s == Sweep::fixed_step ? "h [s]" : "rtol";
}
const char* order_name(Sweep s) {
  return s == Sweep::fixed_step ? "order" : "slope";
}

std::string value_text(Sweep s, double v) {
  return s == Sweep::fixed_step ? fmt("%g", v) : fmt("%.0e", v);
}

}  // namespace

void print_convergence(std::ostream& out, const ConvergenceStudy& study) {
  const Sweep sw = study.sweep;
  const auto& finest = study.runs.back();
  out << study.case_id << ", " << study.method << ", "
      << (sw == Sweep::fixed_step ? "fixed steps" : "tolerances (atol = rtol)") << "; finest "
      << (sw == Sweep::fixed_step ? "h = " : "rtol = ") << value_text(sw, finest.value)
      << (sw == Sweep::fixed_step ? " s" : "") << "; reference " << study.reference_id << " ("
      << study.participant_files << " participant files); T = " << fmt("%g", study.t_end) << " s\n";
  out << kConvergenceDefinitions << "\n\n";

  out << pad_right(value_name(sw), 10) << pad_left("steps", 9) << pad_left("rhs evals", 11)
      << pad_left("jac evals", 11) << pad_left("wall [s]", 10) << "  status\n";
  for (const auto& r : study.runs) {
    out << pad_right(value_text(sw, r.value), 10) << pad_left(std::to_string(r.stats.steps), 9)
        << pad_left(std::to_string(r.stats.rhs_evals), 11)
        << pad_left(std::to_string(r.stats.jac_evals), 11)
        << pad_left(fmt("%.3f", r.wall_time_s), 10) << "  " << (r.ok ? "ok" : "failed: " + r.error)
        << "\n";
  }
  for (const auto& col : study.columns) {
    out << "\n" << col.column << "\n";
    out << "  " << pad_right(value_name(sw), 10) << pad_left("err_fin(T)", 12)
        << pad_left("max err_fin", 12) << pad_left("r_fin", 10) << pad_left(order_name(sw), 8)
        << pad_left("err_med(T)", 12) << pad_left("max err_med", 12) << "\n";
    for (std::size_t i = 0; i < study.runs.size(); ++i) {
      const bool is_finest = i + 1 == study.runs.size();
      out << "  " << pad_right(value_text(sw, study.runs[i].value), 10)
          << pad_left(is_finest ? "(finest)" : fmt("%.3e", col.finest_final[i]), 12)
          << pad_left(is_finest ? "" : fmt("%.3e", col.finest_max[i]), 12)
          << pad_left(is_finest ? "" : fmt("%.3g", col.finest_r[i]), 10)
          << pad_left(fmt("%.2f", col.order[i]), 8)
          << pad_left(fmt("%.3e", col.median_final[i]), 12)
          << pad_left(fmt("%.3e", col.median_max[i]), 12) << "\n";
    }
    out << "  converged from: ";
    if (col.coarsest_converged < 0) {
      out << "not reached (no run coarser than the finest has r_fin <= 1)\n";
    } else {
      const double v = study.runs[static_cast<std::size_t>(col.coarsest_converged)].value;
      out << (sw == Sweep::fixed_step ? "h = " + value_text(sw, v) + " s"
                                      : "rtol = " + value_text(sw, v))
          << "\n";
    }
  }
}

void write_convergence_csv(const std::string& path, const ConvergenceStudy& study) {
  CsvWriter csv({"case", "solver", "sweep", "value", "column", "err_finest_final", "err_finest_max",
                 "r_finest", "order", "err_median_final", "err_median_max", "converged", "status",
                 "steps", "rhs_evals", "jac_evals", "wall_time_s"});
  const char* sweep = study.sweep == Sweep::fixed_step ? "fixed_step_s" : "rtol";
  for (const auto& col : study.columns) {
    for (std::size_t i = 0; i < study.runs.size(); ++i) {
      const auto& r = study.runs[i];
      const bool converged =
          col.coarsest_converged >= 0 && static_cast<int>(i) >= col.coarsest_converged;
      csv.row({study.case_id, study.method, sweep, exact(r.value), col.column,
               exact(col.finest_final[i]), exact(col.finest_max[i]), exact(col.finest_r[i]),
               exact(col.order[i]), exact(col.median_final[i]), exact(col.median_max[i]),
               converged ? "yes" : "no", r.ok ? "ok" : "failed", std::to_string(r.stats.steps),
               std::to_string(r.stats.rhs_evals), std::to_string(r.stats.jac_evals),
               exact(r.wall_time_s)});
    }
  }
  csv.write(path);
}

bool add_convergence_plot(PlotScript& script, const std::string& png_path,
                          const ConvergenceStudy& study) {
  std::string plots;
  int n = 0;
  double lo = 1.0, hi = 1.0;  // the r = 1 line is always in view
  for (const auto& col : study.columns) {
    std::string rows;
    for (std::size_t i = 0; i + 1 < study.runs.size(); ++i) {
      const double r = col.finest_r[i];
      // Rounding-level points would stretch the axis over dozens of empty decades.
      if (!(r > 0.0) || !std::isfinite(r) || !(col.finest_max[i] > col.roundoff)) continue;
      rows += exact(study.runs[i].value) + " " + exact(r) + "\n";
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    if (rows.empty()) continue;
    const std::string block = std::string("c").append(std::to_string(n++));
    script.datablock(block, rows);
    plots += (plots.empty() ? "" : ", ") + std::string("$") + block + " using 1:2 " +
             line_style(n - 1) + " title " + gp_quote(col.column);
  }
  if (plots.empty()) return false;
  const bool steps = study.sweep == Sweep::fixed_step;
  script.begin_png(png_path, 800, 620);
  script << "set logscale xy\nset grid\nset key below maxrows 5\nset format y '1e%T'\n"
         << "set yrange [" << exact(lo / 3.0) << ":" << exact(hi * 3.0) << "]\n"
         << "set xlabel " << gp_quote(steps ? "fixed step h [s]" : "rtol (= atol)") << "\n"
         << "set ylabel 'max |y - y_finest| / participant envelope'\n"
         << "set title "
         << gp_quote(study.case_id + " " + study.method + ": change against the finest run (" +
                     (steps ? "h = " : "rtol = ") + fmt("%g", study.runs.back().value) +
                     (steps ? " s)" : ")"))
         << "\n"
         << "plot " << plots << ", 1 with lines dt 2 lc 'black' title 'participant envelope'\n";
  return true;
}

}  // namespace gnomon::harness
