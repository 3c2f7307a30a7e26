#pragma once
// A case file read and checked: every section's values with units resolved to SI, model paths
// resolved, nothing built yet. Plain data, so a study can copy and change it (override.hpp)
// before scenario_builder.hpp turns it into a Scenario.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/trim/level_flight.hpp"
#include "models/vehicles/composed_spec.hpp"
#include "scenario/dml_parameters.hpp"
#include "scenario/steady_trim.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::runner {

// One "key = value" of an [event NAME] section other than time. Which vehicle parameter it
// sets, and the SI factor of its unit suffix, depend on the vehicle, so they are resolved when
// the scenario is built; the line is kept for that message.
struct EventAssignment {
  std::string key;  // as written, with any delta_ prefix and unit suffix
  double value = 0.0;
  int line = 0;
};

struct EventSpec {
  std::string name;
  double t_s = 0.0;
  std::vector<EventAssignment> assignments;
};

// [vehicle] file = vehicles/NAME.vehicle: the vehicle file read, the case's overrides applied.
struct FileVehicleSpec {
  models::ComposedVehicleSpec config;
  std::optional<SteadyTrimRequest> trim;  // [trim] present: trim before running
};

// One condition of [stop], as written.
struct StopSpec {
  std::string reason;  // "altitudeMsl_ft below 0", "ground impact"
  std::string column;  // as written (empty for ground_impact)
  double value = 0.0;  // in the unit of the column's name
  int direction = -1;  // -1 below, +1 above
  bool ground_impact = false;
  int line = 0;
};

using VehicleSpec = std::variant<FileVehicleSpec>;

struct CaseSpec {
  std::string id;    // the file's stem
  std::string path;  // the case file
  std::string title;
  std::string reference_id;  // [case] reference; default id
  double end_time_s = 0.0;
  double output_interval_s = 0.1;
  eom::Environment environment;
  eom::InitialCondition initial;
  solvers::IntegratorOptions solver;
  VehicleSpec vehicle;
  std::vector<EventSpec> events;
  std::vector<StopSpec> stops;
  std::vector<std::string> notes;  // warnings met while reading (a harmonics file's GM, ...)
  // Overrides of DAVE-ML parameters (MODEL:ID = VALUE, scenario/dml_parameters.hpp), checked
  // against the vehicle's models when the scenario is built.
  std::vector<DmlSetting> dml_settings;
};

// Where bundled cases and models live (GNOMON_DATA_DIR overrides the compiled-in source dir).
std::string data_dir();
// A bundled id ("atmos_01", "moon_shot") or a path to a case file -> the path.
std::string resolve_case_path(const std::string& id_or_path);
// The NASA check cases (cases/*.case), ids with their titles, sorted.
std::vector<std::pair<std::string, std::string>> bundled_cases();
// The examples beyond the check cases (cases/examples/*.case), which have no participants.
std::vector<std::pair<std::string, std::string>> example_cases();

// A value set from outside the case file: a parameter name SECTION.KEY (docs/architecture.md)
// and its value as the file would write it.
struct Override {
  std::string parameter;  // "initial.altitude_ft", "solver.rtol", "event.step.altitude_command_ft"
  std::string value;      // "31000"
};

// Reads and checks a case file completely (unknown keys are errors); throws CaseError naming
// the file and line. Overrides are applied first, in order, and checked as the file's own
// values are (an error names the override). An override whose name has a ':' sets a DAVE-ML
// parameter of the vehicle (CaseSpec::dml_settings) instead of a case-file key.
CaseSpec parse_case(const std::string& id_or_path, const std::vector<Override>& overrides = {});

}  // namespace gnomon::runner
