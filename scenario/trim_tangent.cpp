#include "scenario/trim_tangent.hpp"

#include <Eigen/Dense>
#include <stdexcept>

#include "models/trim/level_flight.hpp"
#include "scenario/steady_trim.hpp"

namespace gnomon::runner {

namespace {

TrimForm level_form(const simulator::Scenario& sc) {
  const simulator::TrimResult& t = *sc.trim;
  TrimForm f;
  f.names = {"pitch", t.control_names.at(0), t.control_names.at(1)};
  f.z = Eigen::Vector3d(t.pitch_rad, t.controls.at(0), t.controls.at(1));
  // The pitch, the controls and the [trim] result parameters read at x's state.
  f.scenario_at = [&sc](const Eigen::VectorXd& x, const models::Perturbations& per) {
    simulator::Scenario s = sc;
    s.dml_perturbations = per;
    s.initial.euler_rad[1] = x[0];
    s.vehicle_parameters = trim::level_trim_parameters(
        sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial, Eigen::Vector3d(x), per);
    return s;
  };
  const Eigen::Vector3d z(f.z);
  f.residual = [&sc, z](const models::Perturbations& per) {
    return Eigen::VectorXd(trim::evaluate_level_trim(sc.environment, *sc.vehicle,
                                                     sc.vehicle_parameters, sc.initial, z, per)
                               .residual);
  };
  f.jacobian = [&sc, z] {
    return Eigen::MatrixXd(trim::evaluate_level_trim(sc.environment, *sc.vehicle,
                                                     sc.vehicle_parameters, sc.initial, z,
                                                     sc.dml_perturbations)
                               .jacobian);
  };
  return f;
}

TrimForm steady_form(const simulator::Scenario& sc) {
  TrimForm f;
  f.names = sc.steady_trim->unknown_names;
  f.z = steady_unknowns(sc);
  f.scenario_at = [&sc](const Eigen::VectorXd& x, const models::Perturbations& per) {
    simulator::Scenario s = sc;
    s.dml_perturbations = per;
    set_steady_unknowns(s, x);
    return s;
  };
  f.residual = [&sc](const models::Perturbations& per) { return steady_residual(sc, per); };
  f.jacobian = [&sc] { return steady_jacobian(sc); };
  return f;
}

}  // namespace

TrimForm trim_form(const simulator::Scenario& sc) {
  if (sc.trim) return level_form(sc);
  if (sc.steady_trim) return steady_form(sc);
  throw std::logic_error("the trim's form of " + sc.id + ", which does not trim");
}

Eigen::VectorXd trim_tangent(const TrimForm& form, const models::Perturbations& plus,
                             const models::Perturbations& minus, double h) {
  const Eigen::VectorXd r_p = (form.residual(plus) - form.residual(minus)) / (2.0 * h);
  return -form.jacobian().colPivHouseholderQr().solve(r_p);
}

}  // namespace gnomon::runner
