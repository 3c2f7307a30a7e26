#pragma once
// A convergence study as a printed table, a CSV file and a log-log plot.
#include <ostream>
#include <string>

#include "studies/convergence.hpp"
#include "studies/gnuplot.hpp"

namespace gnomon::harness {

// The definitions, the runs, then one block per column.
void print_convergence(std::ostream& out, const ConvergenceStudy& study);

// One row per (column, run). Throws runner::OutputError.
void write_convergence_csv(const std::string& path, const ConvergenceStudy& study);

// r_fin against h (or rtol), log-log, one line per column, with the r = 1 line; points at
// rounding level are left out. Nothing is added when no run coarser than the finest has an error
// above rounding; returns whether a plot was added.
bool add_convergence_plot(PlotScript& script, const std::string& png_path,
                          const ConvergenceStudy& study);

}  // namespace gnomon::harness
