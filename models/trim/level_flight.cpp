#include "models/trim/level_flight.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"
#include "core/wgs84.hpp"
#include "models/vehicles/flight_signals.hpp"

namespace gnomon::trim {
namespace {

constexpr int kUnknowns = 3;

// Derivative of the initial state with respect to the initial pitch. Pitching turns the body
// about e = R1(roll) * y in body axes, so q' = q (x) (0, e) / 2, and every body-axis rate that
// eom::initial_state resolved from another frame turns with it: w' = -e x (w - w_given).
std::vector<double> state_derivative_wrt_pitch(const eom::InitialCondition& ic,
                                               const std::vector<double>& y) {
  std::vector<double> dy(y.size(), 0.0);
  const double roll = ic.euler_rad[2];
  const Vec3<double> e(0.0, std::cos(roll), -std::sin(roll));
  const Vec4<double> q(y[eom::kQuaternion], y[eom::kQuaternion + 1], y[eom::kQuaternion + 2],
                       y[eom::kQuaternion + 3]);
  const Vec4<double> dq = 0.5 * quaternion_multiply(q, Vec4<double>(0.0, e.x(), e.y(), e.z()));
  for (int i = 0; i < 4; ++i) dy[eom::kQuaternion + i] = dq[i];
  const Vec3<double> w(y[eom::kOmega], y[eom::kOmega + 1], y[eom::kOmega + 2]);
  const Vec3<double> dw = -e.cross(w - ic.body_rate_rad_s);
  for (int i = 0; i < 3; ++i) dy[eom::kOmega + i] = dw[i];
  return dy;
}

// u', w' and q' (see the header) from the state derivative.
template <class T>
Vec3<T> residual(const eom::Snapshot<T>& s, std::span<const T> ydot) {
  using std::tan;
  const T zero = T(0.0) * ydot[eom::kVelocity];
  const Vec3<T> omega(zero, zero, zero + s.condition.rotation_rate_rad_s);
  const Vec3<T> a_eci(ydot[eom::kVelocity], ydot[eom::kVelocity + 1], ydot[eom::kVelocity + 2]);
  const Vec3<T> v_rel = s.v_eci - omega.cross(s.r_eci);
  // The second derivative of the ECEF position, in ECI axes.
  const Vec3<T> a_rel = a_eci - 2.0 * omega.cross(v_rel) - omega.cross(omega.cross(s.r_eci));
  const Mat3<T> c_ned_eci = s.c_ned_ecef * s.c_ecef_eci;
  const auto& pos = s.condition.position;
  const T rn = prime_vertical_radius(pos.latitude_rad) + pos.altitude_m;
  const T rm = meridian_radius(pos.latitude_rad) + pos.altitude_m;
  const Vec3<T>& v = s.v_rel_ned;
  const Vec3<T> transport(v.y() / rn, -v.x() / rm, -v.y() * tan(pos.latitude_rad) / rn);
  const Vec3<T> vdot_ned = c_ned_eci * a_rel - transport.cross(v);
  const Vec3<T> a_body = s.c_body_ned * vdot_ned;
  return Vec3<T>(a_body.x(), a_body.z(), ydot[eom::kOmega + 1]);
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The residual and its Jacobian at the initial state y of a pitch whose derivative is dy, the
// two controls reaching the right-hand side through `run` (parameter tangents) as directions 1
// and 2. `s` keeps the snapshot for the caller's signals.
TrimEvaluation evaluate_at(const eom::Environment& env, const models::Vehicle& vehicle,
                           const models::VehicleRunState& run, const std::vector<double>& y,
                           const std::vector<double>& dy, eom::Snapshot<AD>& s) {
  std::vector<AD> ya(y.size()), yd(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    Derivatives g = Derivatives::Zero(kUnknowns);
    g[0] = dy[i];
    ya[i] = AD(y[i], g);
  }
  eom::derivatives<AD>(env, vehicle, run, 0.0, ya, yd, s);
  const Vec3<AD> r = residual<AD>(s, yd);
  TrimEvaluation out;
  for (int i = 0; i < 3; ++i) {
    out.residual[i] = r[i].value();
    const Derivatives& g = r[i].derivatives();
    for (int j = 0; j < kUnknowns; ++j) out.jacobian(i, j) = g.size() > j ? g[j] : 0.0;
  }
  out.alpha_rad = s.condition.air.alpha_rad.value();
  out.equivalent_airspeed_m_s = s.condition.air.equivalent_airspeed_m_s.value();
  out.true_airspeed_m_s = s.condition.air.true_airspeed_m_s.value();
  out.mach = s.condition.air.mach.value();
  return out;
}

// What the trim reports from its last evaluation, before its controls.
LevelFlightTrim converged(const TrimEvaluation& e, double pitch_rad, int iterations) {
  LevelFlightTrim t;
  t.pitch_rad = pitch_rad;
  t.alpha_rad = e.alpha_rad;
  t.residual = e.residual;
  t.iterations = iterations;
  t.equivalent_airspeed_m_s = e.equivalent_airspeed_m_s;
  t.true_airspeed_m_s = e.true_airspeed_m_s;
  t.mach = e.mach;
  return t;
}

}  // namespace

namespace {

using Unknowns = std::array<std::string, kUnknowns>;
using Describe = std::function<std::string(int, double)>;

// A table or a limit the unknown drives has clamped: it no longer moves the residual.
void check_unknowns_move(const Unknowns& names, const Describe& describe_x, const TrimEvaluation& e,
                         const Eigen::Vector3d& x) {
  for (int j = 0; j < kUnknowns; ++j) {
    if (e.jacobian.col(j).cwiseAbs().maxCoeff() == 0.0) {
      throw TrimError("trim: " + names[j] + " saturated at " + describe_x(j, x[j]) +
                      ": it no longer changes the accelerations " +
                      "(a control limit or a model table's end); no trim exists here");
    }
  }
}

void clamp_to_limits(const Unknowns& names, const Describe& describe_x, const Eigen::Vector3d& x,
                     const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Eigen::Vector3d& next) {
  for (int j = 0; j < kUnknowns; ++j) {
    const bool over = next[j] > hi[j], under = next[j] < lo[j];
    if (!over && !under) continue;
    const double bound = over ? hi[j] : lo[j];
    if (x[j] == bound) {
      throw TrimError("trim: " + names[j] + " saturated: trim needs " + describe_x(j, next[j]) +
                      ", beyond its limit " + describe_x(j, bound) + "; no trim exists here");
    }
    next[j] = bound;
  }
}

// Newton on (pitch, two controls) from x, clamped to [lo, hi]; x and it end at the solution.
TrimEvaluation newton(const Unknowns& names, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const TrimOptions& o, Eigen::Vector3d& x, int& it,
                      const std::function<TrimEvaluation(const Eigen::Vector3d&)>& evaluate,
                      const Describe& describe_x) {
  x = x.cwiseMax(lo).cwiseMin(hi);
  auto eval = [&](const Eigen::Vector3d& p) {
    TrimEvaluation e = evaluate(p);
    if (!e.residual.allFinite() || !e.jacobian.allFinite()) {
      throw TrimError("trim: the model returned a non-finite acceleration at " + names[0] + " " +
                      describe_x(0, p[0]) + ", " + names[1] + " " + describe_x(1, p[1]) + ", " +
                      names[2] + " " + describe_x(2, p[2]));
    }
    return e;
  };
  TrimEvaluation e = eval(x);
  for (it = 0;; ++it) {
    if (e.residual.cwiseAbs().maxCoeff() < o.tolerance) break;
    if (it >= o.max_iterations) {
      throw TrimError(fmt("trim: no convergence in %.0f Newton iterations (max residual %.3e)",
                          o.max_iterations, e.residual.cwiseAbs().maxCoeff()));
    }
    check_unknowns_move(names, describe_x, e, x);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(e.jacobian);
    if (!lu.isInvertible()) throw TrimError("trim: singular Jacobian; no trim exists here");
    const Eigen::Vector3d dx = lu.solve(-e.residual);
    Eigen::Vector3d next = x + dx;
    clamp_to_limits(names, describe_x, x, lo, hi, next);
    // Halve the step while it makes the residual worse; the tables are piecewise linear, so a
    // full step almost always succeeds.
    TrimEvaluation en = eval(next);
    for (int k = 0; k < 10 && en.residual.norm() > e.residual.norm(); ++k) {
      next = 0.5 * (x + next);
      en = eval(next);
    }
    x = next;
    e = en;
  }
  return e;
}

}  // namespace

namespace {

// The run parameters the level trim of a vehicle file evaluates: the "during" settings, and the
// two controls at c.
std::vector<double> level_parameters(const models::TrimDeclaration& d,
                                     std::span<const double> parameters, double c0, double c1) {
  std::vector<double> p(parameters.begin(), parameters.end());
  for (const auto& h : d.during) p[h.slot] = h.value_si;
  p[d.controls[0].slot] = c0;
  p[d.controls[1].slot] = c1;
  return p;
}

// The [trim] result signals, in the order the declaration lists them.
std::vector<models::FlightSignal> result_signals(const models::TrimDeclaration& d) {
  std::vector<models::FlightSignal> out;
  for (const auto& r : d.results) out.push_back(models::find_flight_signal(r.signal)->signal);
  return out;
}

TrimEvaluation evaluate_level(const eom::Environment& env, const models::Vehicle& vehicle,
                              const models::TrimDeclaration& d, std::span<const double> parameters,
                              const eom::InitialCondition& ic_in, const Eigen::Vector3d& x,
                              const models::Perturbations& perturbations,
                              std::vector<double>& signal_values) {
  eom::InitialCondition ic = ic_in;
  ic.euler_rad[1] = x[0];
  const std::vector<double> y = eom::initial_state(ic, vehicle, env);
  const std::vector<double> dy = state_derivative_wrt_pitch(ic, y);
  models::VehicleRunState run =
      vehicle.make_run_state(level_parameters(d, parameters, x[1], x[2]), perturbations);
  // The controls are parameters: their derivatives reach the right-hand side as tangents.
  models::ParameterTangents tangents;
  tangents.width = kUnknowns;
  tangents.d.assign(run.parameters.size() * kUnknowns, 0.0);
  tangents.d[d.controls[0].slot * kUnknowns + 1] = 1.0;
  tangents.d[d.controls[1].slot * kUnknowns + 2] = 1.0;
  run.parameter_tangents = &tangents;
  eom::Snapshot<AD> s;
  TrimEvaluation out = evaluate_at(env, vehicle, run, y, dy, s);
  // Read from this evaluation, as alpha and EAS are; the pitch is the unknown itself, not its
  // round trip through the attitude quaternion.
  const std::vector<models::FlightSignal> wanted = result_signals(d);
  signal_values.resize(wanted.size());
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    signal_values[i] = wanted[i] == models::FlightSignal::euler_pitch
                           ? x[0]
                           : models::flight_signal_value(wanted[i], s.condition).value();
  }
  return out;
}

models::TrimDeclaration level_declaration(const models::Vehicle& vehicle) {
  models::TrimDeclaration d = vehicle.trim_declaration();
  if (!d.level || d.controls.size() != 2) {
    throw TrimError("trim: vehicle " + vehicle.name() + " declares no level trim");
  }
  return d;
}

}  // namespace

TrimEvaluation evaluate_level_trim(const eom::Environment& env, const models::Vehicle& vehicle,
                                   std::span<const double> parameters,
                                   const eom::InitialCondition& ic, const Eigen::Vector3d& x,
                                   const models::Perturbations& perturbations) {
  const models::TrimDeclaration d = level_declaration(vehicle);
  std::vector<double> signal_values;
  return evaluate_level(env, vehicle, d, parameters, ic, x, perturbations, signal_values);
}

std::vector<double> level_trim_parameters(const eom::Environment& env,
                                          const models::Vehicle& vehicle,
                                          std::span<const double> parameters,
                                          const eom::InitialCondition& ic, const Eigen::Vector3d& x,
                                          const models::Perturbations& perturbations) {
  const models::TrimDeclaration d = level_declaration(vehicle);
  std::vector<double> signal_values;
  evaluate_level(env, vehicle, d, parameters, ic, x, perturbations, signal_values);
  std::vector<double> out(parameters.begin(), parameters.end());
  out[d.controls[0].slot] = x[1];
  out[d.controls[1].slot] = x[2];
  for (std::size_t i = 0; i < d.results.size(); ++i) out[d.results[i].slot] = signal_values[i];
  return out;
}

LevelFlightTrim trim_level_flight(const eom::Environment& env, const models::Vehicle& vehicle,
                                  std::span<const double> parameters,
                                  const eom::InitialCondition& ic, const TrimOptions& o,
                                  const models::Perturbations& perturbations) {
  const models::TrimDeclaration d = vehicle.trim_declaration();
  if (!d.level || d.controls.size() != 2) {
    throw TrimError("trim: vehicle " + vehicle.name() +
                    " declares no level trim ([trim] equations = level with two controls)");
  }
  const Eigen::Vector3d lo(d.pitch_min_rad, d.controls[0].min_si, d.controls[1].min_si);
  const Eigen::Vector3d hi(d.pitch_max_rad, d.controls[0].max_si, d.controls[1].max_si);
  Eigen::Vector3d x(ic.euler_rad[1], parameters[d.controls[0].slot],
                    parameters[d.controls[1].slot]);
  const Unknowns names{"pitch", d.controls[0].name, d.controls[1].name};
  const auto describe_x = [&](int i, double v) {
    if (i == 0) return fmt("%.4f deg", v / units::deg);
    const auto& c = d.controls[static_cast<std::size_t>(i - 1)];
    return fmt("%.6g ", v / c.unit_factor) + c.unit;
  };
  int it = 0;
  std::vector<double> signal_values;  // at the last point evaluated, the solution
  const TrimEvaluation e = newton(
      names, lo, hi, o, x, it,
      [&](const Eigen::Vector3d& p) {
        return evaluate_level(env, vehicle, d, parameters, ic, p, perturbations, signal_values);
      },
      describe_x);

  LevelFlightTrim t = converged(e, x[0], it);
  t.control_names = {d.controls[0].name, d.controls[1].name};
  t.controls = {x[1], x[2]};

  // The run starts from the trimmed controls (the "during" settings were the trim's only) and
  // the results the vehicle asks for, read at the trimmed state.
  t.parameters.assign(parameters.begin(), parameters.end());
  t.parameters[d.controls[0].slot] = x[1];
  t.parameters[d.controls[1].slot] = x[2];
  eom::InitialCondition ict = ic;
  ict.euler_rad[1] = x[0];
  const std::vector<double> y = eom::initial_state(ict, vehicle, env);
  std::vector<double> yd(y.size());
  const models::VehicleRunState run =
      vehicle.make_run_state(level_parameters(d, parameters, x[1], x[2]), perturbations);
  eom::Snapshot<double> s;
  eom::derivatives<double>(env, vehicle, run, 0.0, y, yd, s);
  t.thrust_N = s.loads.propulsive_force_N.x();
  for (std::size_t i = 0; i < d.results.size(); ++i) {
    t.parameters[d.results[i].slot] = signal_values[i];
  }
  return t;
}

}  // namespace gnomon::trim
