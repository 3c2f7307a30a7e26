#pragma once
// The flight states a linear model is written in, and the exact maps between them and the state
// the equations of motion integrate (models/eom/rigid_body.hpp).
//
//   x = [latitude, longitude, altitude,   geodetic on the planet's figure     rad, rad, m
//        u, v, w,                         body-axis velocity rel. the Earth   m/s
//        phi, theta, psi,                 Z-Y-X Euler angles rel. NED         rad
//        p, q, r,                         body rate rel. the Earth, body axes rad/s
//        vehicle states...]               as the vehicle names them
//
// against the integrated y = [r_eci, v_eci, q_body_eci, omega_body_eci, vehicle states]. The
// quaternion has one more component than the attitude has freedoms; the unit-norm constraint
// is removed by parameterising it with Euler angles (from_flight_states) and reading Euler
// angles back (to_flight_states), so d(quaternion)/d(Euler) and d(Euler)/d(quaternion) enter
// the Jacobian by the chain rule, exactly, through AD.
//
// The rates of x (flight_state_rates) are the exact time derivatives of to_flight_states along
// y' = f(y): the strapdown kinematics written out (geodetic rates on the figure, the rotating
// body frame, the Euler-rate equations), so A = d/dx [K(psi(x), f(psi(x), u))] needs no second
// derivatives. The body rate is the one the F-16's aero damping and control law see (relative
// to the air, which turns with the Earth). Position is that of the body point the position state
// follows, which is the CM for every vehicle but a rocket whose CM moves through its body.
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/figure.hpp"
#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/scalar.hpp"
#include "models/eom/rigid_body.hpp"

namespace gnomon::linearize {

inline constexpr std::size_t kLatitude = 0, kLongitude = 1, kAltitude = 2;
inline constexpr std::size_t kU = 3, kV = 4, kW = 5;
inline constexpr std::size_t kPhi = 6, kTheta = 7, kPsi = 8;
inline constexpr std::size_t kP = 9, kQ = 10, kR = 11;
inline constexpr std::size_t kFlightStates = 12;

struct NamedQuantity {
  std::string name;
  std::string unit;
};

// The 12 rigid-body flight states, in x's order.
const std::vector<NamedQuantity>& rigid_body_flight_states();

// Earth rate x r for a rate about z: built from r's components so AD sizes match.
template <class T>
Vec3<T> earth_rate_cross(double rate_rad_s, const Vec3<T>& r) {
  return Vec3<T>(-rate_rad_s * r.y(), rate_rad_s * r.x(), 0.0 * r.z());
}

// y from x at time t (ECI coincides with ECEF at t = 0). y has kRigidBodyStates + the vehicle
// states; no turbulence states (a linear model flies the mean wind).
template <class T>
std::vector<T> from_flight_states(const eom::Environment& env, double t, std::span<const T> x) {
  const environment::Planet& planet = env.planet;
  const Figure& fig = planet.figure;
  const double w = planet.rotation_rate_rad_s;
  const Mat3<T> c_ecef_eci = ecef_from_eci(t, w).cast<T>();
  const Vec3<T> r_state = eom::position_state(env, t, x[kLatitude], x[kLongitude], x[kAltitude]);
  const Vec3<T> r_eci = eom::eci_of_state(env, r_state);
  const Mat3<T> c_ned_ecef = ned_from_fixed(fig, x[kLatitude], x[kLongitude]);
  const Mat3<T> c_body_ned = dcm_from_euler_zyx(x[kPsi], x[kTheta], x[kPhi]);
  const Mat3<T> c_body_eci = c_body_ned * c_ned_ecef * c_ecef_eci;
  const Vec4<T> q = quaternion_from_dcm(c_body_eci);
  const Vec3<T> v_body(x[kU], x[kV], x[kW]);
  const Vec3<T> v_eci = c_body_eci.transpose() * v_body + earth_rate_cross(w, r_eci);
  const Vec3<T> w_ie_body = c_body_eci.col(2) * w;  // C_body_eci (0, 0, w)
  const Vec3<T> omega = Vec3<T>(x[kP], x[kQ], x[kR]) + w_ie_body;
  std::vector<T> y;
  y.reserve(eom::kRigidBodyStates + x.size() - kFlightStates);
  for (int i = 0; i < 3; ++i) y.push_back(r_state[i]);
  for (int i = 0; i < 3; ++i) y.push_back(v_eci[i]);
  for (int i = 0; i < 4; ++i) y.push_back(q[i]);
  for (int i = 0; i < 3; ++i) y.push_back(omega[i]);
  y.insert(y.end(), x.begin() + kFlightStates, x.end());
  return y;
}

// The attitude and frames y implies, shared by to_flight_states and flight_state_rates.
template <class T>
struct FlightFrames {
  Vec3<T> r_eci, r_ecef;
  Geodetic<T> position;
  Mat3<T> c_ecef_eci, c_ned_ecef, c_body_eci, c_body_ned;
  Vec3<T> v_body;      // rel. the Earth
  Vec3<T> w_ie_body;   // Earth rate in body axes
  Vec3<T> omega_body;  // rel. the Earth
};

template <class T>
FlightFrames<T> flight_frames(const eom::Environment& env, double t, std::span<const T> y) {
  const environment::Planet& planet = env.planet;
  FlightFrames<T> f;
  const double w = planet.rotation_rate_rad_s;
  eom::place(env, t, eom::vec3_at(y, eom::kPosition), f.r_eci, f.c_ecef_eci, f.r_ecef, f.position);
  f.c_ned_ecef = ned_from_fixed(planet.figure, f.position.latitude_rad, f.position.longitude_rad);
  Vec4<T> q(y[eom::kQuaternion], y[eom::kQuaternion + 1], y[eom::kQuaternion + 2],
            y[eom::kQuaternion + 3]);
  q /= q.norm();
  f.c_body_eci = dcm_from_quaternion(q);
  f.c_body_ned = f.c_body_eci * f.c_ecef_eci.transpose() * f.c_ned_ecef.transpose();
  const Vec3<T> v_eci = eom::vec3_at(y, eom::kVelocity);
  f.v_body = f.c_body_eci * (v_eci - earth_rate_cross(w, f.r_eci));
  f.w_ie_body = f.c_body_eci.col(2) * w;
  f.omega_body = eom::vec3_at(y, eom::kOmega) - f.w_ie_body;
  return f;
}

// x from y at time t.
template <class T>
std::vector<T> to_flight_states(const eom::Environment& env, double t, std::span<const T> y) {
  const FlightFrames<T> f = flight_frames(env, t, y);
  const Vec3<T> e = euler_zyx_from_dcm(f.c_body_ned);  // yaw, pitch, roll
  std::vector<T> x(kFlightStates + (y.size() - eom::kRigidBodyStates));
  x[kLatitude] = f.position.latitude_rad;
  x[kLongitude] = f.position.longitude_rad;
  x[kAltitude] = f.position.altitude_m;
  for (std::size_t i = 0; i < 3; ++i) {
    x[kU + i] = f.v_body[static_cast<Eigen::Index>(i)];
    x[kP + i] = f.omega_body[static_cast<Eigen::Index>(i)];
  }
  x[kPhi] = e[2];
  x[kTheta] = e[1];
  x[kPsi] = e[0];
  for (std::size_t i = eom::kRigidBodyStates; i < y.size(); ++i) {
    x[kFlightStates + i - eom::kRigidBodyStates] = y[i];
  }
  return x;
}

// Latitude, longitude and altitude rates for a velocity v_ned relative to the planet.
template <class T>
Vec3<T> geodetic_rates(const Figure& fig, const T& lat, const T& h, const Vec3<T>& v_ned) {
  using std::cos;
  if (fig.shape == Shape::flat) {
    // position_from_fixed's labelling: lat = lat0 + x / M(lat0), lon = lon0 + y / N(lat0) cos.
    const double m0 = meridian_radius(fig.origin_latitude_rad, fig.ellipsoid);
    const double n0 = prime_vertical_radius(fig.origin_latitude_rad, fig.ellipsoid) *
                      std::cos(fig.origin_latitude_rad);
    return Vec3<T>(v_ned.x() / m0, v_ned.y() / n0, -v_ned.z());
  }
  // The transport rate is (lon' cos lat, -lat', -lon' sin lat) on the sphere and the ellipsoid.
  const Vec3<T> rho = transport_rate_ned(fig, lat, h, v_ned);
  return Vec3<T>(-rho.y(), rho.x() / cos(lat), -v_ned.z());
}

// x' = d/dt to_flight_states(y(t), t) for y' = ydot, exactly.
template <class T>
std::vector<T> flight_state_rates(const eom::Environment& env, double t, std::span<const T> y,
                                  std::span<const T> ydot) {
  using std::cos;
  using std::sin;
  using std::tan;
  const environment::Planet& planet = env.planet;
  const double w = planet.rotation_rate_rad_s;
  const FlightFrames<T> f = flight_frames(env, t, y);
  const T& lat = f.position.latitude_rad;
  const T& h = f.position.altitude_m;
  const Vec3<T> r_dot = eom::vec3_at(ydot, eom::kPosition);
  // Velocity of the position point relative to the planet, NED axes.
  const Vec3<T> v_ned = f.c_ned_ecef * (f.c_ecef_eci * (r_dot - earth_rate_cross(w, f.r_eci)));
  const Vec3<T> pos_dot = geodetic_rates(planet.figure, lat, h, v_ned);

  const Vec3<T> omega_bi = eom::vec3_at(y, eom::kOmega);
  // d/dt [C_body_eci (v - w x r)] with C_body_eci' = -[omega_bi x] C_body_eci.
  const Vec3<T> v_dot =
      -omega_bi.cross(f.v_body) +
      f.c_body_eci * (eom::vec3_at(ydot, eom::kVelocity) - earth_rate_cross(w, r_dot));
  // omega_be = omega_bi - C_body_eci w_ie, so omega_be' = omega_bi' + omega_bi x C w_ie.
  const Vec3<T> rate_dot = eom::vec3_at(ydot, eom::kOmega) + omega_bi.cross(f.w_ie_body);

  // Euler rates from the body rate relative to NED: NED turns at the Earth rate plus the
  // transport rate of the moving point.
  const Vec3<T> w_ie_ned = f.c_ned_ecef * Vec3<T>(0.0 * lat, 0.0 * lat, w + 0.0 * lat);
  const Vec3<T> w_ni_ned = w_ie_ned + transport_rate_ned(planet.figure, lat, h, v_ned);
  const Vec3<T> w_bn = omega_bi - f.c_body_ned * w_ni_ned;
  const Vec3<T> e = euler_zyx_from_dcm(f.c_body_ned);
  const T sr = sin(e[2]), cr = cos(e[2]);
  const T qs = w_bn.y() * sr + w_bn.z() * cr;

  std::vector<T> xdot(kFlightStates + (y.size() - eom::kRigidBodyStates));
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    xdot[kLatitude + i] = pos_dot[k];
    xdot[kU + i] = v_dot[k];
    xdot[kP + i] = rate_dot[k];
  }
  xdot[kPhi] = w_bn.x() + tan(e[1]) * qs;
  xdot[kTheta] = w_bn.y() * cr - w_bn.z() * sr;
  xdot[kPsi] = qs / cos(e[1]);
  for (std::size_t i = eom::kRigidBodyStates; i < y.size(); ++i) {
    xdot[kFlightStates + i - eom::kRigidBodyStates] = ydot[i];
  }
  return xdot;
}

}  // namespace gnomon::linearize
