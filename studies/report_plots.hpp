#pragma once
// The report's trajectory plots for one case: ours over every participant, and ours minus the
// participant median inside the participants' band.
#include <string>
#include <vector>

#include "studies/case_report.hpp"
#include "studies/gnuplot.hpp"
#include "validation/table.hpp"

namespace gnomon::harness {

// Adds one PNG per group that has data (altitude, latitude/longitude, Euler angles, body
// rates, airspeed) as `<dir>/<image_folder>/<case>_<group>.png`, and lists them in
// report.images (paths relative to dir).
void add_case_plots(PlotScript& script, const std::string& dir, const std::string& image_folder,
                    CaseReport& report, const validation::Table& ours,
                    const std::vector<validation::Table>& participants);

// An example's plots, ours alone: altitude, true airspeed and the ground track, as
// `<dir>/<image_folder>/<case>_<group>.png`, listed in report.images.
void add_example_plots(PlotScript& script, const std::string& dir, const std::string& image_folder,
                       ExampleReport& report, const validation::Table& ours);

}  // namespace gnomon::harness
