#include "sensitivity/parameters.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/trim/steady_flight.hpp"
#include "montecarlo/case_batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/case_file.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/trim_tangent.hpp"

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

// A DAVE-ML offset of a trimmed case: two scenarios trimmed again at p +- h would difference
// trims, whose last Newton step's residual, divided by h, is noise in the derivative (the
// Navion's bank at 30 s by Clda: 2.7e-5 off; case 13.1's pitching moment at t = 0 by the CG
// moved by 1e-5 of itself with the step, docs/sensitivity.md). So they are the nominal with the
// offset, not trimmed again (no trim to fail), their state and run parameters on the trim's
// tangent, z* +- h dz/dp (runner::trim_tangent at the nominal solution z*), which the central
// difference of the scenarios then gives exactly.
PerturbedScenarios on_trim_tangent(const simulator::Scenario& nominal, const std::string& name,
                                   double h) {
  const runner::DmlTarget target = runner::find_dml_parameter(*nominal.vehicle, name);
  const models::Perturbations plus =
      runner::with_offset(*nominal.vehicle, nominal.dml_perturbations, target, h);
  const models::Perturbations minus =
      runner::with_offset(*nominal.vehicle, nominal.dml_perturbations, target, -h);
  const runner::TrimForm form = runner::trim_form(nominal);
  const Eigen::VectorXd dz = runner::trim_tangent(form, plus, minus, h);
  return {form.scenario_at(form.z + h * dz, plus), form.scenario_at(form.z - h * dz, minus)};
}

}  // namespace

Problem make_problem(const std::string& case_path, const std::vector<runner::Override>& base,
                     const std::vector<std::string>& names, const ScenarioFinish& finish,
                     double relative_step, bool retrim) {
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
    par.scale = difference_step(
        runner::is_dml_parameter(name)
            ? runner::offset_base_value(*p.nominal.vehicle,
                                        runner::find_dml_parameter(*p.nominal.vehicle, name))
            : par.nominal,
        1.0);
    par.step = relative_step * par.scale;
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
    PerturbedScenarios ps =
        (p.nominal.trim || p.nominal.steady_trim) && runner::is_dml_parameter(name) && !retrim
            ? on_trim_tangent(p.nominal, name, par.step)
            : PerturbedScenarios{build(par.nominal + par.step), build(par.nominal - par.step)};
    // Their f is differenced at the nominal's states, which mean the same positions only when
    // measured from the same origin.
    ps.plus.environment.position_origin_eci_m = p.nominal.environment.position_origin_eci_m;
    ps.minus.environment.position_origin_eci_m = p.nominal.environment.position_origin_eci_m;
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
