#include "models/trim/steady_flight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "core/figure.hpp"
#include "core/rotation.hpp"

namespace gnomon::trim {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

// Where each kind of unknown sits in x, and its bounds.
struct Layout {
  std::vector<std::string> names, units;
  std::vector<double> lo, hi;
  int roll = -1, first_control = -1, airspeed = -1, flight_path = -1;
  std::size_t num_controls = 0;
  std::size_t size() const { return names.size(); }
  void add(std::string name, std::string unit, double l, double h) {
    names.push_back(std::move(name));
    units.push_back(std::move(unit));
    lo.push_back(l);
    hi.push_back(h);
  }
};

Layout make_layout(const SteadyFlight& f, const std::vector<TrimControl>& controls) {
  Layout l;
  l.add("pitch", "rad", -kHalfPi, kHalfPi);
  l.add("yaw off the course", "rad", -kHalfPi, kHalfPi);
  if (f.turn_rate_rad_s != 0.0) {
    l.roll = static_cast<int>(l.size());
    l.add("bank", "rad", -kHalfPi, kHalfPi);
  }
  l.first_control = static_cast<int>(l.size());
  l.num_controls = controls.size();
  for (const TrimControl& c : controls) l.add(c.name, "SI", c.min_si, c.max_si);
  if (f.free_airspeed) {
    l.airspeed = static_cast<int>(l.size());
    l.add("airspeed", "m/s", 1e-3, 1e6);
  }
  if (f.free_flight_path_angle) {
    l.flight_path = static_cast<int>(l.size());
    l.add("flight-path angle", "rad", -kHalfPi, kHalfPi);
  }
  return l;
}

std::vector<std::string> equation_names(const SteadyFlight& f) {
  std::vector<std::string> n = {"a_x", "a_y", "a_z", "p'", "q'", "r'"};
  if (f.turn_rate_rad_s != 0.0) n.push_back("beta");
  return n;
}

std::vector<std::string> equation_units(const SteadyFlight& f) {
  std::vector<std::string> u = {"m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"};
  if (f.turn_rate_rad_s != 0.0) u.push_back("rad");
  return u;
}

// The problem with everything fixed but x.
struct Problem {
  const eom::Environment& env;
  const models::Vehicle& vehicle;
  std::span<const double> parameters;
  const SteadyFlight& flight;
  const std::vector<TrimControl>& controls;
  const models::Perturbations& perturbations;
  Layout layout;

  double airspeed(const Eigen::VectorXd& x) const {
    return layout.airspeed >= 0 ? x[layout.airspeed] : flight.airspeed_m_s;
  }
  double flight_path(const Eigen::VectorXd& x) const {
    return layout.flight_path >= 0 ? x[layout.flight_path] : flight.flight_path_angle_rad;
  }

  eom::InitialCondition initial(const Eigen::VectorXd& x) const {
    eom::InitialCondition ic;
    ic.latitude_rad = flight.latitude_rad;
    ic.longitude_rad = flight.longitude_rad;
    ic.altitude_m = flight.altitude_m;
    const double v = airspeed(x), g = flight_path(x), chi = flight.course_rad;
    ic.velocity_ned_m_s =
        v * Eigen::Vector3d(std::cos(g) * std::cos(chi), std::cos(g) * std::sin(chi), -std::sin(g));
    const double roll = layout.roll >= 0 ? x[layout.roll] : 0.0;  // straight: wings level
    ic.euler_rad = Eigen::Vector3d(chi + x[1], x[0], roll);
    // At rest in the wander-azimuth frame (a straight geodesic path), or turning about its
    // vertical at the turn rate.
    ic.body_rate_frame = eom::InitialCondition::RateFrame::wander_azimuth;
    const Mat3<double> c_body_ned = dcm_from_euler_zyx(ic.euler_rad[0], x[0], roll);
    ic.body_rate_rad_s = c_body_ned * Vec3<double>(0.0, 0.0, flight.turn_rate_rad_s);
    return ic;
  }

  std::vector<double> run_parameters(const Eigen::VectorXd& x) const {
    std::vector<double> p(parameters.begin(), parameters.end());
    for (std::size_t i = 0; i < controls.size(); ++i) {
      p[controls[i].slot] = x[layout.first_control + static_cast<Eigen::Index>(i)];
    }
    return p;
  }

  struct Point {
    Eigen::VectorXd residual;
    eom::Snapshot<double> snapshot;
  };

  Point evaluate(const Eigen::VectorXd& x) const {
    const eom::InitialCondition ic = initial(x);
    const std::vector<double> y = eom::initial_state(ic, vehicle, env);
    std::vector<double> ydot(y.size());
    const models::VehicleRunState run = vehicle.make_run_state(run_parameters(x), perturbations);
    Point p;
    eom::derivatives<double>(env, vehicle, run, 0.0, y, ydot, p.snapshot);
    const eom::Snapshot<double>& s = p.snapshot;
    // The second derivative of the ECEF position, in ECI axes, then its rate in the
    // wander-azimuth frame (NED less the vertical transport rate) less the turn.
    const Vec3<double> omega(0.0, 0.0, s.condition.rotation_rate_rad_s);
    const Vec3<double> a_eci(ydot[eom::kVelocity], ydot[eom::kVelocity + 1],
                             ydot[eom::kVelocity + 2]);
    const Vec3<double> v_rel = s.v_eci - omega.cross(s.r_eci);
    const Vec3<double> a_rel = a_eci - 2.0 * omega.cross(v_rel) - omega.cross(omega.cross(s.r_eci));
    const Vec3<double>& v = s.v_rel_ned;
    Vec3<double> transport =
        transport_rate_ned(env.planet.figure, ic.latitude_rad, ic.altitude_m, Vec3<double>(v));
    transport.z() = flight.turn_rate_rad_s;
    const Vec3<double> a_path =
        s.c_body_ned * (s.c_ned_ecef * s.c_ecef_eci * a_rel - transport.cross(v));
    p.residual.resize(static_cast<Eigen::Index>(equation_names(flight).size()));
    for (int i = 0; i < 3; ++i) {
      p.residual[i] = a_path[i];
      p.residual[3 + i] = ydot[eom::kOmega + static_cast<std::size_t>(i)];
    }
    if (flight.turn_rate_rad_s != 0.0) p.residual[6] = s.condition.air.beta_rad;
    return p;
  }

  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, Eigen::Index rows) const {
    Eigen::MatrixXd j(rows, x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      j.col(k) = (evaluate(xp).residual - evaluate(xm).residual) / (2 * h);
    }
    return j;
  }
};

// The problem a solved trim describes (SteadyFlightSetup), to evaluate it again.
Problem problem_of(const eom::Environment& env, const models::Vehicle& vehicle,
                   const SteadyFlightSetup& setup, const models::Perturbations& perturbations) {
  return {env,
          vehicle,
          setup.parameters,
          setup.flight,
          setup.controls,
          perturbations,
          make_layout(setup.flight, setup.controls)};
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

void require_finite(const Eigen::VectorXd& r) {
  if (!r.allFinite()) throw TrimError("trim: the vehicle returned a non-finite acceleration");
}

// A step that leaves the bounds stops at them; one that pushes an unknown already on its bound
// further means the trim needs more than it can give.
void clamp_step(const Layout& l, const Eigen::VectorXd& x, Eigen::VectorXd& next) {
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    const bool over = next[k] > l.hi[i], under = next[k] < l.lo[i];
    if (!over && !under) continue;
    const double bound = over ? l.hi[i] : l.lo[i];
    if (x[k] == bound) {
      throw TrimError("trim: " + l.names[i] + " saturated: the trim needs " + fmt("%.6g", next[k]) +
                      " SI, beyond its limit " + fmt("%.6g", bound) + "; no trim exists here");
    }
    next[k] = bound;
  }
}

Eigen::VectorXd start(const Problem& pr) {
  const Layout& l = pr.layout;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(l.size()));
  x[0] = pr.flight.pitch_rad;
  if (l.roll >= 0) x[l.roll] = pr.flight.roll_rad;
  for (std::size_t i = 0; i < pr.controls.size(); ++i) {
    x[l.first_control + static_cast<Eigen::Index>(i)] = pr.parameters[pr.controls[i].slot];
  }
  if (l.airspeed >= 0) x[l.airspeed] = pr.flight.airspeed_m_s;
  if (l.flight_path >= 0) x[l.flight_path] = pr.flight.flight_path_angle_rad;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    x[k] = std::clamp(x[k], l.lo[i], l.hi[i]);
  }
  return x;
}

// The equation the unknowns cannot zero, for the error message.
[[noreturn]] void fail_stuck(const SteadyFlight& f, const Eigen::VectorXd& r, int iterations) {
  Eigen::Index worst = 0;
  r.cwiseAbs().maxCoeff(&worst);
  const auto names = equation_names(f), units = equation_units(f);
  const auto i = static_cast<std::size_t>(worst);
  throw TrimError("trim: after " + std::to_string(iterations) + " iterations the residual of " +
                  names[i] + " stays at " + fmt("%.3e", r[worst]) + " " + units[i] +
                  ": the unknowns cannot zero it (declare a control or free a quantity that "
                  "moves it)");
}

void fill_report(const Problem& pr, const Eigen::VectorXd& x, const Problem::Point& p,
                 SteadyFlightTrim& t) {
  t.initial = pr.initial(x);
  t.parameters = pr.run_parameters(x);
  t.unknown_names = pr.layout.names;
  t.unknown_units = pr.layout.units;
  for (std::size_t i = 0; i < pr.controls.size(); ++i) {
    t.unknown_units[static_cast<std::size_t>(pr.layout.first_control) + i] = pr.controls[i].unit;
  }
  t.unknowns.assign(x.data(), x.data() + x.size());
  t.equation_names = equation_names(pr.flight);
  t.equation_units = equation_units(pr.flight);
  t.residuals.assign(p.residual.data(), p.residual.data() + p.residual.size());
  const auto& air = p.snapshot.condition.air;
  t.airspeed_m_s = air.true_airspeed_m_s;
  t.flight_path_angle_rad = pr.flight_path(x);
  t.alpha_rad = air.alpha_rad;
  t.beta_rad = air.beta_rad;
  t.mach = air.mach;
  t.equivalent_airspeed_m_s = air.equivalent_airspeed_m_s;
  t.dynamic_pressure_Pa = air.dynamic_pressure_Pa;
  t.aero_force_body_N = p.snapshot.loads.aero_force_N;
  t.propulsive_force_body_N = p.snapshot.loads.propulsive_force_N;
  const double speed = air.velocity_body_m_s.norm();
  if (speed > 0.0) {
    const Vec3<double> u = air.velocity_body_m_s / speed;
    const double drag = -t.aero_force_body_N.dot(u);
    const double lift = (t.aero_force_body_N + drag * u).norm();
    t.lift_over_drag = drag != 0.0 ? lift / drag : 0.0;
  }
}

}  // namespace

SteadyFlightTrim trim_steady_flight(const eom::Environment& env, const models::Vehicle& vehicle,
                                    std::span<const double> parameters, const SteadyFlight& flight,
                                    const std::vector<TrimControl>& controls,
                                    const SteadyFlightOptions& o,
                                    const models::Perturbations& perturbations) {
  const Problem pr{
      env, vehicle, parameters, flight, controls, perturbations, make_layout(flight, controls)};
  const auto rows = static_cast<Eigen::Index>(equation_names(flight).size());
  if (static_cast<Eigen::Index>(pr.layout.size()) > rows) {
    throw TrimError("trim: " + std::to_string(pr.layout.size()) + " unknowns for " +
                    std::to_string(rows) + " equations; hold a control or give the airspeed " +
                    "or flight-path angle");
  }
  Eigen::VectorXd x = start(pr);
  Problem::Point p = pr.evaluate(x);
  require_finite(p.residual);
  int it = 0;
  for (;; ++it) {
    if (p.residual.cwiseAbs().maxCoeff() < o.tolerance) break;
    if (it >= o.max_iterations) fail_stuck(flight, p.residual, it);
    const Eigen::MatrixXd j = pr.jacobian(x, rows);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(j);
    if (qr.rank() < j.cols()) {
      throw TrimError(
          "trim: singular Jacobian (an unknown does not move any equation, or two "
          "move them alike); no trim exists here");
    }
    Eigen::VectorXd next = x + qr.solve(-p.residual);
    clamp_step(pr.layout, x, next);
    Problem::Point pn = pr.evaluate(next);
    require_finite(pn.residual);
    for (int k = 0; k < 20 && pn.residual.norm() > p.residual.norm(); ++k) {
      next = 0.5 * (x + next);
      pn = pr.evaluate(next);
    }
    // A least-squares minimum that is not a root: an overdetermined set the vehicle cannot
    // satisfy.
    if ((next - x).norm() == 0.0 || pn.residual.norm() >= p.residual.norm()) {
      fail_stuck(flight, pn.residual, it + 1);
    }
    x = next;
    p = std::move(pn);
  }
  SteadyFlightTrim t;
  t.setup = {flight, controls, std::vector<double>(parameters.begin(), parameters.end())};
  t.iterations = it;
  fill_report(pr, x, p, t);
  return t;
}

SteadyFlightPoint evaluate_steady_flight(const eom::Environment& env,
                                         const models::Vehicle& vehicle,
                                         const SteadyFlightSetup& setup, const Eigen::VectorXd& x,
                                         const models::Perturbations& perturbations) {
  const Problem pr = problem_of(env, vehicle, setup, perturbations);
  return {pr.initial(x), pr.run_parameters(x), pr.evaluate(x).residual};
}

Eigen::MatrixXd steady_flight_jacobian(const eom::Environment& env, const models::Vehicle& vehicle,
                                       const SteadyFlightSetup& setup, const Eigen::VectorXd& x,
                                       const models::Perturbations& perturbations) {
  const Problem pr = problem_of(env, vehicle, setup, perturbations);
  return pr.jacobian(x, static_cast<Eigen::Index>(equation_names(setup.flight).size()));
}

}  // namespace gnomon::trim
