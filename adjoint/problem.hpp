#pragma once
// What `gnomon gradient` differentiates: one output column at one time (the objective) and the
// parameters, by the names of `gnomon sensitivity` (docs/adjoint.md). DAVE-ML variables and table
// points are resolved to the models' indices for the adjoint's reverse products; every other
// name (initial conditions, vehicle and case keys) goes through sensitivity::make_problem's
// perturbed scenarios, as forward sensitivities do.
#include <cstddef>
#include <string>
#include <vector>

#include "scenario/case_spec.hpp"
#include "sensitivity/parameters.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::adjoint {

// "altitudeMsl_ft@20": the column (gnomon run's name, in the units it names) at time_s.
// "longitude_deg@stop": at the time tau(p) a [stop] condition ends the run (time_s its nominal
// value), which moves with the parameters; there the time column is an objective too (dtau/dp).
struct Objective {
  std::string text;
  std::string column_name;
  std::size_t column = 0;  // in simulator::output_row's layout
  double time_s = 0.0;
  double to_output = 1.0;  // SI -> the column's unit
  bool at_stop = false;
  std::size_t stop = 0;  // Scenario::stops, when at_stop
};

// A DAVE-ML parameter: an additive offset of a variable or of one table point (in the model's
// units), as `gnomon mc` and `gnomon sensitivity` take it.
struct DmlParameter {
  std::size_t slot = 0;  // in Vehicle::dml_models()
  bool table_point = false;
  std::size_t index = 0;  // variable, or table (Model::tables())
  std::size_t flat = 0;   // the point, last index fastest
  // Where the adjoint differences it (a static model's variable, the trim's residual), its
  // offset's step (sensitivity::difference_step of the value it offsets).
  double step = sensitivity::kRelativeStep;
};

// The scenario's perturbations with `offset` added to DAVE-ML parameter d (in its model's
// unit), for the differences the adjoint takes by it.
models::Perturbations offset_perturbations(const simulator::Scenario& sc, const DmlParameter& d,
                                           double offset);

struct GradientProblem {
  simulator::Scenario nominal;
  Objective objective;
  runner::UnitSystem units = runner::UnitSystem::nasa;
  std::vector<std::string> names;  // every parameter, in the order given (MODEL:* expanded)
  // By name: an index into dml (dml_parameter) or into case_params.parameters.
  std::vector<bool> is_dml;
  std::vector<std::size_t> where;
  std::vector<DmlParameter> dml;
  sensitivity::Problem case_params;  // its nominal is unused when it has no parameters
  // The case trims (level or steady flight) and DAVE-ML parameters re-trim: the gradient adds
  // the trim's term (adjoint/trim.hpp). Off for --hold-trim and for cases that do not trim.
  bool retrim = false;
};

// Throws std::invalid_argument with a one-line message naming the option (--objective,
// --params) for an unknown column, a time outside [0, end], an unknown or non-differentiable
// parameter, a parameter given twice; runner::CaseError for a bad case file. hold_trim: DAVE-ML
// parameters of a trimmed case hold the trimmed state and controls.
GradientProblem make_problem(const std::string& case_path,
                             const std::vector<runner::Override>& overrides,
                             const std::string& objective, const std::vector<std::string>& params,
                             runner::UnitSystem units, bool hold_trim,
                             const sensitivity::ScenarioFinish& finish = {});

// `MODEL:*` becomes every point of every gridded table of MODEL ("F16_aero:CX_table[0;0]",
// ...); other names stay. Throws std::invalid_argument for an unknown MODEL.
std::vector<std::string> expand_names(const models::Vehicle& vehicle,
                                      const std::vector<std::string>& params);

}  // namespace gnomon::adjoint
