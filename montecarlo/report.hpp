#pragma once
// `gnomon mc --report DIR`: one HTML page over a finished batch. Percentiles (1, 50, 99) and a
// histogram of every sampled input and of the chosen outputs, the footprint of the final
// positions (latitude against longitude), and with --trajectories all the altitude and true
// airspeed envelopes against time (1-99 % band and median). Plots through gnuplot
// (studies/gnuplot.hpp); without gnuplot the page still has its tables.
#include <string>
#include <vector>

#include "montecarlo/run_record.hpp"

namespace gnomon::montecarlo {

// Percentile p (0-100) of sorted values, by linear interpolation between order statistics at
// rank (n - 1) p / 100 (numpy's default); NaN for no values.
double percentile(const std::vector<double>& sorted, double p);

// The outputs a report shows unless asked for others.
std::vector<std::string> default_report_outputs();

// Writes DIR/index.html, DIR/percentiles.csv and the PNGs. Only runs with status ok enter the
// statistics. Returns a note for the summary ("gnuplot not found: ...") or empty. Throws
// std::runtime_error for an output name the batch does not have, or an unwritable DIR.
std::string write_report(const std::string& dir, const std::string& title,
                         const BatchLayout& layout, const std::vector<RunRecord>& runs,
                         const std::vector<std::string>& outputs);

}  // namespace gnomon::montecarlo
