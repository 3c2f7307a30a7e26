// Two-body orbit (point mass, non-rotating sphere, no air) against the closed-form Kepler
// solution over 10 orbits, with the conservation of energy and angular momentum.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/planet/planet_run.hpp"

namespace gnomon::planet_test {
namespace {

constexpr double kMu = 3.986004418e14;
constexpr double kR = 6378137.0;
constexpr double kAltitude = 500e3;
constexpr double kE = 0.1;
constexpr double kIncl = 30.0 * std::numbers::pi / 180.0;

struct Orbit {
  double rp = kR + kAltitude;  // starts at perigee
  double a = rp / (1.0 - kE);
  double vp = std::sqrt(kMu * (1.0 + kE) / rp);
  double period = 2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu);
};

std::string orbit_case(const Orbit& o) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "[case]\ntitle = two-body\nend_time_s = %.17g\noutput_interval_s = %.17g\n"
                "[planet]\nshape = sphere\nradius_m = %.17g\nrotation_rate_rad_s = 0\n"
                "gravity = point_mass\ngm_m3_s2 = %.17g\n[environment]\natmosphere = none\n"
                "[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_m = %.17g\n"
                "velocity_ned_m_s = %.17g %.17g 0\neuler_deg = 0 0 0\nbody_rate_deg_s = 0 0 0\n",
                10.0 * o.period, o.period / 40.0, kR, kMu, kAltitude, o.vp * std::sin(kIncl),
                o.vp * std::cos(kIncl));
  return std::string(buf) + kSphereVehicle;
}

// Kepler: r(t) in the perifocal frame P = r0 / |r0|, Q = v0 / |v0| (perpendicular at perigee).
Vec3<double> kepler(const Orbit& o, double t, const Vec3<double>& p_hat,
                    const Vec3<double>& q_hat) {
  const double n = std::sqrt(kMu / (o.a * o.a * o.a));
  const double m = std::fmod(n * t, 2.0 * std::numbers::pi);
  double e_anom = m;
  for (int i = 0; i < 50; ++i)
    e_anom -= (e_anom - kE * std::sin(e_anom) - m) / (1 - kE * std::cos(e_anom));
  const double x = o.a * (std::cos(e_anom) - kE);
  const double y = o.a * std::sqrt(1 - kE * kE) * std::sin(e_anom);
  return x * p_hat + y * q_hat;
}

struct Errors {
  double position = 0, energy = 0, momentum = 0;
};

Errors run_orbit(std::optional<solvers::Method> method) {
  const Orbit o;
  const CaseRun r = run_text("two_body", orbit_case(o), method);
  auto pos = [&](std::size_t i) {
    return Vec3<double>(r.at(i, "eiPosition_m_X"), r.at(i, "eiPosition_m_Y"),
                        r.at(i, "eiPosition_m_Z"));
  };
  auto vel = [&](std::size_t i) {
    return Vec3<double>(r.at(i, "eiVelocity_m_s_X"), r.at(i, "eiVelocity_m_s_Y"),
                        r.at(i, "eiVelocity_m_s_Z"));
  };
  const Vec3<double> p_hat = pos(0).normalized();
  const Vec3<double> q_hat = vel(0).normalized();
  EXPECT_NEAR(p_hat.dot(q_hat), 0.0, 1e-15);
  const double energy0 = o.vp * o.vp / 2 - kMu / o.rp;  // closed form at perigee
  const double h0 = o.rp * o.vp;
  Errors e;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const double t = r.rows[i][0];
    const Vec3<double> x = pos(i), v = vel(i);
    e.position = std::max(e.position, (x - kepler(o, t, p_hat, q_hat)).norm() / x.norm());
    const double energy = v.squaredNorm() / 2 - kMu / x.norm();
    e.energy = std::max(e.energy, std::abs((energy - energy0) / energy0));
    e.momentum = std::max(e.momentum, std::abs((x.cross(v).norm() - h0) / h0));
  }
  EXPECT_NEAR(r.rows.back()[0], 10.0 * o.period, 1e-6);
  std::printf(
      "  position %.3e, energy %.3e, angular momentum %.3e (relative, max over 10 orbits)\n",
      e.position, e.energy, e.momentum);
  return e;
}

TEST(TwoBody, CvodeAdamsMatchesKeplerOverTenOrbits) {
  const Errors e = run_orbit(solvers::Method::cvode_adams);
  EXPECT_LE(e.position, 1e-7);
  EXPECT_LE(e.energy, 2e-10);
  EXPECT_LE(e.momentum, 2e-10);
}

TEST(TwoBody, DefaultSolverMatchesKeplerOverTenOrbits) {
  const Errors e = run_orbit({});
  EXPECT_LE(e.position, 1e-6);
  EXPECT_LE(e.energy, 1e-8);
  EXPECT_LE(e.momentum, 1e-8);
}

}  // namespace
}  // namespace gnomon::planet_test
