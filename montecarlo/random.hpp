#pragma once
// Counter-based random numbers for Monte Carlo: every number of run k is a pure function of
// (batch seed, k, draw index), so a run never depends on which thread or rank ran it, nor on
// the runs before it. The mixer is SplitMix64's output function (Steele, Lea, Flood 2014);
// the transforms to uniform and normal variates are written here rather than taken from
// <random>, whose distributions are implementation-defined.
#include <cstdint>

namespace gnomon::montecarlo {

// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
std::uint64_t mix64(std::uint64_t x);

// The seed of run k of a batch seeded with `batch_seed`: the summary's `seed` field.
std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t run);

// Draw `index` of a run, uniform on the open interval (0, 1) (53-bit resolution).
double uniform_open(std::uint64_t seed, std::uint64_t index);

// Standard normal variate `index` of a run (Box-Muller on uniform draws 2*index, 2*index + 1).
double standard_normal(std::uint64_t seed, std::uint64_t index);

// The standard normal CDF and its inverse (0 < p < 1).
double normal_cdf(double z);
double normal_quantile(double p);

}  // namespace gnomon::montecarlo
