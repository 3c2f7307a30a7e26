// The bundled planet cases, each against something it must satisfy from outside the engine:
// the circular orbit against Kepler, the Moon shot against energy conservation in the J2 field
// and its ground-impact stop, the Mars entry against Allen & Eggers' peak deceleration.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/planet/planet_run.hpp"

namespace gnomon::planet_test {
namespace {

CaseRun run_bundled(const std::string& id) {
  simulator::Scenario c = runner::load_case(id);
  CaseRun r;
  r.summary = simulator::run(
      c, [&](std::span<const double> row) { r.rows.emplace_back(row.begin(), row.end()); });
  return r;
}

Vec3<double> position(const CaseRun& r, std::size_t i) {
  return {r.at(i, "eiPosition_m_X"), r.at(i, "eiPosition_m_Y"), r.at(i, "eiPosition_m_Z")};
}
Vec3<double> velocity(const CaseRun& r, std::size_t i) {
  return {r.at(i, "eiVelocity_m_s_X"), r.at(i, "eiVelocity_m_s_Y"), r.at(i, "eiVelocity_m_s_Z")};
}

TEST(BundledCases, EarthOrbitIsTheKeplerCircle) {
  const double mu = 3.986004418e14, radius = 6378137.0 + 400e3;
  const double speed = std::sqrt(mu / radius),
               period = 2 * std::numbers::pi * std::sqrt(radius * radius * radius / mu);
  const CaseRun r = run_bundled("earth_orbit");
  const Vec3<double> p0 = position(r, 0);
  double worst_r = 0, worst_v = 0, worst_pos = 0;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const double t = r.rows[i][0];
    worst_r = std::max(worst_r, std::abs(position(r, i).norm() / radius - 1));
    worst_v = std::max(worst_v, std::abs(velocity(r, i).norm() / speed - 1));
    // Kepler circle: rotation by n t in the orbit plane spanned by r0 and v0.
    const double u = 2 * std::numbers::pi * t / period;
    const Vec3<double> expected =
        radius * (std::cos(u) * p0.normalized() + std::sin(u) * velocity(r, 0).normalized());
    worst_pos = std::max(worst_pos, (position(r, i) - expected).norm() / radius);
  }
  std::printf("  radius %.2e, speed %.2e, position %.2e (relative, worst over 3 orbits)\n", worst_r,
              worst_v, worst_pos);
  EXPECT_LT(worst_r, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_pos, 1e-7);
  EXPECT_NEAR(r.rows.back()[0], 3 * period, 1e-6);
}

TEST(BundledCases, MoonShotConservesEnergyAndStopsAtTheGround) {
  const double mu = 4902.800066e9, re = 1737.4e3, j2 = 202.7e-6;
  const CaseRun r = run_bundled("moon_shot");
  ASSERT_TRUE(r.summary.result.stopped);
  EXPECT_EQ(r.summary.result.stop_reason, "ground impact");
  const std::size_t last = r.rows.size() - 1;
  EXPECT_NEAR(r.at(last, "altitudeMsl_m"), 0.0, 1e-6);
  // Flat-Moon estimate 2 v sin(45) / g with g = mu / R^2: the sphere's curvature lengthens it.
  const double g = mu / (re * re), flat_time = 2 * 353.5533905932738 / g;
  EXPECT_GT(r.rows[last][0], flat_time);
  EXPECT_LT(r.rows[last][0], 1.1 * flat_time);
  // Inertial energy in the J2 field: v^2/2 - mu/r (1 - J2 (R/r)^2 (3 sin^2 phi - 1) / 2).
  auto energy = [&](std::size_t i) {
    const Vec3<double> x = position(r, i), v = velocity(r, i);
    const double rr = x.norm(), s = x.z() / rr;
    return v.squaredNorm() / 2 - mu / rr * (1 - j2 * (re / rr) * (re / rr) * (3 * s * s - 1) / 2);
  };
  double worst = 0;
  for (std::size_t i = 0; i <= last; ++i)
    worst = std::max(worst, std::abs(energy(i) / energy(0) - 1));
  std::printf("  flight %.3f s (flat estimate %.3f s), energy drift %.2e\n", r.rows[last][0],
              flat_time, worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(BundledCases, MarsEntryPeakDecelerationIsAllenEggers) {
  // Allen & Eggers (NACA TR-1381, 1958) for a ballistic entry at constant flight-path angle in an
  // exponential atmosphere: a_max = V_E^2 sin(gamma) / (2 e H), reached at V = V_E / sqrt(e).
  // It neglects gravity, the planet's curvature and rotation, which for this 30 deg entry at
  // 5.5 km/s are worth a few per cent (at 12 deg they would halve the peak); the test allows 5 %.
  const CaseRun r = run_bundled("mars_entry");
  ASSERT_TRUE(r.summary.result.stopped);
  const double mass = 14.593902937206364;  // 1 slug
  double peak = 0, speed_at_peak = 0;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const Vec3<double> f(r.at(i, "aero_bodyForce_N_X"), r.at(i, "aero_bodyForce_N_Y"),
                         r.at(i, "aero_bodyForce_N_Z"));
    if (f.norm() / mass > peak) {
      peak = f.norm() / mass;
      speed_at_peak = r.at(i, "trueAirspeed_m_s");
    }
  }
  const double ve = 5500.0, gamma = 30.0 * std::numbers::pi / 180.0, h = 11100;
  const double expected = ve * ve * std::sin(gamma) / (2 * std::exp(1.0) * h);
  std::printf("  peak deceleration %.2f m/s2 at %.1f m/s; Allen-Eggers %.2f m/s2 at %.1f m/s\n",
              peak, speed_at_peak, expected, ve / std::sqrt(std::exp(1.0)));
  EXPECT_NEAR(peak / expected, 1.0, 0.05);
  EXPECT_NEAR(speed_at_peak / (ve / std::sqrt(std::exp(1.0))), 1.0, 0.05);
}

}  // namespace
}  // namespace gnomon::planet_test
