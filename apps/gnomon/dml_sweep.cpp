// `gnomon dml eval --sweep`: the grid's points to a CSV, then a gnuplot panel per variable.
#include "apps/gnomon/dml_sweep.hpp"

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/gnomon/dml_command.hpp"
#include "studies/csv_writer.hpp"
#include "studies/gnuplot.hpp"

namespace gnomon::cli::dml_command {

namespace {

// The number of grid points, or nothing (and a message) when it is over kMaxSweepPoints.
std::optional<std::size_t> grid_size(const std::vector<Sweep>& sweeps) {
  std::size_t total = 1;
  for (const Sweep& s : sweeps) {
    if (total > kMaxSweepPoints / s.count) {
      std::cerr << "gnomon dml eval: the sweeps have more than " << kMaxSweepPoints << " points\n";
      return std::nullopt;
    }
    total *= s.count;
  }
  return total;
}

// The evaluated grid: the CSV, and the same cells as a gnuplot data block.
struct SweepTable {
  std::vector<std::string> header;
  harness::CsvWriter csv;
  std::string rows;
};

SweepTable evaluate_grid(const dml::Model& m, const EvalOptions& opt,
                         const std::vector<double>& base, const std::vector<std::size_t>& shown,
                         std::size_t total) {
  std::vector<std::string> header;
  for (const Sweep& s : opt.sweeps) header.push_back(m.variables()[s.var].var_id);
  for (const std::size_t i : shown) header.push_back(m.variables()[i].var_id);
  SweepTable table{header, harness::CsvWriter(header), {}};
  const std::size_t n0 = opt.sweeps.front().count;
  std::vector<double> v = base;
  for (std::size_t k = 0; k < total; ++k) {
    v = base;
    std::size_t rest = k;
    std::vector<std::string> cells;
    for (const Sweep& s : opt.sweeps) {
      v[s.var] = s.at(rest % s.count);
      rest /= s.count;
    }
    m.evaluate(v);
    for (const Sweep& s : opt.sweeps) cells.push_back(number(v[s.var]));
    for (const std::size_t i : shown) cells.push_back(number(v[i]));
    table.csv.row(cells);
    if (k > 0 && k % n0 == 0) table.rows += "\n\n";  // a new gnuplot data set per other-sweep value
    for (std::size_t c = 0; c < cells.size(); ++c) table.rows += (c ? " " : "") + cells[c];
    table.rows += "\n";
  }
  return table;
}

// The values of the second and later swept variables in data set `set`, as a key title.
std::string set_title(const dml::Model& m, const std::vector<Sweep>& sweeps, std::size_t set) {
  std::string title;
  std::size_t rest = set;
  for (std::size_t k = 1; k < sweeps.size(); ++k) {
    const Sweep& s = sweeps[k];
    title += (title.empty() ? "" : ", ") + m.variables()[s.var].var_id + "=" +
             number(s.at(rest % s.count));
    rest /= s.count;
  }
  return title;
}

int plot_sweep(const dml::Model& m, const EvalOptions& opt, const SweepTable& table,
               std::size_t shown_count, std::size_t total) {
  const harness::Gnuplot gnuplot;
  if (!gnuplot.available()) {
    std::cout << harness::kGnuplotMissing << "\n";
    return kOk;
  }
  const std::size_t sets = total / opt.sweeps.front().count;
  const int panels = static_cast<int>(shown_count);
  const int cols = panels > 1 ? 2 : 1;
  const int grid_rows = (panels + cols - 1) / cols;
  harness::PlotScript script;
  script.begin_png(opt.plot, 500 * cols, 40 + 300 * grid_rows);
  script.datablock("sweep", table.rows);
  const std::string x = m.variables()[opt.sweeps.front().var].var_id;
  script << "set grid\nset key outside right top\nset multiplot layout "
         << std::to_string(grid_rows) << "," << std::to_string(cols) << " title "
         << harness::gp_quote(m.path()) << "\n";
  for (int p = 0; p < panels; ++p) {
    const std::size_t col = opt.sweeps.size() + static_cast<std::size_t>(p) + 1;
    script << "set xlabel " << harness::gp_quote(x) << "\nset ylabel "
           << harness::gp_quote(table.header[col - 1]) << "\nplot ";
    for (std::size_t set = 0; set < sets; ++set) {
      const std::string title = set_title(m, opt.sweeps, set);
      script << (set ? ", " : "") << "$sweep index " << std::to_string(set)
             << " using 1:" << std::to_string(col) << " "
             << harness::line_style(static_cast<int>(set % 12))
             << (title.empty() ? " notitle" : " title " + harness::gp_quote(title));
    }
    script << "\n";
  }
  script << "unset multiplot\n";
  std::string error;
  if (!gnuplot.render(script, &error)) {
    std::cerr << "gnomon dml eval: --plot " << opt.plot << ": " << error << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << opt.plot << "\n";
  return kOk;
}

}  // namespace

int run_sweep(const dml::Model& m, const EvalOptions& opt, const std::vector<double>& base,
              const std::vector<std::size_t>& shown) {
  const auto total = grid_size(opt.sweeps);
  if (!total) return kBadInput;
  const SweepTable table = evaluate_grid(m, opt, base, shown, *total);
  try {
    table.csv.write(opt.output);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << opt.output << " (" << *total << " point(s), " << shown.size()
            << " variable(s))\n";
  if (opt.plot.empty()) return kOk;
  return plot_sweep(m, opt, table, shown.size(), *total);
}

}  // namespace gnomon::cli::dml_command
