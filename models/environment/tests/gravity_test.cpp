#include "models/environment/gravity.hpp"

#include <gtest/gtest.h>

#include "core/geodesy.hpp"
#include "core/units.hpp"

namespace gnomon::environment {
namespace {

using units::deg;
using units::ft;

double magnitude_ft_s2(double lat_deg, double lon_deg, double alt_ft) {
  const Vec3<double> r = ecef_from_geodetic(lat_deg * deg, lon_deg * deg, alt_ft * ft);
  return gravitation_j2(r).norm() / units::ft_per_s2;
}

// localGravity_ft_s2 in the t = 0 rows of the NESC sim_05 files, at their own start positions.
TEST(Gravity, MatchesNasaLocalGravity) {
  // Atmos_01_DroppedSphere/Atmos_01_sim_05.csv: lat 0, lon 0, 30000 ft.
  EXPECT_NEAR(magnitude_ft_s2(0.0, 0.0, 30000.0), 32.10653595191867, 1e-8);
  // Atmos_09_EastwardCannonball/Atmos_09_sim_05.csv: lat 0, lon 0, 0 ft.
  EXPECT_NEAR(magnitude_ft_s2(0.0, 0.0, 0.0), 32.1988102141521, 1e-8);
  // Atmos_11_TrimCheckSubsonicF16/Atmos_11_sim_05.csv: KFFA, 10013 ft.
  EXPECT_NEAR(magnitude_ft_s2(36.01916666700001, -75.6744444444, 10013.000000001863),
              32.188575449192165, 1e-8);
  // Atmos_15_CircleNorthPole/Atmos_15_sim_05.csv: lat 89.95, lon -45, 10000 ft.
  EXPECT_NEAR(magnitude_ft_s2(89.94999999999861, -45.0, 10000.000000000058), 32.226626416119046,
              1e-8);
}

TEST(Gravity, PointsInwardWithJ2Asymmetry) {
  // On the equator the J2 term strengthens gravity, g = GM/r^2 (1 + 1.5 J2 (a/r)^2); hand formula.
  const double r = wgs84::a;
  const double gm = kWgs84Gravity.gm_m3_s2, j2 = kWgs84Gravity.j2;
  const Vec3<double> g_eq = gravitation_j2(Vec3<double>(r, 0.0, 0.0));
  EXPECT_NEAR(g_eq(0), -gm / (r * r) * (1.0 + 1.5 * j2), 1e-12);
  EXPECT_EQ(g_eq(1), 0.0);
  EXPECT_EQ(g_eq(2), 0.0);
  // On the axis the z factor is (3 - 5) = -2: g = -GM/r^2 (1 - 3 J2 (a/r)^2).
  const Vec3<double> g_pole = gravitation_j2(Vec3<double>(0.0, 0.0, wgs84::b));
  const double b = wgs84::b;
  EXPECT_NEAR(g_pole(2), -gm / (b * b) * (1.0 - 3.0 * j2 * (wgs84::a / b) * (wgs84::a / b)), 1e-12);
}

TEST(Gravity, AutoDiffMatchesFiniteDifferences) {
  const Vec3<double> r0 = ecef_from_geodetic(0.7, 2.0, 8000.0);
  Vec3<AD> r;
  for (int i = 0; i < 3; ++i) r(i) = AD(r0(i), 3, i);
  const Vec3<AD> g = gravitation_j2(r);
  const double h = 10.0;
  for (int j = 0; j < 3; ++j) {
    Vec3<double> rp = r0, rm = r0;
    rp(j) += h;
    rm(j) -= h;
    const Vec3<double> fd = (gravitation_j2(rp) - gravitation_j2(rm)) / (2 * h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g(i).derivatives()(j), fd(i), 1e-12);
  }
  // Gravity gradient is symmetric (g is a potential gradient).
  EXPECT_NEAR(g(0).derivatives()(2), g(2).derivatives()(0), 1e-18);
}

}  // namespace
}  // namespace gnomon::environment
