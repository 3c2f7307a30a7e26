#include "studies/report_html.hpp"

#include <cmath>
#include <filesystem>

#include "studies/base64.hpp"
#include "studies/csv_writer.hpp"
#include "studies/format.hpp"

namespace gnomon::harness {

namespace {

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 8px}
td.n{text-align:right;font-family:monospace}th{background:#eee}
.pass{color:#fff;background:#2a7a2a;padding:1px 6px}.fail{color:#fff;background:#b22;padding:1px 6px}.undecided{color:#fff;background:#666;padding:1px 6px}
.note{color:#555}figure{margin:1em 0}img{max-width:100%}section{border-top:2px solid #ccc;margin-top:2em})";

std::string verdict(const CaseReport& c) {
  if (!c.ran) return "<span class=\"fail\">FAILED</span>";
  switch (c.report.verdict()) {
    case validation::Verdict::inside:
      return "<span class=\"pass\">INSIDE</span>";
    case validation::Verdict::not_decided:
      return "<span class=\"undecided\">NOT DECIDED</span> (no key column has two participants)";
    case validation::Verdict::incomplete:
      return "<span class=\"fail\">INCOMPLETE</span> (" +
             html_escape(validation::incomplete_reason(c.report)) + ")";
    case validation::Verdict::outside:
      break;
  }
  return "<span class=\"fail\">OUTSIDE</span>";
}

// A ratio cell, bold when it is a judged column above 1.
std::string ratio_cell(double v, bool judged) {
  const bool bad = judged && !(v <= 1.0);
  return "<td class=\"n\">" + std::string(bad ? "<b>" : "") + fmt("%.4g", v) + (bad ? "</b>" : "") +
         "</td>";
}

void r_table(std::string& h, const CaseReport& c) {
  h += "<table class=\"r\"><tr><th>column</th><th>r</th><th>t worst [s]</th><th>r_w</th>"
       "<th>t worst r_w [s]</th><th>inside fraction</th><th>max |error|</th>"
       "<th>max spread</th><th>participants</th><th>key</th></tr>\n";
  for (const auto& col : c.report.columns) {
    const bool judged = c.report.judged(col);
    // Full precision in attributes, so the numbers can be checked against `validate`.
    h += "<tr data-case=\"" + html_escape(c.id) + "\" data-column=\"" + html_escape(col.column) +
         "\" data-r=\"" + exact(col.r, "nan") + "\" data-r-w=\"" + exact(col.r_w, "nan") +
         "\" data-inside=\"" + exact(col.inside_fraction, "nan") + "\"><td>" +
         html_escape(col.column) + "</td>" + ratio_cell(col.r, judged) + "<td class=\"n\">" +
         fmt("%.1f", col.t_worst) + "</td>" + ratio_cell(col.r_w, judged) + "<td class=\"n\">" +
         fmt("%.1f", col.t_worst_w) + "</td><td class=\"n\">" + fmt("%.3f", col.inside_fraction) +
         "</td><td class=\"n\">" + fmt("%.4e", col.max_error) + "</td><td class=\"n\">" +
         fmt("%.4e", col.max_spread) + "</td><td class=\"n\">" + std::to_string(col.participants) +
         "</td><td>" +
         (col.key ? (judged ? "key" : "key (one participant)")
                  : (col.participants < 2 ? "not judged (one participant)" : "")) +
         "</td></tr>\n";
  }
  h += "</table>\n";
}

std::string max_key_r_w(const CaseReport& c) {
  const auto* w = c.ran ? c.report.worst_key_r_w() : nullptr;
  return w ? fmt("%.3g", w->r_w) + " (" + html_escape(w->column) + ")" : "-";
}

std::string lowest_inside(const CaseReport& c) {
  const auto* w = c.ran ? c.report.lowest_key_inside_fraction() : nullptr;
  return w ? fmt("%.3f", w->inside_fraction) + " (" + html_escape(w->column) + ")" : "-";
}

std::string non_key_over_one(const CaseReport& c) {
  if (!c.ran) return "-";
  const auto over = c.report.non_key_over_one();
  if (over.empty()) return "none";
  std::string s = std::to_string(over.size()) + ":";
  for (std::size_t i = 0; i < over.size(); ++i) {
    s += (i ? ", " : " ") + html_escape(over[i]->column) + " " + fmt("%.3g", over[i]->r);
  }
  return s;
}

void figures(std::string& h, const std::string& dir, const std::string& id,
             const std::vector<ReportImage>& images) {
  for (const auto& img : images) {
    const std::string png = read_binary_file((std::filesystem::path(dir) / img.path).string());
    if (png.empty()) continue;
    h += "<figure><img alt=\"" + html_escape(id + " " + img.caption) +
         "\" src=\"data:image/png;base64," + base64_encode(png) + "\"><figcaption>" +
         html_escape(img.caption) + " (" + html_escape(img.path) + ")</figcaption></figure>\n";
  }
}

void examples_section(std::string& h, const std::string& dir,
                      const std::vector<ExampleReport>& examples) {
  if (examples.empty()) return;
  h += "<section id=\"examples\"><h2>Beyond the check cases</h2>\n<p class=\"note\">The cases "
       "in cases/examples/ have no participant data, so they are run and plotted, not judged; "
       "each is checked against a closed form by its own test (README, docs/planets.md).</p>\n";
  for (const auto& e : examples) {
    h += "<h3 id=\"" + html_escape(e.id) + "\">" + html_escape(e.id) + " &mdash; " +
         html_escape(e.title) + "</h3>\n";
    if (!e.ran) {
      h += "<p>" + html_escape(e.error) + "</p>\n";
      continue;
    }
    const auto& st = e.summary.result.stats;
    h += "<p>" + html_escape(e.solver) + ", rtol " + fmt("%.0e", e.rtol) + ", atol " +
         fmt("%.0e", e.atol) + "; " + std::to_string(st.steps) + " steps; " +
         fmt("%.3f", e.summary.wall_time_s) +
         " s; ends at t = " + fmt("%.6g", e.summary.result.t_final) + " s" +
         (e.summary.result.stopped ? " (stopped: " + html_escape(e.summary.result.stop_reason) + ")"
                                   : std::string()) +
         "</p>\n";
    if (!e.plot_error.empty()) h += "<p class=\"note\">" + html_escape(e.plot_error) + "</p>\n";
    figures(h, dir, e.id, e.images);
  }
  h += "</section>\n";
}

void case_section(std::string& h, const std::string& dir, const CaseReport& c) {
  h += "<section id=\"" + html_escape(c.id) + "\"><h2>" + html_escape(c.id) + " &mdash; " +
       html_escape(c.title) + " " + verdict(c) + "</h2>\n";
  if (!c.ran) {
    h += "<p>" + html_escape(c.error) + "</p></section>\n";
    return;
  }
  const auto& st = c.summary.result.stats;
  h += "<p>" + html_escape(c.solver) + ", rtol " + fmt("%.0e", c.rtol) + ", atol " +
       fmt("%.0e", c.atol) + "; " + std::to_string(st.steps) + " steps, " +
       std::to_string(st.rhs_evals) + " right-hand sides, " + std::to_string(st.jac_evals) +
       " Jacobians; " + fmt("%.3f", c.summary.wall_time_s) + " s; max key r " +
       fmt("%.3g", c.report.max_key_r()) + "; max key r_w " + max_key_r_w(c) +
       "; lowest key inside fraction " + lowest_inside(c) +
       "; non-key columns with r &gt; 1: " + non_key_over_one(c) + "</p>\n";
  r_table(h, c);
  for (const auto& n : c.report.notes) h += "<p class=\"note\">note: " + html_escape(n) + "</p>\n";
  if (!c.plot_error.empty()) h += "<p class=\"note\">" + html_escape(c.plot_error) + "</p>\n";
  figures(h, dir, c.id, c.images);
  h += "</section>\n";
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

void write_html_report(const std::string& path, const std::string& dir,
                       const std::vector<CaseReport>& cases, const HtmlReportInfo& info,
                       const std::vector<ExampleReport>& examples) {
  std::size_t inside = 0;
  for (const auto& c : cases) inside += c.inside() ? 1 : 0;
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>Gnomon validation report</title><style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>Gnomon against the NASA TM-2015-218675 atmospheric check "
       "cases</h1>\n<p>gnomon " +
       html_escape(info.version) + ": " + std::to_string(inside) + " of " +
       std::to_string(cases.size()) +
       " cases inside the participant envelope.</p>\n<p class=\"note\">r = max over the 0.1 s "
       "grid of |ours &minus; participant median| / max(running max of the participants' spread, "
       "column floor). A case is inside when r &le; 1 on every key column that has two or more "
       "participants and the run reaches the participants' common end (otherwise INCOMPLETE). "
       "r_w divides by the largest spread within &plusmn;5 s of t instead; the inside fraction "
       "is the share of grid points where ours lies within the participants' [min, max]. Both "
       "are reported, not part of the verdict.</p>\n";
  if (!info.plot_note.empty()) h += "<p class=\"note\">" + html_escape(info.plot_note) + "</p>\n";
  h += "<table><tr><th>case</th><th>title</th><th>solver</th><th>max key r</th>"
       "<th>max key r_w</th><th>lowest key inside fraction</th><th>non-key columns with r &gt; "
       "1</th><th>verdict</th><th>run time [s]</th></tr>\n";
  for (const auto& c : cases) {
    h += "<tr><td><a href=\"#" + html_escape(c.id) + "\">" + html_escape(c.id) + "</a></td><td>" +
         html_escape(c.title) + "</td><td>" + html_escape(c.solver) + "</td><td class=\"n\">" +
         (c.ran ? fmt("%.3g", c.report.max_key_r()) : "-") + "</td><td class=\"n\">" +
         max_key_r_w(c) + "</td><td class=\"n\">" + lowest_inside(c) + "</td><td>" +
         non_key_over_one(c) + "</td><td>" + verdict(c) + "</td><td class=\"n\">" +
         (c.ran ? fmt("%.3f", c.summary.wall_time_s) : "-") + "</td></tr>\n";
  }
  h += "</table>\n";
  for (const auto& c : cases) case_section(h, dir, c);
  examples_section(h, dir, examples);
  h += "</body></html>\n";
  write_file_atomically(path, h);
}

void write_report_csv(const std::string& path, const std::vector<CaseReport>& cases) {
  CsvWriter csv({"case", "column", "r", "t_worst_s", "r_w", "t_worst_w_s", "inside_fraction",
                 "max_error", "max_spread", "participants", "key", "judged", "case_inside",
                 "error"});
  for (const auto& c : cases) {
    if (!c.ran) {
      csv.row({c.id, "", "", "", "", "", "", "", "", "", "", "", "no", c.error});
      continue;
    }
    // An incomplete run is not inside; its error field says how far it got.
    const std::string note = c.report.complete ? std::string() : validation::verdict_text(c.report);
    for (const auto& col : c.report.columns) {
      csv.row({c.id, col.column, exact(col.r, "nan"), exact(col.t_worst, "nan"),
               exact(col.r_w, "nan"), exact(col.t_worst_w, "nan"),
               exact(col.inside_fraction, "nan"), exact(col.max_error, "nan"),
               exact(col.max_spread, "nan"), std::to_string(col.participants),
               col.key ? "yes" : "no", c.report.judged(col) ? "yes" : "no",
               c.inside() ? "yes" : "no", note});
    }
  }
  csv.write(path);
}

}  // namespace gnomon::harness
