#pragma once
// `gnomon validate --all --report DIR`: every case run, scored and plotted, then written as
// DIR/index.html (self-contained), DIR/report.csv and DIR/img/*.png.
#include <functional>
#include <string>
#include <vector>

#include "studies/case_report.hpp"
#include "studies/gnuplot.hpp"

namespace gnomon::harness {

struct ReportOptions {
  std::string dir;
  std::vector<std::string> cases;
  std::string version;
  std::vector<std::string> examples = {};  // cases/examples/: run and plotted, not judged
};

struct ReportOutcome {
  std::vector<CaseReport> cases;
  std::vector<ExampleReport> examples;
  bool all_inside = false;  // every case ran and is inside the envelope
  // One line per plotting problem (gnuplot missing or failing), for stderr.
  std::vector<std::string> plot_messages;
};

using ReportProgress =
    std::function<void(std::size_t index, std::size_t total, const std::string& case_id)>;

// Throws runner::OutputError when the report files cannot be written.
ReportOutcome write_validation_report(const ReportOptions& options, const Gnuplot& gnuplot,
                                      const ReportProgress& progress = {});

}  // namespace gnomon::harness
