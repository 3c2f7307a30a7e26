#include "studies/validation_report.hpp"

#include <filesystem>

#include "studies/report_html.hpp"
#include "studies/report_plots.hpp"

namespace gnomon::harness {

ReportOutcome write_validation_report(const ReportOptions& options, const Gnuplot& gnuplot,
                                      const ReportProgress& progress) {
  ReportOutcome out;
  HtmlReportInfo info;
  info.version = options.version;
  if (!gnuplot.available()) {
    info.plot_note = kGnuplotMissing;
    out.plot_messages.push_back(kGnuplotMissing);
  }
  const std::string img_dir = "img";
  for (std::size_t i = 0; i < options.cases.size(); ++i) {
    const std::string& id = options.cases[i];
    if (progress) progress(i, options.cases.size(), id);
    TrajectoryUse plot;
    if (gnuplot.available()) {
      plot = [&](CaseReport& r, const validation::Table& ours,
                 const std::vector<validation::Table>& parts) {
        PlotScript script;
        add_case_plots(script, options.dir, img_dir, r, ours, parts);
        std::string error;
        if (!gnuplot.render(script, &error)) {
          r.images.clear();
          r.plot_error = error;
          out.plot_messages.push_back(id + ": " + error);
        }
      };
    }
    out.cases.push_back(run_case_report(id, plot));
  }
  for (std::size_t i = 0; i < options.examples.size(); ++i) {
    const std::string& id = options.examples[i];
    if (progress)
      progress(options.cases.size() + i, options.cases.size() + options.examples.size(), id);
    ExampleTrajectoryUse plot;
    if (gnuplot.available()) {
      plot = [&](ExampleReport& r, const validation::Table& ours) {
        PlotScript script;
        add_example_plots(script, options.dir, img_dir, r, ours);
        std::string error;
        if (!r.images.empty() && !gnuplot.render(script, &error)) {
          r.images.clear();
          r.plot_error = error;
          out.plot_messages.push_back(id + ": " + error);
        }
      };
    }
    out.examples.push_back(run_example_report(id, plot));
  }
  out.all_inside = !out.cases.empty();
  for (const auto& c : out.cases) out.all_inside = out.all_inside && c.inside();
  const std::filesystem::path dir(options.dir);
  write_report_csv((dir / "report.csv").string(), out.cases);
  write_html_report((dir / "index.html").string(), options.dir, out.cases, info, out.examples);
  return out;
}

}  // namespace gnomon::harness
