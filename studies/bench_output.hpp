#pragma once
// Benchmark results as JSON, CSV, a terminal table and work-precision diagrams.
#include <ostream>
#include <string>
#include <vector>

#include "studies/bench_loop.hpp"
#include "studies/gnuplot.hpp"

namespace gnomon::harness {

struct BenchMeta {
  std::string version;
  int repeat = 1;
  bool suite = false;
  double total_run_time_s = 0.0;  // sum of the minimum run times of the successful runs
  double elapsed_s = 0.0;         // the whole command, loading and scoring included
};

// Throws runner::OutputError.
void write_bench_json(const std::string& path, const std::vector<BenchRecord>& records,
                      const BenchMeta& meta);
void write_bench_csv(const std::string& path, const std::vector<BenchRecord>& records);

void print_bench_table(std::ostream& out, const std::vector<BenchRecord>& records);

// Sum of wall_min_s over the successful runs.
double total_run_time(const std::vector<BenchRecord>& records);

// Case ids in first-seen order.
std::vector<std::string> bench_cases(const std::vector<BenchRecord>& records);

// Max key r, max altitude error against the participant median and against the tightest run,
// each against the minimum wall time, log-log, one line per solver, for one case. Returns false
// (nothing added) when no run of the case succeeded.
bool add_work_precision_plot(PlotScript& script, const std::string& png_path,
                             const std::string& case_id, const std::vector<BenchRecord>& records);

}  // namespace gnomon::harness
