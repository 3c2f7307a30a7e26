// A rotating sphere: the eastward deflection of a body dropped from 30 000 ft at rest relative to
// the planet, against the first-order Coriolis formula D = omega g t^3 cos(lat) / 3. The formula
// drops terms of relative size omega^2 R / g (the centrifugal acceleration, which changes the
// effective gravity) and h / R (it treats the ground as flat and the height as negligible), so
// the test allows exactly that sum.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/planet/planet_run.hpp"

namespace gnomon::planet_test {
namespace {

TEST(RotatingSphere, DropDeflectsEastByTheCoriolisFormula) {
  const double g = 9.80665, omega = 7.292115e-5, radius = 6378137.0;
  const double h0 = 30000 * 0.3048, lat = 30.0 * std::numbers::pi / 180.0;
  const std::string text =
      std::string("[case]\ntitle = coriolis\nend_time_s = 100\n[planet]\nshape = sphere\n") +
      "radius_m = 6378137\nrotation_rate_rad_s = 7.292115e-5\ngravity = uniform\n" +
      "uniform_gravity_m_s2 = 9.80665\n[environment]\natmosphere = none\n[stop]\n" +
      "ground_impact = true\n[initial]\nlatitude_deg = 30\nlongitude_deg = 0\n" +
      "altitude_ft = 30000\nvelocity_ned_m_s = 0 0 0\neuler_deg = 0 0 0\n" +
      "body_rate_deg_s = 0 0 0\nbody_rate_frame = ecef\n" + kSphereVehicle;
  const CaseRun r = run_text("coriolis", text);
  ASSERT_TRUE(r.summary.result.stopped);
  const std::size_t last = r.rows.size() - 1;
  const double t = r.rows[last][0];
  const double deflection = r.at(last, "longitude_rad") * radius * std::cos(lat);
  const double formula = omega * g * t * t * t * std::cos(lat) / 3.0;
  const double allowed = omega * omega * radius / g + h0 / radius;
  std::printf(
      "  fall %.4f s, deflection %.6f m east, formula %.6f m (%.2e relative, allowed %.2e)\n", t,
      deflection, formula, deflection / formula - 1.0, allowed);
  EXPECT_NEAR(t, std::sqrt(2 * h0 / g), allowed * std::sqrt(2 * h0 / g));
  EXPECT_NEAR(deflection / formula, 1.0, allowed);
}

}  // namespace
}  // namespace gnomon::planet_test
