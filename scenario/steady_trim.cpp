#include "scenario/steady_trim.hpp"

#include <cmath>

namespace gnomon::runner {

SteadyTrimRequest read_steady_trim(const CaseFile& cf) {
  SteadyTrimRequest r;
  for (const CaseSection& s : cf.sections()) {
    if (s.section == "trim") r.line = s.line;
  }
  r.flight_path_angle_rad = cf.quantity("trim", "flight_path_angle", Dimension::angle);
  r.airspeed_m_s = cf.quantity("trim", "airspeed", Dimension::speed);
  if (r.airspeed_m_s && *r.airspeed_m_s <= 0.0) {
    for (const CaseEntry* e : cf.entries_in("trim")) {
      if (e->key.starts_with("airspeed")) cf.fail(*e, "the airspeed must be positive");
    }
  }
  r.turn_rate_rad_s = cf.quantity("trim", "turn_rate", Dimension::angular_rate).value_or(0.0);
  for (const CaseEntry* e : cf.all("trim", "hold")) r.hold.push_back({e->value, e->line});
  for (const CaseEntry* e : cf.all("trim", "free")) {
    (e->value == "airspeed" ? r.free_airspeed : r.free_flight_path_angle) = true;
  }
  if (auto t = cf.number("trim", "tolerance")) r.options.tolerance = *t;
  if (auto n = cf.number("trim", "max_iterations")) r.options.max_iterations = static_cast<int>(*n);
  return r;
}

trim::SteadyFlightTrim trim_steady(const simulator::Scenario& sc, const SteadyTrimRequest& r) {
  const models::TrimDeclaration d = sc.vehicle->trim_declaration();
  for (const auto& h : r.hold) {
    bool known = false;
    for (const auto& c : d.controls) known = known || c.name == h.name;
    if (!known) {
      throw CaseError(sc.path + ":" + std::to_string(h.line) + ": hold " + h.name +
                      ": not a control of vehicle " + sc.vehicle->name() +
                      " (its vehicle file's [trim] control)");
    }
  }
  std::vector<trim::TrimControl> controls;
  for (const auto& c : d.controls) {
    bool held = false;
    for (const auto& h : r.hold) held = held || h.name == c.name;
    if (!held) controls.push_back({c.name, c.slot, c.min_si, c.max_si, c.unit, c.unit_factor});
  }
  const eom::InitialCondition& ic = sc.initial;
  const Eigen::Vector3d& v = ic.velocity_ned_m_s;
  trim::SteadyFlight f;
  f.latitude_rad = ic.latitude_rad;
  f.longitude_rad = ic.longitude_rad;
  f.altitude_m = ic.altitude_m;
  f.airspeed_m_s = r.airspeed_m_s.value_or(v.norm());
  f.flight_path_angle_rad =
      r.flight_path_angle_rad.value_or(std::atan2(-v.z(), std::hypot(v.x(), v.y())));
  f.course_rad = std::hypot(v.x(), v.y()) > 0.0 ? std::atan2(v.y(), v.x()) : ic.euler_rad[0];
  f.turn_rate_rad_s = r.turn_rate_rad_s;
  f.free_airspeed = d.free_airspeed || r.free_airspeed;
  f.free_flight_path_angle = d.free_flight_path_angle || r.free_flight_path_angle;
  f.pitch_rad = ic.euler_rad[1];
  f.roll_rad = ic.euler_rad[2];
  if (f.airspeed_m_s <= 0.0) {
    throw CaseError(sc.path + ":" + std::to_string(r.line) +
                    ": [trim] needs an airspeed ([initial] velocity_ned is zero)");
  }
  try {
    return trim::trim_steady_flight(sc.environment, *sc.vehicle, sc.vehicle_parameters, f, controls,
                                    r.options, sc.dml_perturbations);
  } catch (const trim::TrimError& e) {
    throw trim::TrimError(sc.path + ":" + std::to_string(r.line) + ": [trim]: " + e.what());
  }
}

void apply_steady_trim(const trim::SteadyFlightTrim& t, simulator::Scenario& sc) {
  sc.initial = t.initial;
  sc.vehicle_parameters = t.parameters;
  sc.steady_trim = simulator::Scenario::SteadyTrim{t.setup, t.unknown_names, t.unknowns};
}

Eigen::VectorXd steady_unknowns(const simulator::Scenario& sc) {
  const std::vector<double>& u = sc.steady_trim.value().unknowns;
  return Eigen::Map<const Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
}

Eigen::VectorXd steady_residual(const simulator::Scenario& sc,
                                const models::Perturbations& perturbations) {
  return trim::evaluate_steady_flight(sc.environment, *sc.vehicle, sc.steady_trim.value().setup,
                                      steady_unknowns(sc), perturbations)
      .residual;
}

Eigen::MatrixXd steady_jacobian(const simulator::Scenario& sc) {
  return trim::steady_flight_jacobian(sc.environment, *sc.vehicle, sc.steady_trim.value().setup,
                                      steady_unknowns(sc), sc.dml_perturbations);
}

void set_steady_unknowns(simulator::Scenario& sc, const Eigen::VectorXd& x) {
  const trim::SteadyFlightPoint p = trim::evaluate_steady_flight(
      sc.environment, *sc.vehicle, sc.steady_trim.value().setup, x, sc.dml_perturbations);
  sc.initial = p.initial;
  sc.vehicle_parameters = p.parameters;
}

}  // namespace gnomon::runner
