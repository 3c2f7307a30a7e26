#include "studies/report_plots.hpp"

#include <cmath>
#include <filesystem>

#include "studies/format.hpp"
#include "studies/grid.hpp"
#include "validation/columns.hpp"

namespace gnomon::harness {

namespace {

struct PlotGroup {
  const char* name;
  const char* caption;
  std::vector<const char*> columns;
};

const std::vector<PlotGroup>& groups() {
  static const std::vector<PlotGroup> g{
      {"altitude", "Altitude", {"altitudeMsl_ft"}},
      {"latlon", "Latitude and longitude", {"latitude_deg", "longitude_deg"}},
      {"euler",
       "Euler angles",
       {"eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"}},
      {"rates",
       "Body rates",
       {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
        "bodyAngularRateWrtEi_deg_s_Yaw"}},
      {"airspeed", "True airspeed", {"trueAirspeed_nmi_h"}},
  };
  return g;
}

std::string num(double v) {
  return exact(v, "NaN");
}

// Ours unwrapped in time, every participant placed beside it: a wrapped angle (yaw through
// 180 deg, longitude across the date line) then draws as one continuous curve.
std::string overlay_rows(const validation::ColumnSpec& spec, const std::vector<double>& grid,
                         const std::vector<double>& ours,
                         const std::vector<std::vector<double>>& parts) {
  std::string rows;
  double prev_raw = std::nan(""), prev = std::nan("");
  for (std::size_t k = 0; k < grid.size(); ++k) {
    double o = ours[k];
    if (spec.wraps && !std::isnan(o) && !std::isnan(prev_raw)) {
      o = prev + validation::column_difference(spec, ours[k], prev_raw);
    }
    if (!std::isnan(ours[k])) {
      prev_raw = ours[k];
      prev = o;
    }
    rows += num(grid[k]) + " " + num(o);
    for (const auto& p : parts) {
      double v = p[k];
      if (spec.wraps && !std::isnan(v) && !std::isnan(o)) {
        v = o + validation::column_difference(spec, v, ours[k]);
      }
      rows += ' ';
      rows += num(v);
    }
    rows += "\n";
  }
  return rows;
}

std::string difference_rows(const validation::ColumnSpec& spec, const std::vector<double>& grid,
                            const std::vector<double>& ours, const Band& band) {
  std::string rows;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double m = band.median[k];
    rows += num(grid[k]) + " " + num(difference(spec, ours[k], m)) + " " + num(band.min[k] - m) +
            " " + num(band.max[k] - m) + " " + num(band.envelope[k]) + "\n";
  }
  return rows;
}

// "…/Atmos_01_sim_05.csv" -> "sim_05": the legend names only what differs between lines.
std::string participant_name(const std::string& source) {
  const std::string stem = std::filesystem::path(source).stem().string();
  const auto at = stem.rfind("sim_");
  return at == std::string::npos ? stem : stem.substr(at);
}

// One colour per participant across the whole report, by its number (sim_01 is blue in every
// plot of every case), none of them black, which is ours, or the red of a failure.
std::string participant_colour(const std::string& name) {
  static constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                             "#9467bd", "#8c564b", "#17becf"};
  constexpr int n = static_cast<int>(std::size(kColours));
  int number = 0;
  if (name.starts_with("sim_")) {
    for (char ch : name.substr(4)) {
      if (ch < '0' || ch > '9') break;
      number = number * 10 + (ch - '0');
    }
  }
  if (number <= 0) return "#7f7f7f";  // a source without a participant number: gray
  return kColours[(number - 1) % n];
}

bool any_finite(const std::vector<double>& v) {
  for (double x : v) {
    if (std::isfinite(x)) return true;
  }
  return false;
}

}  // namespace

void add_case_plots(PlotScript& script, const std::string& dir, const std::string& image_folder,
                    CaseReport& report, const validation::Table& ours,
                    const std::vector<validation::Table>& participants) {
  const double t_end = std::min(common_end(participants), end_time(ours));
  const auto grid = grid_times(t_end);
  if (grid.size() < 2) return;
  int block = 0;
  for (const auto& group : groups()) {
    struct Panel {
      const validation::ColumnSpec* spec;
      std::string overlay, diff;
      std::vector<std::string> names;
    };
    std::vector<Panel> panels;
    for (const char* column : group.columns) {
      const auto* spec = validation::find_column_spec(column);
      const auto mine = sample(ours, column, grid, true);
      if (!spec || !any_finite(mine)) continue;
      std::vector<std::vector<double>> parts;
      Panel panel{spec, {}, {}, {}};
      for (const auto& p : participants) {
        if (!p.find(column)) continue;
        parts.push_back(sample(p, column, grid, false));
        panel.names.push_back(participant_name(p.source));
      }
      if (parts.empty()) continue;
      const Band band = participant_band(*spec, participants, grid);
      panel.overlay = overlay_rows(*spec, grid, mine, parts);
      panel.diff = difference_rows(*spec, grid, mine, band);
      panels.push_back(std::move(panel));
    }
    if (panels.empty()) continue;

    const std::string rel = image_folder + "/" + report.id + "_" + group.name + ".png";
    const int rows = static_cast<int>(panels.size());
    script.begin_png((std::filesystem::path(dir) / rel).string(), 1400, 40 + 320 * rows,
                     PlotScript::Renderer::compact);
    // Fixed margins keep the panels of every row aligned whatever their tick labels; each
    // legend sits inside its own panel, boxed over the curves, so it never spills into the next.
    script << "set datafile missing 'NaN'\nset grid\n"
           << "set key inside top left opaque box spacing 1.4 width 2 samplen 3\n"
           << "set lmargin 12\nset rmargin 3\n"
           << "set multiplot layout " << std::to_string(rows) << ",2 title "
           << gp_quote(report.id + ": " + group.caption +
                       " (left: ours and every participant; "
                       "right: minus the participant median)")
           << "\n";
    for (const auto& p : panels) {
      // (append rather than "x" + std::string: GCC 12 raises a false -Wrestrict on the latter)
      const std::string o = std::string("o").append(std::to_string(block));
      const std::string d = std::string("d").append(std::to_string(block));
      ++block;
      script.datablock(o, p.overlay);
      script.datablock(d, p.diff);
      const std::string col(p.spec->name);
      script << "set xlabel 't [s]'\nset ylabel " << gp_quote(col) << "\n"
             << "plot $" << o << " using 1:2 with lines lw 3 lc 'black' title 'gnomon'";
      for (std::size_t i = 0; i < p.names.size(); ++i) {
        script << ", $" << o << " using 1:" << std::to_string(i + 3) << " with lines lw 1 lc rgb '"
               << participant_colour(p.names[i]) << "' title " << gp_quote(p.names[i]);
      }
      script << "\nset ylabel " << gp_quote(col + " - median") << "\n"
             << "plot $" << d
             << " using 1:3:4 with filledcurves fc 'light-cyan' fs solid 1.0 noborder "
                "title 'participants min..max', "
             << "$" << d << " using 1:5 with lines dt 2 lc 'gray40' title 'r = 1', $" << d
             << " using 1:(-$5) with lines dt 2 lc 'gray40' notitle, $" << d
             << " using 1:2 with lines lw 2 lc 'black' title 'gnomon'\n";
    }
    script << "unset multiplot\n";
    report.images.push_back({group.caption, rel});
  }
}

void add_example_plots(PlotScript& script, const std::string& dir, const std::string& image_folder,
                       ExampleReport& report, const validation::Table& ours) {
  const auto* time = ours.find("time");
  if (!time || time->size() < 2) return;
  // Every row the run wrote (the examples' own output interval), not the check cases' grid: an
  // orbit's rows are minutes apart and a run may stop at ground impact between grid points.
  const auto column = [&](const char* name) -> const std::vector<double>* {
    const auto* c = ours.find(name);
    return c && any_finite(*c) ? c : nullptr;
  };
  const auto rows = [&](const std::vector<double>& x, const std::vector<double>& y) {
    std::string r;
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k)
      r += num(x[k]) + " " + num(y[k]) + "\n";
    return r;
  };
  struct Panel {
    const char* name;
    const char* caption;
    const char* x;
    const char* y;
  };
  static const Panel kPanels[] = {
      {"altitude", "Altitude", "time", "altitudeMsl_ft"},
      {"airspeed", "True airspeed", "time", "trueAirspeed_nmi_h"},
      {"track", "Ground track", "longitude_deg", "latitude_deg"},
  };
  int block = 0;
  for (const auto& p : kPanels) {
    const auto* x = column(p.x);
    const auto* y = column(p.y);
    if (!x || !y) continue;
    const std::string rel = image_folder + "/" + report.id + "_" + p.name + ".png";
    script.begin_png((std::filesystem::path(dir) / rel).string(), 900, 420,
                     PlotScript::Renderer::compact);
    const std::string b = std::string("e").append(std::to_string(block++));
    script.datablock(b, rows(*x, *y));
    script << "set datafile missing 'NaN'\nset grid\nset key off\n"
           << "set title "
           << gp_quote(report.id + ": " + p.caption + " (not judged: no participants)")
           << "\nset xlabel " << gp_quote(std::string(p.x) == "time" ? "t [s]" : p.x)
           << "\nset ylabel " << gp_quote(p.y) << "\nplot $" << b
           << " using 1:2 with lines lw 2 lc 'black'\n";
    report.images.push_back({p.caption, rel});
  }
}

}  // namespace gnomon::harness
