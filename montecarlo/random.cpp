#include "montecarlo/random.hpp"

#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <numbers>

namespace gnomon::montecarlo {
namespace {
// SplitMix64's increment, the odd integer nearest 2^64 / golden ratio.
constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;
}  // namespace

std::uint64_t mix64(std::uint64_t x) {
  x += kGamma;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t run) {
  // Two rounds, so nearby batch seeds do not give overlapping run seeds.
  return mix64(mix64(batch_seed) ^ mix64(run ^ 0x6a09e667f3bcc909ULL));
}

double uniform_open(std::uint64_t seed, std::uint64_t index) {
  // The index-th output of a SplitMix64 stream started at `seed`.
  const std::uint64_t bits = mix64(seed + (index + 1) * kGamma);
  // The top 53 bits, centred in their interval: never 0 or 1, so log() below is finite.
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

double standard_normal(std::uint64_t seed, std::uint64_t index) {
  const double u1 = uniform_open(seed, 2 * index);
  const double u2 = uniform_open(seed, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double normal_quantile(double p) {
  return -std::numbers::sqrt2 * boost::math::erfc_inv(2.0 * p);
}

}  // namespace gnomon::montecarlo
