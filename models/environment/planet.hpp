#pragma once
// The planet a case flies over, as plain data chosen when the case is loaded: its figure (the
// surface altitude is measured from), its rotation and its gravitational field. The right-hand
// side reads it through a switch on small enums; nothing is looked up by name per evaluation.
//
// Frames: "ECI" is the inertial frame that coincides with the planet-fixed frame at t = 0; the
// planet turns at rotation_rate_rad_s about Z. On the flat figure both are the tangent-plane NED
// frame at the initial point and the rotation rate is 0 (core/figure.hpp).
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "core/figure.hpp"
#include "core/scalar.hpp"
#include "core/wgs84.hpp"
#include "models/environment/gravity.hpp"
#include "models/environment/harmonics.hpp"

namespace gnomon::environment {

enum class GravityModel { uniform, point_mass, j2, zonal, harmonics };

struct Planet {
  std::string preset = "wgs84";
  Figure figure;
  double rotation_rate_rad_s = wgs84::omega_earth;
  GravityModel gravity = GravityModel::j2;
  double gm_m3_s2 = kWgs84Gravity.gm_m3_s2;
  double j2 = kWgs84Gravity.j2;
  double uniform_gravity_m_s2 = 9.80665;  // standard gravity (CGPM 1901)
  double ground_altitude_m = 0.0;
  // zonal and harmonics: the field, in planet-fixed axes (shared: copies of the planet are cheap).
  std::shared_ptr<const SphericalHarmonics> field;
};

// wgs84, moon or mars; nullopt for any other name. Sources are cited in planet.cpp.
std::optional<Planet> planet_preset(const std::string& name);

// Gravitational acceleration (no centrifugal term) in ECI axes at the ECI position r_eci, given
// the planet-fixed and NED frames at that point (v_fixed = c_fixed_eci v_eci,
// v_ned = c_ned_eci v_eci). Uniform gravity points along the local NED down axis.
template <class T>
Vec3<T> gravitation_eci(const Planet& p, const Vec3<T>& r_eci, const Mat3<T>& c_fixed_eci,
                        const Mat3<T>& c_ned_eci) {
  switch (p.gravity) {
    case GravityModel::uniform:
      return p.uniform_gravity_m_s2 * c_ned_eci.row(2).transpose();
    case GravityModel::point_mass:
      return gravitation_point_mass(r_eci, p.gm_m3_s2);
    case GravityModel::j2:
      return gravitation_j2(r_eci, J2Gravity{p.gm_m3_s2, p.j2, p.figure.equatorial_radius_m()});
    case GravityModel::zonal:
      // Axisymmetric about Z, so ECI axes serve.
      return p.field->acceleration(r_eci);
    case GravityModel::harmonics: {
      const Vec3<T> r_fixed = c_fixed_eci * r_eci;
      return c_fixed_eci.transpose() * p.field->acceleration(r_fixed);
    }
  }
  return r_eci;  // unreachable
}

}  // namespace gnomon::environment
