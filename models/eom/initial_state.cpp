#include "models/eom/initial_state.hpp"

#include <cmath>

#include "core/figure.hpp"
#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/wgs84.hpp"
#include "models/eom/rigid_body.hpp"

namespace gnomon::eom {

std::vector<double> initial_state(const InitialCondition& ic, const models::Vehicle& vehicle,
                                  const Environment& env) {
  const environment::Planet& planet = env.planet;
  const Figure& figure = planet.figure;
  // At t = 0 ECI coincides with ECEF.
  const Vec3<double> r_state =
      position_state(env, 0.0, ic.latitude_rad, ic.longitude_rad, ic.altitude_m);
  const Vec3<double> r = eci_of_state(env, r_state);
  const Mat3<double> c_ned_ecef = ned_from_fixed(figure, ic.latitude_rad, ic.longitude_rad);
  const Vec3<double> omega_earth(0.0, 0.0, planet.rotation_rate_rad_s);
  const Vec3<double> v = c_ned_ecef.transpose() * ic.velocity_ned_m_s + omega_earth.cross(r);
  const Mat3<double> c_body_ned =
      dcm_from_euler_zyx(ic.euler_rad[0], ic.euler_rad[1], ic.euler_rad[2]);
  const Mat3<double> c_body_eci = c_body_ned * c_ned_ecef;
  const Vec4<double> q = quaternion_from_dcm(c_body_eci);

  Vec3<double> w = ic.body_rate_rad_s;
  switch (ic.body_rate_frame) {
    case InitialCondition::RateFrame::eci:
      break;
    case InitialCondition::RateFrame::ecef:
      w += c_body_eci * omega_earth;
      break;
    case InitialCondition::RateFrame::ned:
    case InitialCondition::RateFrame::wander_azimuth: {
      // The rate of the local-level frame relative to the Earth as the vehicle moves over it.
      // Its horizontal part keeps the frame level; its vertical part, -V_E tan(lat) / R_N,
      // keeps it pointing north. The wander-azimuth frame keeps only the horizontal part, so
      // a body at rest in it flies a straight (geodesic) level path; at rest in NED it would
      // follow its latitude circle, which near a pole is a turn (docs/conventions.md).
      Vec3<double> transport =
          transport_rate_ned(figure, ic.latitude_rad, ic.altitude_m, ic.velocity_ned_m_s);
      if (ic.body_rate_frame != InitialCondition::RateFrame::ned) transport.z() = 0.0;
      w += c_body_eci * omega_earth + c_body_ned * transport;
      break;
    }
  }
  std::vector<double> y(eom::kRigidBodyStates);
  for (int i = 0; i < 3; ++i) {
    y[eom::kPosition + i] = r_state[i];
    y[eom::kVelocity + i] = v[i];
    y[eom::kOmega + i] = w[i];
  }
  for (int i = 0; i < 4; ++i) y[eom::kQuaternion + i] = q[i];
  const auto extra = vehicle.initial_vehicle_states();
  y.insert(y.end(), extra.begin(), extra.end());
  return y;
}

}  // namespace gnomon::eom
