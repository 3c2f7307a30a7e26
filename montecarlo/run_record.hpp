#pragma once
// One run of a batch as it is journalled and written: plain data in the summary's field order.
#include <cstdint>
#include <string>
#include <vector>

namespace gnomon::montecarlo {

// The summary's columns, fixed for a batch by its nominal scenario.
struct BatchLayout {
  std::vector<std::string> input_names;   // the dispersed parameters
  std::vector<std::string> output_names;  // every output column, NASA names
  std::vector<std::string> event_names;   // "event.NAME.fired_at_s" per event the case can fire
};

struct RunRecord {
  std::uint64_t run = 0;
  std::uint64_t seed = 0;  // the run's own seed (random.hpp run_seed)
  std::string status;      // ok, input_rejected, trim_failed, solver_failed, failed
  std::string message;     // empty when ok
  std::vector<double> inputs;
  std::vector<double> outputs;      // final row in NASA units; NaN when the run failed
  std::vector<double> event_times;  // first time each event fired [s]; NaN if it did not
  std::int64_t steps = 0;
  std::int64_t rhs_evals = 0;
  double wall_time_s = 0.0;
  // --trajectories all: every output row (NASA units), row-major, output_names.size() wide.
  std::vector<double> trajectory;
};

inline bool ok(const RunRecord& r) {
  return r.status == "ok";
}

}  // namespace gnomon::montecarlo
