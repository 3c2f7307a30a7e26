#pragma once
// A noise input held constant over a fixed sample grid, as state components that only time
// events change: at t0 + k * interval (k = 1, 2, ...) sample k is written into
// y[offset, offset + count). The components' derivatives are zero, so between samples the
// integrator sees a smooth system and the loop's restart at every sample keeps any step from
// straddling a jump; the noise is never smeared, whatever the step-size control does.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "simulator/run_loop.hpp"

namespace gnomon::events {

struct PiecewiseNoise {
  std::string name;  // of the time events, as logged
  double t0 = 0.0;
  double interval_s = 0.0;
  std::size_t offset = 0;
  std::size_t count = 0;
  // Writes sample k (count values). A pure function of k, so the run holds no generator state.
  std::function<void(std::uint64_t k, std::span<double> out)> sample;
};

// Schedules sample 1 at t0 + interval; each sample schedules the next, so the queue holds one
// pending sample however long the run. Sample 0 belongs in the initial state.
void add_piecewise_noise(RunLoop& loop, PiecewiseNoise noise);

}  // namespace gnomon::events
