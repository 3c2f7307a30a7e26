// The flat figure: a tangent plane with uniform gravity and no air. A dropped and a thrown body
// against the closed form, the ground-impact stop at the root of the quadratic, and the lat/lon
// labels of docs/planets.md.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/planet/planet_run.hpp"

namespace gnomon::planet_test {
namespace {

constexpr double kG = 9.80665;

std::string flat_case(double h0, double vn, double ve, double vd, double end_s, bool stop) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "[case]\ntitle = flat\nend_time_s = %.17g\noutput_interval_s = 0.1\n"
                "[planet]\nshape = flat\nuniform_gravity_m_s2 = %.17g\n[environment]\n"
                "atmosphere = none\n[initial]\nlatitude_deg = 37.5\nlongitude_deg = -122.25\n"
                "altitude_m = %.17g\nvelocity_ned_m_s = %.17g %.17g %.17g\neuler_deg = 10 5 0\n"
                "body_rate_deg_s = 0 0 0\n%s",
                end_s, kG, h0, vn, ve, vd, stop ? "[stop]\nground_impact = true\n" : "");
  return std::string(buf) + kSphereVehicle;
}

void check_against_closed_form(const CaseRun& r, double h0, double vn, double ve, double vd) {
  double worst = 0.0;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const double t = r.rows[i][0];
    const double north = vn * t, east = ve * t, alt = h0 - vd * t - 0.5 * kG * t * t;
    worst = std::max(
        {worst, std::abs(r.at(i, "eiPosition_m_X") - north),
         std::abs(r.at(i, "eiPosition_m_Y") - east), std::abs(r.at(i, "altitudeMsl_m") - alt),
         std::abs(r.at(i, "eiPosition_m_Z") + alt),
         std::abs(r.at(i, "feVelocity_m_s_Z") - (vd + kG * t)),
         std::abs(r.at(i, "feVelocity_m_s_X") - vn), std::abs(r.at(i, "feVelocity_m_s_Y") - ve)});
    EXPECT_NEAR(r.at(i, "localGravity_m_s2"), kG, 1e-15);
    EXPECT_EQ(r.at(i, "airDensity_kg_m3"), 0.0);
    EXPECT_EQ(r.at(i, "mach"), 0.0);
    EXPECT_EQ(r.at(i, "dynamicPressure_Pa"), 0.0);
  }
  std::printf("  worst position/velocity error %.3e (m, m/s)\n", worst);
  EXPECT_LT(worst, 1e-8 * h0);
}

TEST(Flat, DropMatchesTheClosedForm) {
  const CaseRun r = run_text("flat_drop", flat_case(1000.0, 0, 0, 0, 10.0, false));
  check_against_closed_form(r, 1000.0, 0, 0, 0);
  EXPECT_FALSE(r.summary.result.stopped);
}

TEST(Flat, ThrowStopsAtGroundImpactAtTheRootOfTheQuadratic) {
  const double h0 = 500.0, vn = 30.0, ve = -12.0, vd = -25.0;  // thrown up and north-west
  const CaseRun r = run_text("flat_throw", flat_case(h0, vn, ve, vd, 1000.0, true));
  check_against_closed_form(r, h0, vn, ve, vd);
  const double t_impact = (-vd + std::sqrt(vd * vd + 2 * kG * h0)) / kG;
  ASSERT_TRUE(r.summary.result.stopped);
  EXPECT_EQ(r.summary.result.stop_reason, "ground impact");
  EXPECT_NEAR(r.rows.back()[0], t_impact, 1e-9);
  EXPECT_NEAR(r.summary.result.t_final, t_impact, 1e-9);
  EXPECT_NEAR(r.at(r.rows.size() - 1, "altitudeMsl_m"), 0.0, 1e-7);
  ASSERT_FALSE(r.summary.result.log.empty());
  EXPECT_EQ(r.summary.result.log.back().name, "stop");
  // The rows before the last are on the 0.1 s grid.
  EXPECT_NEAR(r.rows[r.rows.size() - 2][0], 0.1 * std::floor(t_impact / 0.1), 1e-9);
}

TEST(Flat, LatitudeAndLongitudeAreFlat2llaLabels) {
  const CaseRun r = run_text("flat_labels", flat_case(500.0, 30.0, -12.0, -25.0, 5.0, false));
  const double lat0 = 37.5 * std::numbers::pi / 180, lon0 = -122.25 * std::numbers::pi / 180;
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double s = std::sin(lat0), w = std::sqrt(1 - e2 * s * s);
  const double m = a * (1 - e2) / (w * w * w), n = a / w;
  const std::size_t last = r.rows.size() - 1;
  EXPECT_NEAR(r.at(last, "latitude_rad"), lat0 + r.at(last, "eiPosition_m_X") / m, 1e-15);
  EXPECT_NEAR(r.at(last, "longitude_rad"),
              lon0 + r.at(last, "eiPosition_m_Y") / (n * std::cos(lat0)), 1e-15);
  // Euler angles are relative to the plane's NED axes, which do not turn: they stay put.
  EXPECT_NEAR(r.at(last, "eulerAngle_rad_Yaw"), 10 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(r.at(last, "eulerAngle_rad_Pitch"), 5 * std::numbers::pi / 180, 1e-12);
}

}  // namespace
}  // namespace gnomon::planet_test
