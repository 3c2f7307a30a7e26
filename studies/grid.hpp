#pragma once
// Trajectories on the 0.1 s comparison grid, and the participants' median and band there. The
// rules are validation::compare's (snap tolerances, unwrapping against the first participant,
// the running spread with a floor), so the harness's numbers agree with `gnomon validate`.
#include <string_view>
#include <vector>

#include "validation/columns.hpp"
#include "validation/table.hpp"

namespace gnomon::harness {

inline constexpr double kGridStep_s = 0.1;

// 0, 0.1, ... up to t_end; a t_end that float jitter puts a hair below a grid time includes it.
std::vector<double> grid_times(double t_end_s);

// Last time of a table, and the latest time all tables reach.
double end_time(const validation::Table& table);
double common_end(const std::vector<validation::Table>& tables);

// A column at each grid time; NaN where the table lacks the column or the time. `ours` selects
// the snap tolerance: our rows are meant to land on the grid, participants' carry float jitter.
std::vector<double> sample(const validation::Table& table, std::string_view column,
                           const std::vector<double>& grid, bool ours);

struct Band {
  std::vector<double> median, min, max;  // NaN where no participant has the time
  // The width r is measured against: running max of (max - min), never below the column floor.
  std::vector<double> envelope;
  int participants = 0;  // files that have the column
};
Band participant_band(const validation::ColumnSpec& spec,
                      const std::vector<validation::Table>& participants,
                      const std::vector<double>& grid);

// a - b with the column's wrapping; NaN if either is NaN.
double difference(const validation::ColumnSpec& spec, double a, double b);

}  // namespace gnomon::harness
