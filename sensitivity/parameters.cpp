#include "sensitivity/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "models/trim/level_flight.hpp"
#include "montecarlo/case_batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/case_file.hpp"
#include "scenario/scenario_builder.hpp"

namespace gnomon::sensitivity {

namespace {

[[noreturn]] void refuse(const std::string& name, const std::string& why) {
  throw std::invalid_argument("--param " + name + ": " + why);
}

// Keys that are numbers but not inputs of the trajectory one can differentiate by.
void check_differentiable(const std::string& name) {
  const auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  if (starts("solver.")) refuse(name, "a solver setting, not an input of the trajectory");
  if (starts("case."))
    refuse(name, "sets the run's length or output grid, which has no derivative");
  if (starts("turbulence.")) {
    refuse(name, "the turbulence noise is sampled, and its samples are not differentiated");
  }
  if (starts("stop.")) refuse(name, "a stop threshold; differentiate the output column instead");
}

// The message of the dispersion reader without its "SOURCE:LINE: " prefix.
std::string without_location(const std::string& what, const std::string& source) {
  const std::string prefix = source + ":";
  if (what.rfind(prefix, 0) != 0) return what;
  const auto colon = what.find(": ", prefix.size());
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// One parameter through the Monte Carlo reader, which knows every form of name (list
// components, DAVE-ML variables and table points), refuses words and integers and finds the
// nominal value.
montecarlo::DispersionSpec resolve_one(const std::string& case_path,
                                       const std::vector<runner::Override>& base,
                                       const std::string& name, const models::Vehicle& vehicle) {
  const std::string source = "--param";
  try {
    montecarlo::DispersionSpec spec =
        montecarlo::parse_dispersions("[dispersion]\n" + name + " = normal 1\n", source, false);
    montecarlo::resolve_nominals(spec, case_path, base);
    if (montecarlo::has_dml(spec)) montecarlo::resolve_dml(spec, vehicle);
    if (spec.parameters.size() != 1) refuse(name, "not one parameter");
    if (runner::is_dml_parameter(name) && runner::find_dml_parameter(vehicle, name).uncertain) {
      refuse(name, "an uncertain parameter, whose value is a sample; give its variable or table");
    }
    return spec;
  } catch (const runner::CaseError& e) {
    refuse(name, without_location(e.what(), source));
  }
}

bool has_level_trim(const simulator::Scenario& sc) {
  const models::TrimDeclaration d = sc.vehicle->trim_declaration();
  return sc.trim && d.level && d.controls.size() == 2;
}

Eigen::Vector3d trim_unknowns(const simulator::Scenario& sc) {
  return {sc.trim->pitch_rad, sc.trim->controls.at(0), sc.trim->controls.at(1)};
}

trim::TrimEvaluation evaluate_trim_at(const simulator::Scenario& sc, const Eigen::Vector3d& z) {
  return trim::evaluate_level_trim(sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial,
                                   z, sc.dml_perturbations);
}

// Puts a re-trimmed scenario's trim at z: the pitch, the controls and the [trim] result
// parameters the trim would have left had it stopped there.
void set_trim(simulator::Scenario& sc, const Eigen::Vector3d& z) {
  sc.vehicle_parameters = trim::level_trim_parameters(
      sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial, z, sc.dml_perturbations);
  sc.initial.euler_rad[1] = z[0];
  sc.trim->pitch_rad = z[0];
  sc.trim->controls.at(0) = z[1];
  sc.trim->controls.at(1) = z[2];
}

// The perturbed scenarios' level trims on the trim's tangent instead of Newton's solutions:
// z(p +- h) = z0 +- h dz/dp with dz/dp = -R_z^-1 R_p (the implicit function theorem), R_p the
// central difference of the residual at z0 between the two scenarios. A Newton solution differs
// from the exact one by up to its tolerance divided by R_z's smallest singular value, and that
// noise divided by h was 4e-5 of case 13.1's pitching moment by the CG at t = 0; the residual
// at a fixed z has no such noise (docs/sensitivity.md).
void trim_on_tangent(const simulator::Scenario& nominal, double step, PerturbedScenarios& ps) {
  if (!has_level_trim(nominal) || !has_level_trim(ps.plus) || !has_level_trim(ps.minus)) return;
  const Eigen::Vector3d z0 = trim_unknowns(nominal);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(evaluate_trim_at(nominal, z0).jacobian);
  if (!lu.isInvertible()) return;
  const Eigen::Vector3d r_p =
      (evaluate_trim_at(ps.plus, z0).residual - evaluate_trim_at(ps.minus, z0).residual) /
      (2.0 * step);
  const Eigen::Vector3d dz = -lu.solve(r_p);
  set_trim(ps.plus, z0 + step * dz);
  set_trim(ps.minus, z0 - step * dz);
}

}  // namespace

Problem make_problem(const std::string& case_path, const std::vector<runner::Override>& base,
                     const std::vector<std::string>& names, const ScenarioFinish& finish,
                     double relative_step) {
  if (names.empty()) throw std::invalid_argument("--param: give at least one parameter");
  const montecarlo::ScenarioFactory factory =
      montecarlo::case_scenario_factory(case_path, base, finish);
  Problem p;
  p.nominal = factory({});
  for (const std::string& name : names) {
    if (std::count(names.begin(), names.end(), name) > 1) refuse(name, "given twice");
    check_differentiable(name);
    Parameter par;
    par.name = name;
    const montecarlo::DispersionSpec one = resolve_one(case_path, base, name, *p.nominal.vehicle);
    par.nominal = one.parameters.front().nominal;
    par.step = relative_step * std::max(std::abs(par.nominal), 1.0);
    par.initial_only = name.rfind("initial.", 0) == 0;
    par.through_parameters = par.initial_only || name.rfind("event.", 0) == 0;
    // The value as an override of the same name (a list component becomes the whole list).
    const auto build = [&](double value) {
      try {
        return factory(montecarlo::as_overrides(one, {value}));
      } catch (const runner::CaseError& e) {
        refuse(name, std::string("at nominal +- step: ") + e.what());
      }
    };
    PerturbedScenarios ps{build(par.nominal + par.step), build(par.nominal - par.step)};
    trim_on_tangent(p.nominal, par.step, ps);
    if (ps.plus.time_events.size() != p.nominal.time_events.size() ||
        ps.minus.time_events.size() != p.nominal.time_events.size()) {
      refuse(name, "changes which events the case has");
    }
    p.parameters.push_back(par);
    p.perturbed.push_back(std::move(ps));
  }
  return p;
}

}  // namespace gnomon::sensitivity
