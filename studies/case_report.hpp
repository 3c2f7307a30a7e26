#pragma once
// One case of the validation report: run at its defaults and scored against the participants.
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "validation/compare.hpp"
#include "validation/table.hpp"

namespace gnomon::harness {

struct ReportImage {
  std::string caption;
  std::string path;  // relative to the report folder
};

struct CaseReport {
  std::string id;
  std::string title;
  std::string solver;
  double rtol = 0.0;
  double atol = 0.0;
  bool ran = false;   // loaded, ran and was compared
  std::string error;  // one line when !ran
  validation::Report report;
  simulator::RunSummary summary;
  std::vector<ReportImage> images;
  std::string plot_error;  // why this case has no plots, if it has none

  bool inside() const { return ran && report.inside(); }
};

// Called with the trajectories while they still exist, so plots can be drawn from them.
using TrajectoryUse = std::function<void(CaseReport& report, const validation::Table& ours,
                                         const std::vector<validation::Table>& participants)>;

// Never throws for a case that fails to load, run or compare: the report records the error.
CaseReport run_case_report(const std::string& id, const TrajectoryUse& use = {});

// A case beyond the check cases (cases/examples/): run and plotted, not judged, as there are
// no participants to judge it by.
struct ExampleReport {
  std::string id;
  std::string title;
  std::string solver;
  double rtol = 0.0;
  double atol = 0.0;
  bool ran = false;
  std::string error;  // one line when !ran
  simulator::RunSummary summary;
  std::vector<ReportImage> images;
  std::string plot_error;
};

using ExampleTrajectoryUse =
    std::function<void(ExampleReport& report, const validation::Table& ours)>;

// Never throws: a case that fails to load or run records its error.
ExampleReport run_example_report(const std::string& id, const ExampleTrajectoryUse& use = {});

}  // namespace gnomon::harness
