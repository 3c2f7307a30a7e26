// The planet presets, the figures' altitude and latitude, and gravity per model.
#include "models/environment/planet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gnomon::environment {
namespace {

const Mat3<double> kI = Mat3<double>::Identity();

TEST(Planet, Wgs84PresetIsTheCompiledInEarth) {
  const Planet p = *planet_preset("wgs84");
  EXPECT_EQ(p.figure.shape, Shape::ellipsoid);
  EXPECT_EQ(p.figure.ellipsoid.a, wgs84::a);
  EXPECT_EQ(p.figure.ellipsoid.f, wgs84::f);
  EXPECT_EQ(p.figure.ellipsoid.b, wgs84::b);
  EXPECT_EQ(p.figure.ellipsoid.e2, wgs84::e2);
  EXPECT_EQ(p.rotation_rate_rad_s, wgs84::omega_earth);
  EXPECT_EQ(p.gravity, GravityModel::j2);
  EXPECT_EQ(p.gm_m3_s2, 3.986004418e14);
  EXPECT_FALSE(planet_preset("venus"));
}

TEST(Planet, MoonAndMarsSurfaceGravityAreTheTextbookValues) {
  // Surface gravity at the equator, from the fact sheets: Moon 1.62 m/s^2, Mars 3.71 m/s^2.
  const Planet moon = *planet_preset("moon");
  const Vec3<double> r_moon(moon.figure.radius_m, 0.0, 0.0);
  const Mat3<double> i = Mat3<double>::Identity();
  EXPECT_NEAR(gravitation_eci(moon, r_moon, i, i).norm(), 1.62, 0.005);
  const Planet mars = *planet_preset("mars");
  const Vec3<double> r_mars(mars.figure.ellipsoid.a, 0.0, 0.0);
  EXPECT_NEAR(gravitation_eci(mars, r_mars, i, i).norm(), 3.71, 0.02);
  // Sidereal day of Mars 24.6229 h.
  EXPECT_NEAR(2 * std::numbers::pi / mars.rotation_rate_rad_s / 3600.0, 24.6229, 1e-3);
}

TEST(Figure, SphereAltitudeIsRadialAndLatitudeGeocentric) {
  Figure f;
  f.shape = Shape::sphere;
  f.radius_m = 1737.4e3;
  const double lat = 0.7, lon = -2.1, h = 12345.0;
  const Vec3<double> r = fixed_from_position(f, lat, lon, h);
  EXPECT_NEAR(r.norm(), f.radius_m + h, 1e-8);
  EXPECT_NEAR(std::asin(r(2) / r.norm()), lat, 1e-15);
  const Geodetic<double> g = position_from_fixed(f, r);
  EXPECT_NEAR(g.latitude_rad, lat, 1e-15);
  EXPECT_NEAR(g.longitude_rad, lon, 1e-15);
  EXPECT_NEAR(g.altitude_m, h, 1e-8);
}

TEST(Figure, FlatIsTheTangentPlaneWithFlat2llaLabels) {
  Figure f;
  f.shape = Shape::flat;
  f.origin_latitude_rad = 0.5;
  f.origin_longitude_rad = 0.2;
  const Geodetic<double> g = position_from_fixed(f, Vec3<double>(1000.0, -2000.0, -300.0));
  EXPECT_DOUBLE_EQ(g.altitude_m, 300.0);
  // M and N of WGS-84 at 0.5 rad, by hand: M = a (1 - e2) / W^3, N = a / W.
  const double s = std::sin(0.5), w = std::sqrt(1 - wgs84::e2 * s * s);
  const double m = wgs84::a * (1 - wgs84::e2) / (w * w * w), n = wgs84::a / w;
  EXPECT_NEAR(g.latitude_rad, 0.5 + 1000.0 / m, 1e-15);
  EXPECT_NEAR(g.longitude_rad, 0.2 - 2000.0 / (n * std::cos(0.5)), 1e-15);
  const Vec3<double> back = fixed_from_position(f, g.latitude_rad, g.longitude_rad, g.altitude_m);
  EXPECT_NEAR(back(0), 1000.0, 1e-6);
  EXPECT_NEAR(back(1), -2000.0, 1e-6);
  EXPECT_EQ(ned_from_fixed(f, 0.3, 0.1), Mat3<double>::Identity());
  EXPECT_EQ(transport_rate_ned(f, 0.3, 10.0, Vec3<double>(100, 50, 3)), Vec3<double>::Zero());
}

TEST(Planet, UniformGravityPointsDownTheLocalVertical) {
  Planet p;
  p.gravity = GravityModel::uniform;
  p.uniform_gravity_m_s2 = 9.80665;
  const Mat3<double> c_ned = ned_from_ecef(0.4, 1.1);
  const Vec3<double> g = gravitation_eci(p, Vec3<double>(1, 2, 3), kI, c_ned);
  EXPECT_NEAR((c_ned * g - Vec3<double>(0, 0, 9.80665)).norm(), 0.0, 1e-14);
}

TEST(Planet, PointMassIsMuOverRSquaredTowardsTheCentre) {
  Planet p;
  p.gravity = GravityModel::point_mass;
  const Vec3<double> r(3e6, -4e6, 12e6);  // |r| = 13e6
  const Vec3<double> g = gravitation_eci(p, r, kI, kI);
  EXPECT_NEAR((g + p.gm_m3_s2 / (13e6 * 13e6) * r / 13e6).norm(), 0.0, 1e-15);
}

TEST(Planet, HarmonicsAreEvaluatedInPlanetFixedAxes) {
  // A field with only a C22 term is not axisymmetric: rotating the frame must rotate the answer.
  std::vector<double> c(SphericalHarmonics::index(3, 0), 0.0), s(c.size(), 0.0);
  c[0] = 1.0;
  c[SphericalHarmonics::index(2, 2)] = 1e-3;
  Planet p;
  p.gravity = GravityModel::harmonics;
  p.field = std::make_shared<const SphericalHarmonics>(3.986004418e14, 6378137.0, 2, c, s);
  const Vec3<double> r_eci(5e6, 4e6, 2e6);
  const Mat3<double> c_fixed_eci = ecef_from_eci(1000.0);
  const Vec3<double> a = gravitation_eci(p, r_eci, c_fixed_eci, kI);
  const Vec3<double> expected =
      c_fixed_eci.transpose() * p.field->acceleration(Vec3<double>(c_fixed_eci * r_eci));
  EXPECT_NEAR((a - expected).norm(), 0.0, 1e-15 * a.norm());
  EXPECT_GT((a - p.field->acceleration(r_eci)).norm(), 1e-9 * a.norm());
}

}  // namespace
}  // namespace gnomon::environment
