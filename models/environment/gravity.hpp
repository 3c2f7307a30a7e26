#pragma once
// Point-mass and J2 gravitation. The default J2Gravity is the WGS-84 field the NESC reference
// data use.
#include <cmath>

#include "core/scalar.hpp"
#include "core/wgs84.hpp"

namespace gnomon::environment {

struct J2Gravity {
  double gm_m3_s2;
  double j2;
  double radius_m;  // the equatorial radius J2 is referred to
};

// GM of WGS-84 (NIMA TR8350.2, 3rd ed., 2000, table 3.1). J2: the value the NESC participants
// used (their localGravity matches it to ~1e-8 ft/s^2); the EGM96 J2 of 1.08262668e-3 misses the
// reference data by up to 3e-7 ft/s^2.
inline constexpr J2Gravity kWgs84Gravity{3.986004418e14, 1.08262982e-3, wgs84::a};

// Gravitational acceleration (no centrifugal term) at r, m/s^2. Axisymmetric about Z, so r may be
// in ECI or ECEF and the result is in the same axes.
template <class T>
Vec3<T> gravitation_j2(const Vec3<T>& r_m, const J2Gravity& field = kWgs84Gravity) {
  using std::sqrt;
  const T r2 = r_m.squaredNorm();
  const T r = sqrt(r2);
  const T z2_r2 = r_m(2) * r_m(2) / r2;
  const T k = (1.5 * field.j2 * field.radius_m * field.radius_m) / r2;
  const T mu_r3 = field.gm_m3_s2 / (r2 * r);
  const T horizontal = -mu_r3 * (1.0 + k * (1.0 - 5.0 * z2_r2));
  const T vertical = -mu_r3 * (1.0 + k * (3.0 - 5.0 * z2_r2));
  Vec3<T> g;
  g << horizontal * r_m(0), horizontal * r_m(1), vertical * r_m(2);
  return g;
}

template <class T>
Vec3<T> gravitation_point_mass(const Vec3<T>& r_m, double gm_m3_s2) {
  using std::sqrt;
  const T r2 = r_m.squaredNorm();
  const T r = sqrt(r2);
  const T mu_r3 = gm_m3_s2 / (r2 * r);
  return -mu_r3 * r_m;
}

}  // namespace gnomon::environment
