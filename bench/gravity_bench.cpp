// Gravitation per evaluation: the J2 closed form as it was compiled in before planets were data
// (constants folded in) against the same formula reached through the planet's model switch, and
// spherical harmonics at degree 70 and 360 (Kaula-sized synthetic coefficients: the cost does not
// depend on the values).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/geodesy.hpp"
#include "models/environment/planet.hpp"

namespace {

using gnomon::Mat3;
using gnomon::Vec3;
namespace env = gnomon::environment;

// The J2 function of models/environment/gravity.hpp before this change, for the baseline.
Vec3<double> j2_compiled_in(const Vec3<double>& r_m) {
  constexpr double gm = 3.986004418e14, j2 = 1.08262982e-3, a = 6378137.0;
  const double r2 = r_m.squaredNorm();
  const double r = std::sqrt(r2);
  const double z2_r2 = r_m(2) * r_m(2) / r2;
  const double k = (1.5 * j2 * a * a) / r2;
  const double mu_r3 = gm / (r2 * r);
  const double horizontal = -mu_r3 * (1.0 + k * (1.0 - 5.0 * z2_r2));
  const double vertical = -mu_r3 * (1.0 + k * (3.0 - 5.0 * z2_r2));
  return {horizontal * r_m(0), horizontal * r_m(1), vertical * r_m(2)};
}

// A point that moves a little every call, so nothing is hoisted out of the loop.
Vec3<double> point(int i) {
  return {4.1e6 + (i & 1023), -3.3e6, 4.4e6 - (i & 511)};
}

void J2CompiledIn(benchmark::State& state) {
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(j2_compiled_in(point(++i)));
}
BENCHMARK(J2CompiledIn);

void J2ThroughPlanet(benchmark::State& state) {
  const env::Planet p = *env::planet_preset("wgs84");
  const Mat3<double> c = Mat3<double>::Identity();
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(env::gravitation_eci(p, point(++i), c, c));
}
BENCHMARK(J2ThroughPlanet);

env::SphericalHarmonics kaula_field(int n_max) {
  std::vector<double> c(env::SphericalHarmonics::index(n_max + 1, 0), 0.0), s(c.size(), 0.0);
  c[0] = 1.0;
  for (int n = 2; n <= n_max; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double kaula = 1e-5 / (static_cast<double>(n) * n);
      c[env::SphericalHarmonics::index(n, m)] = kaula * std::cos(1.0 + n * 0.7 + m * 1.3);
      if (m > 0) s[env::SphericalHarmonics::index(n, m)] = kaula * std::sin(2.0 + n * 0.3 + m);
    }
  }
  return env::SphericalHarmonics(3.986004418e14, 6378137.0, n_max, c, s);
}

void Harmonics(benchmark::State& state) {
  const env::SphericalHarmonics field = kaula_field(static_cast<int>(state.range(0)));
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(field.acceleration(point(++i)));
}
BENCHMARK(Harmonics)->Arg(2)->Arg(20)->Arg(70)->Arg(360)->Unit(benchmark::kMicrosecond);

// The exact Jacobian passes 13 derivative directions through it.
void HarmonicsAd13(benchmark::State& state) {
  const env::SphericalHarmonics field = kaula_field(static_cast<int>(state.range(0)));
  int i = 0;
  for (auto _ : state) {
    const Vec3<double> r0 = point(++i);
    Vec3<gnomon::AD> r;
    for (int k = 0; k < 3; ++k) r(k) = gnomon::AD(r0(k), 13, k);
    benchmark::DoNotOptimize(field.acceleration(r));
  }
}
BENCHMARK(HarmonicsAd13)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
