#include "models/environment/planet.hpp"

#include <numbers>

namespace gnomon::environment {

std::optional<Planet> planet_preset(const std::string& name) {
  Planet p;
  p.preset = name;
  if (name == "wgs84") {
    // core/wgs84.hpp and gravity.hpp: WGS-84 (NIMA TR8350.2) with the NESC check cases' J2.
    return p;
  }
  if (name == "moon") {
    // A sphere of the IAU mean radius 1737.4 km (Archinal et al., "Report of the IAU Working
    // Group on Cartographic Coordinates and Rotational Elements: 2015", Celest. Mech. Dyn.
    // Astron. 130:22, 2018); GM = 4902.800066 km^3/s^2 (JPL Horizons physical data, DE430);
    // J2 = 202.7e-6 and the sidereal rotation period 655.720 h (NASA NSSDC Moon Fact Sheet).
    p.figure.shape = Shape::sphere;
    p.figure.radius_m = 1737.4e3;
    p.figure.ellipsoid = Ellipsoid::from(1737.4e3, 0.0);
    p.gm_m3_s2 = 4902.800066e9;
    p.j2 = 202.7e-6;
    p.rotation_rate_rad_s = 2.0 * std::numbers::pi / (655.720 * 3600.0);
    return p;
  }
  if (name == "mars") {
    // The IAU ellipsoid a = 3396.19 km, f = 1/169.779, GM = 42828.375214 km^3/s^2 and the
    // sidereal rotation rate 7.08822e-5 rad/s (JPL Horizons physical data for Mars, 499,
    // updated 2019-10-29); J2 = 1960.45e-6 (NASA NSSDC Mars Fact Sheet).
    p.figure.ellipsoid = Ellipsoid::from(3396.19e3, 1.0 / 169.779);
    p.figure.radius_m = 3396.19e3;
    p.gm_m3_s2 = 42828.375214e9;
    p.j2 = 1960.45e-6;
    p.rotation_rate_rad_s = 7.08822e-5;
    return p;
  }
  return std::nullopt;
}

}  // namespace gnomon::environment
