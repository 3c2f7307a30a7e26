#pragma once
// The right-hand-side benchmark's loop (eom_bench), apart from the cases it times.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/case_state.hpp"

namespace gnomon::bench {

// A solver never asks twice at one state; alternating between two keeps a vehicle that reuses
// work at an unchanged state (the rocket's inertia model) from looking faster than it is.
inline void time_rhs(benchmark::State& state, CaseState& s) {
  std::vector<double> ydot(s.y.size());
  std::vector<double> y2 = s.y;
  for (double& v : y2) v = v * (1.0 + 1e-9) + 1e-12;
  bool other = false;
  for (auto _ : state) {
    s.system.rhs(s.t, other ? y2 : s.y, ydot);
    other = !other;
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace gnomon::bench
