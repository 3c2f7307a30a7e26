// J2: the secular regression of the ascending node of a low orbit against the first-order rate
//   dOmega/dt = -3/2 n J2 (R / p)^2 cos i.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/planet/planet_run.hpp"

namespace gnomon::planet_test {
namespace {

TEST(J2, NodalRegressionMatchesTheFirstOrderRate) {
  const double mu = 3.986004418e14, re = 6378137.0, j2 = 1.08262982e-3;
  const double alt = 700e3, incl = 51.6 * std::numbers::pi / 180.0;
  const double r0 = re + alt, v0 = std::sqrt(mu / r0);
  const double days = 2.0;
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "[case]\ntitle = j2 node\nend_time_s = %.17g\noutput_interval_s = 60\n"
      "[planet]\nrotation_rate_rad_s = 0\ngravity = j2\n[environment]\natmosphere = none\n"
      "[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_m = %.17g\n"
      "velocity_ned_m_s = %.17g %.17g 0\neuler_deg = 0 0 0\nbody_rate_deg_s = 0 0 0\n"
      "[solver]\nrtol = 1e-10\n",
      days * 86400.0, alt, v0 * std::sin(incl), v0 * std::cos(incl));
  const CaseRun r = run_text("j2_node", std::string(buf) + kSphereVehicle);

  // Least-squares line through the osculating node: its short-period wobble averages out.
  double st = 0, so = 0, stt = 0, sto = 0, prev = 0, unwrap = 0;
  const double n_rows = static_cast<double>(r.rows.size());
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const Vec3<double> x(r.at(i, "eiPosition_m_X"), r.at(i, "eiPosition_m_Y"),
                         r.at(i, "eiPosition_m_Z"));
    const Vec3<double> v(r.at(i, "eiVelocity_m_s_X"), r.at(i, "eiVelocity_m_s_Y"),
                         r.at(i, "eiVelocity_m_s_Z"));
    const Vec3<double> h = x.cross(v);
    double node = std::atan2(h.x(), -h.y()) + unwrap;
    if (i > 0 && node - prev > std::numbers::pi)
      unwrap -= 2 * std::numbers::pi, node -= 2 * std::numbers::pi;
    if (i > 0 && node - prev < -std::numbers::pi)
      unwrap += 2 * std::numbers::pi, node += 2 * std::numbers::pi;
    prev = node;
    const double t = r.rows[i][0];
    st += t, so += node, stt += t * t, sto += t * node;
  }
  const double slope = (n_rows * sto - st * so) / (n_rows * stt - st * st);
  // Osculating elements at t = 0: circular, a = r0 by vis-viva.
  const double a = r0, n = std::sqrt(mu / (a * a * a));
  const double expected = -1.5 * n * j2 * (re / a) * (re / a) * std::cos(incl);
  std::printf("  node rate %.6e rad/s, first-order %.6e rad/s (%.3f %%)\n", slope, expected,
              100.0 * (slope / expected - 1.0));
  EXPECT_NEAR(slope / expected, 1.0, 0.01);
}

}  // namespace
}  // namespace gnomon::planet_test
