#include "montecarlo/report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "montecarlo/dispersion.hpp"
#include "simulator/output_file.hpp"
#include "studies/gnuplot.hpp"
#include "studies/report_html.hpp"

namespace gnomon::montecarlo {
namespace {

constexpr double kPercentiles[] = {1.0, 50.0, 99.0};

struct Series {
  std::string name;
  std::vector<double> values;  // ok runs, sorted
};

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? names.size() : static_cast<std::size_t>(it - names.begin());
}

std::string file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
  }
  return s;
}

void histogram(harness::PlotScript& gp, const std::string& dir, const Series& s) {
  std::string rows;
  for (const double v : s.values) rows += exact_text(v) + "\n";
  const std::string block = "h_" + file_stem(s.name);
  gp.datablock(block, rows);
  gp.begin_png(dir + "/hist_" + file_stem(s.name) + ".png", 560, 360);
  const double lo = s.values.front(), hi = s.values.back();
  const double width = hi > lo ? (hi - lo) / 30.0 : 1.0;
  gp << "set title " + harness::gp_quote(s.name) + "\nset ylabel 'runs'\nunset key\n"
     << "set style fill solid 0.6\nbw = " + exact_text(width) + "\n"
     << "plot $" + block + " using (bw*floor(($1-(" + exact_text(lo) + "))/bw)+bw/2+(" +
            exact_text(lo) + ")):(1) smooth frequency with boxes\n";
}

}  // namespace

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

std::vector<std::string> default_report_outputs() {
  return {"altitudeMsl_ft", "trueAirspeed_nmi_h", "latitude_deg", "longitude_deg"};
}

namespace {

template <class ValueOf>
Series collect(const std::string& name, const std::vector<RunRecord>& runs, ValueOf value_of) {
  Series s{name, {}};
  for (const auto& r : runs) {
    if (!ok(r)) continue;
    const double v = value_of(r);
    if (std::isfinite(v)) s.values.push_back(v);
  }
  std::sort(s.values.begin(), s.values.end());
  return s;
}

std::vector<Series> collect_series(const BatchLayout& layout, const std::vector<RunRecord>& runs,
                                   const std::vector<std::string>& outputs) {
  std::vector<Series> series;
  for (std::size_t i = 0; i < layout.input_names.size(); ++i) {
    series.push_back(
        collect(layout.input_names[i], runs, [i](const RunRecord& r) { return r.inputs[i]; }));
  }
  for (const auto& name : outputs) {
    const std::size_t i = index_of(layout.output_names, name);
    if (i == layout.output_names.size()) {
      throw std::runtime_error("--report-outputs: \"" + name + "\" is not an output column");
    }
    series.push_back(collect(name, runs, [i](const RunRecord& r) { return r.outputs[i]; }));
  }
  return series;
}

// Writes percentiles.csv and returns the same numbers as an HTML table.
std::string write_percentiles(const std::string& dir, const std::vector<Series>& series) {
  runner::AtomicOutputFile csv(dir + "/percentiles.csv");
  std::string text = "quantity,runs,p1,p50,p99,min,max\n";
  std::string table =
      "<table><tr><th>quantity</th><th>runs</th><th>1 %</th><th>50 %</th>"
      "<th>99 %</th><th>min</th><th>max</th></tr>\n";
  for (const Series& s : series) {
    std::vector<double> row;
    for (const double p : kPercentiles) row.push_back(percentile(s.values, p));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.push_back(s.values.empty() ? nan : s.values.front());
    row.push_back(s.values.empty() ? nan : s.values.back());
    text += s.name + "," + std::to_string(s.values.size());
    table += "<tr><td>" + harness::html_escape(s.name) + "</td><td>" +
             std::to_string(s.values.size()) + "</td>";
    for (const double v : row) {
      text += "," + exact_text(v);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", v);
      table += std::string("<td>") + buf + "</td>";
    }
    text += "\n";
    table += "</tr>\n";
  }
  table += "</table>\n";
  csv.write(text);
  csv.commit();
  return table;
}

void footprint(harness::PlotScript& gp, const std::string& dir, const BatchLayout& layout,
               const std::vector<RunRecord>& runs, std::vector<std::string>& images) {
  const std::size_t lat = index_of(layout.output_names, "latitude_deg");
  const std::size_t lon = index_of(layout.output_names, "longitude_deg");
  if (lat < layout.output_names.size() && lon < layout.output_names.size()) {
    std::string rows;
    for (const auto& r : runs) {
      if (ok(r)) rows += exact_text(r.outputs[lon]) + " " + exact_text(r.outputs[lat]) + "\n";
    }
    gp.datablock("footprint", rows);
    gp.begin_png(dir + "/footprint.png", 560, 480);
    gp << "set title 'final position (footprint)'\nset xlabel 'longitude [deg]'\n"
          "set ylabel 'latitude [deg]'\nunset key\nplot $footprint using 1:2 with points pt 7 ps "
          "0.5\n";
    images.push_back("footprint.png");
  }
}

// One "t p1 p50 p99" row per time index of column c, over the runs that reached it.
std::string envelope_rows(const std::vector<RunRecord>& runs, std::size_t width, std::size_t c,
                          std::size_t rows_max) {
  std::string rows;
  for (std::size_t j = 0; j < rows_max; ++j) {
    std::vector<double> v;
    double t = 0.0;
    for (const auto& r : runs) {
      if (r.trajectory.size() / width <= j) continue;
      t = r.trajectory[j * width];
      v.push_back(r.trajectory[j * width + c]);
    }
    std::sort(v.begin(), v.end());
    rows += exact_text(t) + " " + exact_text(percentile(v, 1)) + " " +
            exact_text(percentile(v, 50)) + " " + exact_text(percentile(v, 99)) + "\n";
  }
  return rows;
}

// Envelopes need every run's rows on one time grid: the rows of runs cut short (a [stop]) end
// early, so each time index uses the runs that reached it.
void envelopes(harness::PlotScript& gp, const std::string& dir, const BatchLayout& layout,
               const std::vector<RunRecord>& runs, std::vector<std::string>& images) {
  const std::size_t width = layout.output_names.size();
  for (const char* name : {"altitudeMsl_ft", "trueAirspeed_nmi_h"}) {
    const std::size_t c = index_of(layout.output_names, name);
    if (c == width) continue;
    std::size_t rows_max = 0;
    for (const auto& r : runs) rows_max = std::max(rows_max, r.trajectory.size() / width);
    if (rows_max == 0) break;
    const std::string rows = envelope_rows(runs, width, c, rows_max);
    const std::string block = "env_" + file_stem(name);
    gp.datablock(block, rows);
    gp.begin_png(dir + "/envelope_" + file_stem(name) + ".png", 720, 400);
    gp << "set title " + harness::gp_quote(std::string(name) + " against time") +
              "\nset xlabel 'time [s]'\nset ylabel " + harness::gp_quote(name) + "\nset key\n"
       << "plot $" + block +
              " using 1:2:4 with filledcurves lc rgb '#b0c4de' title '1-99 %', "
              "$" +
              block + " using 1:3 with lines lw 2 title 'median'\n";
    images.push_back("envelope_" + file_stem(name) + ".png");
  }
}

void write_page(const std::string& dir, const std::string& title,
                const std::vector<RunRecord>& runs, const std::string& table,
                const std::string& note, const std::vector<std::string>& images) {
  std::size_t n_ok = 0;
  for (const auto& r : runs) n_ok += ok(r) ? 1 : 0;
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" +
                     harness::html_escape(title) +
                     "</title><style>body{font-family:sans-serif}td,th{padding:2px 8px;"
                     "text-align:right}</style></head><body>\n<h1>" +
                     harness::html_escape(title) + "</h1>\n<p>" + std::to_string(runs.size()) +
                     " runs, " + std::to_string(runs.size() - n_ok) +
                     " failed; statistics over the runs that finished.</p>\n" + table;
  if (!note.empty()) html += "<p>" + harness::html_escape(note) + "</p>\n";
  for (const auto& img : images) html += "<img src=\"" + img + "\" alt=\"" + img + "\">\n";
  html += "</body></html>\n";
  runner::AtomicOutputFile page(dir + "/index.html");
  page.write(html);
  page.commit();
}

}  // namespace

std::string write_report(const std::string& dir, const std::string& title,
                         const BatchLayout& layout, const std::vector<RunRecord>& runs,
                         const std::vector<std::string>& outputs) {
  const std::vector<Series> series = collect_series(layout, runs, outputs);
  std::filesystem::create_directories(dir);
  const std::string table = write_percentiles(dir, series);

  harness::PlotScript gp;
  std::vector<std::string> images;
  for (const Series& s : series) {
    if (s.values.empty()) continue;
    histogram(gp, dir, s);
    images.push_back("hist_" + file_stem(s.name) + ".png");
  }
  footprint(gp, dir, layout, runs, images);
  envelopes(gp, dir, layout, runs, images);
  std::string note;
  const harness::Gnuplot gnuplot;
  if (!gnuplot.render(gp, &note)) images.clear();

  write_page(dir, title, runs, table, note, images);
  return note;
}

}  // namespace gnomon::montecarlo
