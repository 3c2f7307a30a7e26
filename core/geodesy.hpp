#pragma once
// Ellipsoid geodesy: geodetic <-> ECEF, the local NED frame and the planet rotation ECI -> ECEF.
// Every function takes the ellipsoid (WGS-84 by default) and the rotation rate (WGS-84's by
// default); with the defaults the arithmetic is the WGS-84 arithmetic operation for operation,
// so results are bit for bit those of the constants. Templated on the scalar so the equations
// of motion can be differentiated with gnomon::AD. core/figure.hpp adds the sphere and the flat
// plane on top of this.
#include <cmath>
#include <numbers>

#include "core/scalar.hpp"
#include "core/wgs84.hpp"

namespace gnomon {

// An oblate ellipsoid of revolution about Z: a is the equatorial radius, f the flattening.
struct Ellipsoid {
  double a = wgs84::a;
  double f = wgs84::f;
  double b = wgs84::b;    // polar radius a (1 - f)
  double e2 = wgs84::e2;  // first eccentricity squared f (2 - f)

  static constexpr Ellipsoid from(double equatorial_radius_m, double flattening) {
    return {equatorial_radius_m, flattening, equatorial_radius_m * (1.0 - flattening),
            flattening * (2.0 - flattening)};
  }
};

inline constexpr Ellipsoid kWgs84{};

template <class T>
struct Geodetic {
  T latitude_rad;
  T longitude_rad;
  T altitude_m;
};

// N: the ellipsoid radius of curvature in the prime vertical.
template <class T>
T prime_vertical_radius(const T& latitude_rad, const Ellipsoid& e = kWgs84) {
  using std::sin;
  using std::sqrt;
  const T s = sin(latitude_rad);
  return e.a / sqrt(1.0 - e.e2 * s * s);
}

// M: the ellipsoid radius of curvature in the meridian.
template <class T>
T meridian_radius(const T& latitude_rad, const Ellipsoid& e = kWgs84) {
  using std::sin;
  using std::sqrt;
  const T s = sin(latitude_rad);
  const T w2 = 1.0 - e.e2 * s * s;
  return e.a * (1.0 - e.e2) / (w2 * sqrt(w2));
}

template <class T>
Vec3<T> ecef_from_geodetic(const T& latitude_rad, const T& longitude_rad, const T& altitude_m,
                           const Ellipsoid& e = kWgs84) {
  using std::cos;
  using std::sin;
  // Every factor is a named T: Eigen's AutoDiff cannot combine an expression built only from
  // derivative-free inputs with a seeded one, so this keeps constant (unseeded) arguments usable.
  const T n = prime_vertical_radius(latitude_rad, e);
  const T sl = sin(latitude_rad);
  const T cl = cos(latitude_rad);
  const T so = sin(longitude_rad);
  const T co = cos(longitude_rad);
  const T n_axial = n * (1.0 - e.e2);
  const T rho = (n + altitude_m) * cl;
  const T z = (n_axial + altitude_m) * sl;
  Vec3<T> r;
  r << rho * co, rho * so, z;
  return r;
}

// Bowring's iteration on the parametric latitude. From -100 m to 40 000 km altitude one pass leaves
// a latitude error of ~5e-9 rad and two reach double precision; four give margin, and a fixed
// count keeps AD derivatives well defined. The altitude formula has no division by cos(lat) or
// sin(lat), so it stays accurate at the poles and on the equator.
template <class T>
Geodetic<T> geodetic_from_ecef(const Vec3<T>& r_ecef_m, const Ellipsoid& e = kWgs84) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double ep2 = e.e2 / (1.0 - e.e2);  // second eccentricity squared
  const T x = r_ecef_m(0);
  const T y = r_ecef_m(1);
  const T z = r_ecef_m(2);
  const T p = sqrt(x * x + y * y);

  T beta = atan2(z, T(p * (1.0 - e.f)));
  T lat = beta;
  for (int pass = 0; pass < 4; ++pass) {
    const T sb = sin(beta);
    const T cb = cos(beta);
    lat = atan2(T(z + ep2 * e.b * sb * sb * sb), T(p - e.e2 * e.a * cb * cb * cb));
    beta = atan2(T((1.0 - e.f) * sin(lat)), T(cos(lat)));
  }

  const T sl = sin(lat);
  const T cl = cos(lat);
  const T alt = p * cl + z * sl - e.a * sqrt(1.0 - e.e2 * sl * sl);

  T lon = atan2(y, x);
  // atan2 returns -pi for y = -0; the interface promises (-pi, pi].
  if (value_of(lon) <= -std::numbers::pi) lon = lon + 2.0 * std::numbers::pi;
  return {lat, lon, alt};
}

// C such that v_ned = C * v_ecef, with NED based on the geodetic latitude.
template <class T>
Mat3<T> ned_from_ecef(const T& latitude_rad, const T& longitude_rad) {
  using std::cos;
  using std::sin;
  const T sl = sin(latitude_rad);
  const T cl = cos(latitude_rad);
  const T so = sin(longitude_rad);
  const T co = cos(longitude_rad);
  Mat3<T> c;
  c << -sl * co, -sl * so, cl,  //
      -so, co, T(0.0),          //
      -cl * co, -cl * so, -sl;
  return c;
}

// v_ecef = C * v_eci. The NESC ECI frame coincides with ECEF at t = 0 and the Earth turns at a
// constant rate about Z (no precession, nutation or polar motion), so this is one rotation.
template <class T>
Mat3<T> ecef_from_eci(const T& t_s, double rotation_rate_rad_s = wgs84::omega_earth) {
  using std::cos;
  using std::sin;
  const T theta = rotation_rate_rad_s * t_s;
  const T c = cos(theta);
  const T s = sin(theta);
  Mat3<T> m;
  m << c, s, T(0.0),  //
      -s, c, T(0.0),  //
      T(0.0), T(0.0), T(1.0);
  return m;
}

}  // namespace gnomon
