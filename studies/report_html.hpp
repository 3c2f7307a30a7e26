#pragma once
// The validation report as one self-contained HTML page (inline CSS, PNGs embedded as data:
// URIs, no scripts), and the same r tables as CSV.
#include <string>
#include <vector>

#include "studies/case_report.hpp"

namespace gnomon::harness {

struct HtmlReportInfo {
  std::string version;
  std::string plot_note;  // e.g. "gnuplot not found: plots skipped"; empty when plots were made
};

// `dir` is the report folder the image paths are relative to. Throws runner::OutputError.
// The examples follow the check cases in a section of their own, with plots and no verdict.
void write_html_report(const std::string& path, const std::string& dir,
                       const std::vector<CaseReport>& cases, const HtmlReportInfo& info,
                       const std::vector<ExampleReport>& examples = {});

// One row per case and column: case, column, r, t_worst, max_error, max_spread, participants,
// key, judged; a case that did not run has one row with its error.
void write_report_csv(const std::string& path, const std::vector<CaseReport>& cases);

std::string html_escape(const std::string& s);

}  // namespace gnomon::harness
