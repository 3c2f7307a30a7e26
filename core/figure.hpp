#pragma once
// The figure of a planet: the surface altitude and latitude are measured from, and the local NED
// frame that goes with it.
//
//   ellipsoid  geodetic latitude and height above the ellipsoid (core/geodesy.hpp)
//   sphere     geocentric latitude and |r| - R; NED from the geocentric latitude
//   flat       a tangent plane at an origin point: the planet-fixed frame IS the NED frame
//              (x north, y east, z down), altitude = -z. Latitude and longitude are reported
//              from x and y with the origin's radii of curvature on `ellipsoid` (the flat-Earth
//              convention of MATLAB's flat2lla): lat = lat0 + x / M(lat0),
//              lon = lon0 + y / (N(lat0) cos lat0). They are labels, not a position on a globe.
//
// Templated on the scalar (double and gnomon::AD) like geodesy.hpp.
#include <cmath>
#include <numbers>

#include "core/geodesy.hpp"
#include "core/scalar.hpp"

namespace gnomon {

enum class Shape { ellipsoid, sphere, flat };

struct Figure {
  Shape shape = Shape::ellipsoid;
  Ellipsoid ellipsoid = kWgs84;      // the ellipsoid; for flat, the lat/lon labelling
  double radius_m = wgs84::a;        // the sphere
  double origin_latitude_rad = 0.0;  // flat: the tangent point
  double origin_longitude_rad = 0.0;

  // The radius that scales gravity-field coefficients and locates the equator.
  double equatorial_radius_m() const { return shape == Shape::sphere ? radius_m : ellipsoid.a; }
};

// Planet-fixed position from latitude, longitude and altitude.
template <class T>
Vec3<T> fixed_from_position(const Figure& f, const T& latitude_rad, const T& longitude_rad,
                            const T& altitude_m) {
  using std::cos;
  using std::sin;
  switch (f.shape) {
    case Shape::ellipsoid:
      break;
    case Shape::sphere: {
      const T rho = (f.radius_m + altitude_m) * cos(latitude_rad);
      const T z = (f.radius_m + altitude_m) * sin(latitude_rad);
      const T so = sin(longitude_rad);
      const T co = cos(longitude_rad);
      Vec3<T> r;
      r << rho * co, rho * so, z;
      return r;
    }
    case Shape::flat: {
      const double m0 = meridian_radius(f.origin_latitude_rad, f.ellipsoid);
      const double n0 = prime_vertical_radius(f.origin_latitude_rad, f.ellipsoid) *
                        std::cos(f.origin_latitude_rad);
      const T x = (latitude_rad - f.origin_latitude_rad) * m0;
      const T y = (longitude_rad - f.origin_longitude_rad) * n0;
      const T z = -altitude_m;
      Vec3<T> r;
      r << x, y, z;
      return r;
    }
  }
  return ecef_from_geodetic(latitude_rad, longitude_rad, altitude_m, f.ellipsoid);
}

// Latitude, longitude and altitude of a planet-fixed position.
template <class T>
Geodetic<T> position_from_fixed(const Figure& f, const Vec3<T>& r) {
  using std::atan2;
  using std::sqrt;
  switch (f.shape) {
    case Shape::ellipsoid:
      break;
    case Shape::sphere: {
      const T p = sqrt(T(r(0) * r(0) + r(1) * r(1)));
      const T lat = atan2(r(2), p);
      T lon = atan2(r(1), r(0));
      if (value_of(lon) <= -std::numbers::pi) lon = lon + 2.0 * std::numbers::pi;
      const T alt = r.norm() - f.radius_m;
      return {lat, lon, alt};
    }
    case Shape::flat: {
      const double m0 = meridian_radius(f.origin_latitude_rad, f.ellipsoid);
      const double n0 = prime_vertical_radius(f.origin_latitude_rad, f.ellipsoid) *
                        std::cos(f.origin_latitude_rad);
      const T lat = f.origin_latitude_rad + r(0) / m0;
      const T lon = f.origin_longitude_rad + r(1) / n0;
      const T alt = -r(2);
      return {lat, lon, alt};
    }
  }
  return geodetic_from_ecef(r, f.ellipsoid);
}

// The altitude of a planet-fixed position held in extended precision, at its latitude. In
// double, r's rounding (9.3e-10 m at the Earth's radius) is the altitude's, and it moves by a
// step whenever r crosses one; here both r and the formula carry the long double's 64 bits. On
// the ellipsoid the formula is the height of r over the tangent plane whose normal has the
// geodetic latitude given, which is largest at the true latitude: a latitude rounded to a double
// (1e-16 rad) moves it by R d^2 / 2, about 1e-26 m.
inline double precise_altitude(const Figure& f, const Vec3<long double>& r, double latitude_rad) {
  using X = long double;
  switch (f.shape) {
    case Shape::ellipsoid:
      break;
    case Shape::sphere:
      return static_cast<double>(r.norm() - X(f.radius_m));
    case Shape::flat:
      return static_cast<double>(-r(2));
  }
  const Ellipsoid& e = f.ellipsoid;
  const X sl = std::sin(X(latitude_rad));
  const X cl = std::cos(X(latitude_rad));
  const X p = std::sqrt(r(0) * r(0) + r(1) * r(1));
  return static_cast<double>(p * cl + r(2) * sl - X(e.a) * std::sqrt(X(1) - X(e.e2) * sl * sl));
}

// C with v_ned = C v_fixed.
template <class T>
Mat3<T> ned_from_fixed(const Figure& f, const T& latitude_rad, const T& longitude_rad) {
  if (f.shape == Shape::flat) {
    // Built from the arguments so an AD identity carries their derivative size.
    const T zero = T(0.0) * latitude_rad;
    const T one = zero + 1.0;
    Mat3<T> c;
    c << one, zero, zero, zero, one, zero, zero, zero, one;
    return c;
  }
  return ned_from_ecef(latitude_rad, longitude_rad);
}

// Rate of the NED frame relative to the planet (the transport rate), NED axes, for an
// Earth-relative velocity v_ned at latitude lat and altitude h. Zero on the flat plane.
template <class T>
Vec3<T> transport_rate_ned(const Figure& f, const T& latitude_rad, const T& altitude_m,
                           const Vec3<T>& v_ned) {
  using std::tan;
  if (f.shape == Shape::flat) return T(0.0) * v_ned;
  T rn, rm;
  if (f.shape == Shape::sphere) {
    rn = f.radius_m + altitude_m;
    rm = rn;
  } else {
    rn = prime_vertical_radius(latitude_rad, f.ellipsoid) + altitude_m;
    rm = meridian_radius(latitude_rad, f.ellipsoid) + altitude_m;
  }
  return Vec3<T>(v_ned.y() / rn, -v_ned.x() / rm, -v_ned.y() * tan(latitude_rad) / rn);
}

}  // namespace gnomon
