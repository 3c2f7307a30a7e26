#pragma once
// A scenario: everything one run needs, built once (scenario/build.hpp makes it from a case
// file) and run any number of times, also in several threads at once. Plain data: the loaded
// vehicle is shared and const; each run makes its own VehicleRunState from vehicle_parameters.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/trim/level_flight.hpp"
#include "models/trim/steady_flight.hpp"
#include "models/vehicles/vehicle.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::simulator {

// One change a command event makes: set (or add to) a vehicle parameter, by its slot in
// VehicleRunState::parameters (resolved from its name when the scenario was built).
struct ParameterStep {
  std::size_t slot = 0;
  std::string name;  // for the event log only
  double value_si = 0.0;
  bool increment = false;
};

// A command step declared in the case file: at time t, these parameter changes.
struct CommandEvent {
  std::string name;
  double t_s = 0.0;
  std::vector<ParameterStep> changes;
};

// A stop condition ([stop] of a case file): a state event on an output column that ends the run.
struct StopCondition {
  std::string reason;      // as the summary prints it: "altitudeMsl_ft below 0", "ground impact"
  std::size_t column = 0;  // in output_row's layout
  double threshold_si = 0.0;
  int direction = -1;  // -1 below, +1 above
};

// The trim a scenario was built with: the unknowns and what they mean at the trim point.
using TrimResult = trim::LevelFlightTrim;

struct Scenario {
  std::string id;  // the case file's stem ("atmos_13p1")
  std::string title;
  std::string path;          // the case file
  std::string reference_id;  // NASA data set it is compared with
  double end_time_s = 0.0;
  double output_interval_s = 0.1;
  eom::Environment environment;
  eom::InitialCondition initial;  // after trim: the trimmed pitch
  std::shared_ptr<const models::Vehicle> vehicle;
  std::vector<double> vehicle_parameters;  // a run starts from these (trim applied)
  // By slot of the vehicle's dml_models(): its perturbation in every run of this scenario (a
  // Monte Carlo run's sampled DAVE-ML parameters), or none. Const, so runs share them.
  std::vector<std::shared_ptr<const dml::Perturbation>> dml_perturbations;
  solvers::IntegratorOptions solver;
  std::vector<CommandEvent> time_events;
  std::vector<StopCondition> stops;
  std::optional<TrimResult> trim;  // set when the scenario was trimmed (level flight)
  // Set when a steady-flight [trim] built it: what it solved and its unknowns at the solution.
  struct SteadyTrim {
    trim::SteadyFlightSetup setup;
    std::vector<std::string> unknown_names;
    std::vector<double> unknowns;
  };
  std::optional<SteadyTrim> steady_trim;
  std::vector<std::string> notes;  // warnings met while building, printed with the summary
};

}  // namespace gnomon::simulator
