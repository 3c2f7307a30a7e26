#pragma once
// A check case made runnable: the case file turned into an environment, a vehicle, an initial
// state, solver settings and events; and the one run loop that produces output rows.
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "apps/runner/case_file.hpp"
#include "apps/runner/output_columns.hpp"
#include "apps/runner/planet_section.hpp"
#include "events/run_loop.hpp"
#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/vehicles/vehicle.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::runner {

// A command step declared in the case file: at time t, set (or add to) vehicle parameters.
struct ParameterChange {
  std::string parameter;
  double value_si = 0.0;
  bool increment = false;
};
struct CaseTimeEvent {
  std::string name;
  double t_s = 0.0;
  std::vector<ParameterChange> changes;
};

struct Case {
  std::string id;
  std::string title;
  std::string path;
  std::string reference_id;  // NASA data set it is compared with ([case] reference; default id)
  double end_time_s = 0.0;
  double output_interval_s = 0.1;
  eom::Environment environment;
  eom::InitialCondition initial;
  std::shared_ptr<models::Vehicle> vehicle;
  solvers::IntegratorOptions solver;
  std::vector<CaseTimeEvent> time_events;
  std::vector<StopCondition> stops;  // [stop]
  std::vector<std::string> notes;    // printed with the summary (trim results, ...)
};

// Where bundled cases and models live (GNOMON_DATA_DIR overrides the compiled-in source dir).
std::string data_dir();
// A bundled id ("atmos_01", "moon_shot") or a path to a case file -> the path.
std::string resolve_case_path(const std::string& id_or_path);
// The NASA check cases (cases/*.case), ids with their titles, sorted.
std::vector<std::pair<std::string, std::string>> bundled_cases();
// The examples beyond the check cases (cases/examples/*.case), which have no participants.
std::vector<std::pair<std::string, std::string>> example_cases();

// Reads and checks a case file completely (unknown keys are errors), building the vehicle.
Case load_case(const std::string& id_or_path);

// The right-hand side, exact AD Jacobian and structural pattern for the solvers.
solvers::OdeSystem make_system(const eom::Environment& env,
                               std::shared_ptr<const models::Vehicle> vehicle);

// Output row (SI) for a state: NASA's columns then the vehicle's extras.
std::size_t num_output_columns(const models::Vehicle& vehicle);
void output_row(const eom::Environment& env, const models::Vehicle& vehicle, double t,
                std::span<const double> y, std::span<double> row_si);

struct RunSummary {
  events::RunResult result;
  double wall_time_s = 0.0;
  std::size_t rows = 0;
};

// Called for every output row (SI values, output_row's layout).
using RowSink = std::function<void(std::span<const double> row_si)>;

// Runs the case from t = 0 to its end time with its events, handing each output row to the
// sink. Throws solvers::SolverError on failure after the rows so far were handed over.
RunSummary run_case(Case& c, const RowSink& sink);

}  // namespace gnomon::runner
