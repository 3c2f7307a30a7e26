#pragma once
// Six-degree-of-freedom equations of motion of a rigid body over the rotating WGS-84 Earth.
//
// State (SI), in this order:
//   r      ECI position of the body point that is the CM at the initial vehicle states,
//          less Environment::position_origin_eci_m              [0..2]   m
//   v      ECI (inertial) velocity of the body point at the CM [3..5] m/s
//   q      attitude of the body relative to ECI, scalar 1st [6..9]
//   omega  body rate relative to ECI, body axes            [10..12] rad/s
//   then the vehicle's own states (fuel used, integrators of the control law, ...),
//   then, with turbulence, its forming-filter states and held noise
//   (models/environment/turbulence.hpp; environment::kTurbulenceStates of them).
//
// Translation is integrated in ECI, where Newton's law needs no apparent forces; rotation in
// body axes with the full inertia tensor.
//
// The position is integrated from an origin near the start rather than from the planet's
// centre. A double holding 6.4e6 m is rounded to 9.3e-10 m; an altitude-hold loop turns that
// rounding, which moves by a step whenever the position crosses one, into a pitching moment
// that scatters from run to run by far more than a small parameter change moves it
// (docs/sensitivity.md, "Checks"). From an origin the state holds kilometres, rounded to
// picometres, and the altitude is taken from origin + state in extended precision
// (precise_altitude in core/figure.hpp), so it is as smooth in the state as the state is. ECI
// coincides with ECEF at t = 0 and ECEF turns by omega_earth * t about z (no precession or
// nutation), as the NASA reference data do.
//
// For every vehicle but the rocket that body point is the CM. A rocket's CM moves forward
// through its body as it burns and jumps forward when it stages; the vehicle reports where
// (Vehicle::cm_shift_body_m, d below). The position of the CM is then r + C' d, which is what
// gravity, the atmosphere and the position output use, and v is the velocity of the body point
// at the CM, with m v' = F. That point moves as v = r' + C' (w x d), so r' = v - C' (w x d), and
// the CM itself at v + C' d' (d' its velocity through the body). Staging moves d, so the CM
// jumps forward without any state jumping. What this leaves out is in
// models/vehicles/twostage.md.
#include <cmath>
#include <cstddef>
#include <span>

#include "core/figure.hpp"
#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/scalar.hpp"
#include "core/wgs84.hpp"
#include "models/environment/atmosphere_model.hpp"
#include "models/environment/gravity.hpp"
#include "models/environment/planet.hpp"
#include "models/environment/turbulence.hpp"
#include "models/environment/wind.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::eom {

inline constexpr std::size_t kPosition = 0;
inline constexpr std::size_t kVelocity = 3;
inline constexpr std::size_t kQuaternion = 6;
inline constexpr std::size_t kOmega = 10;
inline constexpr std::size_t kRigidBodyStates = 13;

// Sea-level density of US 1976, the reference for equivalent airspeed.
inline constexpr double kRho0_kg_m3 = 1.225;

struct Environment {
  environment::WindModel wind;
  environment::AtmosphereConfig atmosphere;
  environment::Planet planet;
  // Its states follow the vehicle's. A state without them (the trim's) flies the mean wind.
  environment::Turbulence turbulence;
  // The ECI point the position state is measured from (above): the initial position, set when
  // the case is read; zero measures it from the planet's centre.
  Eigen::Vector3d position_origin_eci_m = Eigen::Vector3d::Zero();
};

// Where the turbulence states start in y, or 0 when this state has none.
inline std::size_t turbulence_offset(const Environment& env, const models::Vehicle& vehicle,
                                     std::size_t state_size) {
  const std::size_t first = kRigidBodyStates + vehicle.num_vehicle_states();
  const bool present =
      env.turbulence.active() && state_size >= first + environment::kTurbulenceStates;
  return present ? first : 0;
}

template <class T>
struct TurbulenceSnapshot {
  std::size_t offset = 0;  // 0: no turbulence
  environment::DrydenParameters<T> parameters;
  T airspeed_m_s{};  // through the mean air mass, which sets the filters' time scales
  Vec3<T> gust_body = Vec3<T>::Zero();
};

// Everything derived from the state on the way to the derivatives, kept so output rows are the
// very quantities the equations used.
template <class T>
struct Snapshot {
  Vec3<T> r_eci, r_ecef;     // the CM
  Vec3<T> v_eci, v_rel_ned;  // the body point at the CM
  Vec3<T> cm_shift_body;     // the CM relative to the position state's body point (rockets)
  Mat3<T> c_body_eci, c_ecef_eci, c_ned_ecef, c_body_ned;
  Vec3<T> gravitation_eci;
  environment::AtmosphereState<T> atmosphere;
  Vec3<T> wind_ned;
  TurbulenceSnapshot<T> turbulence;
  models::FlightCondition<T> condition;
  models::VehicleLoads<T> loads;
};

template <class T>
Vec3<T> vec3_at(std::span<const T> y, std::size_t i) {
  return Vec3<T>(y[i], y[i + 1], y[i + 2]);
}

// The ECI position a position state stands for, rounded to a double as every use of it in the
// equations rounds it (initial_state and the linear models take their Earth-rate terms from this
// very value, so those terms cancel as they did when the state held it).
template <class T>
Vec3<T> eci_of_state(const Environment& env, const Vec3<T>& r_from_origin) {
  Vec3<T> r = r_from_origin;
  for (int i = 0; i < 3; ++i) r[i] += env.position_origin_eci_m[i];
  return r;
}

// Where a position state r_from_origin is at time t: ECI, the planet-fixed frame and on the
// figure. The altitude's value is taken again from origin + state unrounded (precise_altitude);
// its derivatives, which the rounding does not reach, are the double formula's.
template <class T>
void place(const Environment& env, double t, const Vec3<T>& r_from_origin, Vec3<T>& r_eci,
           Mat3<T>& c_ecef_eci, Vec3<T>& r_ecef, Geodetic<T>& position) {
  const Eigen::Vector3d& origin = env.position_origin_eci_m;
  const double rate = env.planet.rotation_rate_rad_s;
  r_eci = eci_of_state(env, r_from_origin);
  c_ecef_eci = ecef_from_eci(T(t), rate);
  r_ecef = c_ecef_eci * r_eci;
  position = position_from_fixed(env.planet.figure, r_ecef);
  using X = long double;
  Vec3<X> r_eci_x;
  for (int i = 0; i < 3; ++i) r_eci_x[i] = X(origin[i]) + X(value_of(r_from_origin[i]));
  const Vec3<X> r_ecef_x = ecef_from_eci(X(t), rate) * r_eci_x;
  set_value(position.altitude_m,
            precise_altitude(env.planet.figure, r_ecef_x, value_of(position.latitude_rad)));
}

// The position state of a point given on the figure, at time t: its ECI position less the
// origin. The difference is formed in extended precision, so the state does not carry the
// rounding of an Earth-centred double, which place() would read back as a step in altitude.
template <class T>
Vec3<T> position_state(const Environment& env, double t, const T& latitude_rad,
                       const T& longitude_rad, const T& altitude_m) {
  const Figure& figure = env.planet.figure;
  const double rate = env.planet.rotation_rate_rad_s;
  const Eigen::Vector3d& origin = env.position_origin_eci_m;
  Vec3<T> r = ecef_from_eci(T(t), rate).transpose() *
              fixed_from_position(figure, latitude_rad, longitude_rad, altitude_m);
  using X = long double;
  const Vec3<X> r_x = ecef_from_eci(X(t), rate).transpose() *
                      fixed_from_position(figure, X(value_of(latitude_rad)),
                                          X(value_of(longitude_rad)), X(value_of(altitude_m)));
  for (int i = 0; i < 3; ++i) {
    r[i] -= origin[i];
    set_value(r[i], static_cast<double>(r_x[i] - X(origin[i])));
  }
  return r;
}

// Fills the flight condition (everything a vehicle may use) from the state. `run` is this run's
// parameters and scratch; it must outlive the snapshot.
template <class T>
void flight_condition(const Environment& env, const models::Vehicle& vehicle,
                      const models::VehicleRunState& run, double t, std::span<const T> y,
                      Snapshot<T>& s) {
  using std::asin;
  using std::atan2;
  using std::sqrt;

  auto& fc = s.condition;
  fc.t_s = t;
  fc.run = &run;
  fc.vehicle_states = y.subspan(kRigidBodyStates, vehicle.num_vehicle_states());
  Vec4<T> q(y[kQuaternion], y[kQuaternion + 1], y[kQuaternion + 2], y[kQuaternion + 3]);
  // The ODE methods let |q| drift slightly; the attitude they mean is the normalised one.
  q /= q.norm();
  s.c_body_eci = dcm_from_quaternion(q);
  Vec3<T> r_from_origin = vec3_at(y, kPosition);
  if (vehicle.cm_moves_in_body()) {
    s.cm_shift_body = vehicle.cm_shift_body_m(fc.vehicle_states, run);
    r_from_origin += s.c_body_eci.transpose() * s.cm_shift_body;
  }
  const environment::Planet& planet = env.planet;
  const Figure& figure = planet.figure;
  fc.rotation_rate_rad_s = planet.rotation_rate_rad_s;
  s.v_eci = vec3_at(y, kVelocity);
  place(env, t, r_from_origin, s.r_eci, s.c_ecef_eci, s.r_ecef, fc.position);
  const T& lat = fc.position.latitude_rad;
  const T& h = fc.position.altitude_m;
  s.c_ned_ecef = ned_from_fixed(figure, lat, fc.position.longitude_rad);
  const Mat3<T> c_ned_eci = s.c_ned_ecef * s.c_ecef_eci;
  s.c_body_ned = s.c_body_eci * c_ned_eci.transpose();

  const Vec3<T> omega_earth_eci(T(0), T(0), T(planet.rotation_rate_rad_s));
  s.v_rel_ned = c_ned_eci * (s.v_eci - omega_earth_eci.cross(s.r_eci));
  fc.velocity_ned_m_s = s.v_rel_ned;
  fc.euler_rad = euler_zyx_from_dcm(s.c_body_ned);

  fc.omega_body_wrt_eci_rad_s = vec3_at(y, kOmega);
  // Rate of NED relative to ECI: Earth rate plus the transport rate of the moving origin.
  const Vec3<T> transport_ned = transport_rate_ned(figure, lat, h, s.v_rel_ned);
  const Vec3<T> omega_ned_eci_ned = c_ned_eci * omega_earth_eci + transport_ned;
  fc.omega_body_wrt_ned_rad_s = fc.omega_body_wrt_eci_rad_s - s.c_body_ned * omega_ned_eci_ned;

  const bool vacuum = env.atmosphere == environment::AtmosphereModel::none;
  if (vacuum) {
    const T zero = T(0.0) * h;
    s.atmosphere = {zero, zero, zero, zero};
  } else {
    s.atmosphere = environment::atmosphere(env.atmosphere, h);
  }
  s.wind_ned = environment::wind_ned(env.wind, h);
  auto& air = fc.air;
  air.velocity_body_m_s = s.c_body_ned * (s.v_rel_ned - s.wind_ned);
  auto& turb = s.turbulence;
  turb.offset = turbulence_offset(env, vehicle, y.size());
  if (turb.offset != 0) {
    turb.parameters = environment::dryden_parameters(env.turbulence, h);
    const T v2_mean = air.velocity_body_m_s.squaredNorm();
    turb.airspeed_m_s = value_of(v2_mean) > 0.0 ? T(sqrt(v2_mean)) : v2_mean;
    turb.gust_body = environment::dryden_gust_body(
        turb.parameters, y.subspan(turb.offset, environment::kTurbulenceStates));
    air.velocity_body_m_s -= turb.gust_body;
  }
  const Vec3<T>& va = air.velocity_body_m_s;
  // |v| has no derivative at rest in the air mass (cases 1-3 and 6 start there); the squared
  // norm is zero there with a zero derivative, which is the right limit for everything after.
  const T v2 = va.squaredNorm();
  air.true_airspeed_m_s = value_of(v2) > 0.0 ? T(sqrt(v2)) : v2;
  air.density_kg_m3 = s.atmosphere.density_kg_m3;
  air.pressure_Pa = s.atmosphere.pressure_Pa;
  air.temperature_K = s.atmosphere.temperature_K;
  air.speed_of_sound_m_s = s.atmosphere.speed_of_sound_m_s;
  air.vacuum = vacuum;
  if (vacuum) {
    // No air: nothing to divide by, and the vehicle skips its aerodynamic model.
    air.mach = T(0.0) * h;
    air.dynamic_pressure_Pa = air.mach;
    air.equivalent_airspeed_m_s = air.mach;
  } else {
    air.mach = air.true_airspeed_m_s / air.speed_of_sound_m_s;
    air.dynamic_pressure_Pa =
        T(0.5) * air.density_kg_m3 * air.true_airspeed_m_s * air.true_airspeed_m_s;
    air.equivalent_airspeed_m_s = air.true_airspeed_m_s * sqrt(air.density_kg_m3 / kRho0_kg_m3);
  }
  // At rest in the air mass the flow angles are undefined; zero is what the data report.
  if (value_of(air.true_airspeed_m_s) > 0.0) {
    air.alpha_rad = atan2(va.z(), va.x());
    air.beta_rad = asin(va.y() / air.true_airspeed_m_s);
  } else {
    air.alpha_rad = T(0);
    air.beta_rad = T(0);
  }
  s.gravitation_eci = environment::gravitation_eci(planet, s.r_eci, s.c_ecef_eci, c_ned_eci);
}

// ydot = f(t, y). The vehicle-state rates buffer is ydot's tail, so nothing is allocated here.
template <class T>
void derivatives(const Environment& env, const models::Vehicle& vehicle,
                 const models::VehicleRunState& run, double t, std::span<const T> y,
                 std::span<T> ydot, Snapshot<T>& s) {
  flight_condition(env, vehicle, run, t, y, s);
  const std::size_t nv = vehicle.num_vehicle_states();
  s.loads = models::VehicleLoads<T>{};
  s.loads.vehicle_state_rates = ydot.subspan(kRigidBodyStates, nv);
  vehicle.loads(s.condition, s.loads);
  if (s.turbulence.offset != 0) {
    environment::dryden_derivatives(
        s.turbulence.parameters, s.turbulence.airspeed_m_s,
        y.subspan(s.turbulence.offset, environment::kTurbulenceStates),
        ydot.subspan(s.turbulence.offset, environment::kTurbulenceStates));
  }

  const auto& L = s.loads;
  const Vec3<T> force_body = L.aero_force_N + L.propulsive_force_N;
  const Vec3<T> moment_body = L.aero_moment_Nm + L.propulsive_moment_Nm;
  const Vec3<T> accel_eci = s.gravitation_eci + s.c_body_eci.transpose() * (force_body / L.mass_kg);

  const Vec4<T> q(y[kQuaternion], y[kQuaternion + 1], y[kQuaternion + 2], y[kQuaternion + 3]);
  const Vec3<T>& w = s.condition.omega_body_wrt_eci_rad_s;
  const Vec4<T> qdot = quaternion_derivative(q, w);
  const Vec3<T> wdot = L.inertia_kg_m2.inverse() * (moment_body - w.cross(L.inertia_kg_m2 * w));

  Vec3<T> r_dot = s.v_eci;
  if (vehicle.cm_moves_in_body()) r_dot -= s.c_body_eci.transpose() * w.cross(s.cm_shift_body);
  for (int i = 0; i < 3; ++i) {
    ydot[kPosition + i] = r_dot[i];
    ydot[kVelocity + i] = accel_eci[i];
    ydot[kOmega + i] = wdot[i];
  }
  for (int i = 0; i < 4; ++i) ydot[kQuaternion + i] = qdot[i];
}

}  // namespace gnomon::eom
