#pragma once
// The parameters of a sensitivity run, by the names of docs/architecture.md, and the scenarios
// built a central-difference step either side of each: the maps Gnomon does not differentiate
// by AD (the case reader, the trim, the initial-state construction, a parameter's way into the
// right-hand side) are differentiated through them.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "scenario/case_spec.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::sensitivity {

struct Parameter {
  std::string name;      // "initial.altitude_ft", "F16_aero:CX_tbl[3;5]"
  double nominal = 0.0;  // in the unit of its name (a DAVE-ML offset: 0)
  // Its size, max(|nominal|, 1), or for a DAVE-ML offset max(|value it offsets|, 1): the
  // step's scale and the sensitivity tolerances' (CVODES' pbar).
  double scale = 1.0;
  double step = 0.0;  // central-difference step, in the same unit
  // An [initial] key: it reaches the run only through the initial state and, when the case
  // trims, the trimmed vehicle parameters.
  bool initial_only = false;
  // An [initial] or [event] key: besides the initial state it reaches the right-hand side only
  // through the vehicle's run parameters (trim feed-forwards, commands), whose derivatives the
  // AD right-hand side carries (docs/sensitivity.md).
  bool through_parameters = false;
};

// The relative step: h = relative_step * max(|nominal|, 1) (docs/sensitivity.md).
inline constexpr double kRelativeStep = 1e-5;

// The step of the central differences along the trajectory (an event or stop time's
// derivative, dg/dt along f): 1e-4 s moves a vehicle at 100 m/s by 1 cm, far above the
// position's rounding in ECEF (1e-9 m) and short enough that the O(e^2) error stays near 1e-8.
inline double trajectory_step(double t) {
  return 1e-4 * std::max(1.0, std::abs(t));
}

// The step of a parameter whose differences move a value of size `scale_value`: relative_step
// max(|scale_value|, 1). For a DAVE-ML offset (nominal 0) scale_value is the value it offsets
// (runner::offset_base_value): 1e-5 N on a 1.7e7 N thrust is 2 700 units in the last place of
// it, so the offset actually applied differs from the step by 1e-4 of itself.
inline double difference_step(double scale_value, double relative_step = kRelativeStep) {
  return relative_step * std::max(std::abs(scale_value), 1.0);
}

struct PerturbedScenarios {
  simulator::Scenario plus;   // the parameter at nominal + step
  simulator::Scenario minus;  // at nominal - step
};

// What a caller does to every built scenario (the CLI applies its solver options).
using ScenarioFinish = std::function<simulator::Scenario(simulator::Scenario)>;

struct Problem {
  simulator::Scenario nominal;
  std::vector<Parameter> parameters;
  std::vector<PerturbedScenarios> perturbed;  // by parameter
  // The sensitivities' local errors in the integrator's step-size control, with tolerances
  // this factor looser than the state's (relative rtol x factor, absolute atol x factor /
  // max(|p_j|, 1)): at 10 case 17's sensitivities stay within 1e-7 of a run at factor 0.1 (case
  // 13.1's within 1e-7) and case 13.1 takes 25 % fewer steps (docs/sensitivity.md, Cost;
  // error_control_test.cpp).
  bool error_control = true;
  double tolerance_factor = 10.0;
};

// Reads the case with `base` overrides, checks the names and builds the scenarios. Throws
// std::invalid_argument "--param NAME: what is wrong" for a name that is unknown, not a number
// or cannot be differentiated (solver and output settings, the turbulence noise), and
// runner::CaseError for a bad case file. A DAVE-ML offset of a trimmed case puts its perturbed
// scenarios on the trim's tangent (not solved again); with `retrim` they are trimmed again at
// p +- h like every other parameter's (whole-run differences, the checks' reference).
Problem make_problem(const std::string& case_path, const std::vector<runner::Override>& base,
                     const std::vector<std::string>& names, const ScenarioFinish& finish = {},
                     double relative_step = kRelativeStep, bool retrim = false);

}  // namespace gnomon::sensitivity
