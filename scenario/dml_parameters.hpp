#pragma once
// Parameters of a vehicle's DAVE-ML models, named MODEL:ID as in docs/architecture.md:
//   F16_aero:cxq          a variable (varID, or its name attribute: F16_aero:CXq)
//   uncertainty:k1        a variable with an <uncertainty>: the value is its sample
//   F16_aero:CX_table[3;1] one point of a table (indices from 0, one per dimension)
// A variable or table point without an <uncertainty> takes an additive offset (in the model's
// units); one with an <uncertainty> takes a sample as its file defines it (effect additive,
// multiplicative, percentage or absolute). Resolved to indices once, when a scenario is built.
#include <cstddef>
#include <string>
#include <vector>

#include "models/vehicles/vehicle.hpp"

namespace gnomon::runner {

// One value for a DAVE-ML parameter, from an override (--set, a Monte Carlo run's sample).
struct DmlSetting {
  std::string parameter;  // "F16_aero:cxq"
  double value = 0.0;
};

struct DmlTarget {
  enum class Kind { uncertain, variable, table_point };
  std::size_t slot = 0;  // in Vehicle::dml_models()
  Kind kind = Kind::variable;
  std::size_t index = 0;                               // uncertain parameter, variable or table
  std::size_t flat = 0;                                // the table point, last index fastest
  const dml::UncertainParameter* uncertain = nullptr;  // Kind::uncertain
};

// True for a name with a ':' (a DAVE-ML parameter, not a case-file key SECTION.KEY).
bool is_dml_parameter(const std::string& name);

// The target of `name` in `vehicle`'s models. Throws std::invalid_argument with a message that
// names the parameter and says what is wrong (no such model, variable, table or point).
DmlTarget find_dml_parameter(const models::Vehicle& vehicle, const std::string& name);

// The value an offset of `target` (a variable or a table point) adds to, as the vehicle loads
// it: the variable's start value (its initialValue with the vehicle's overrides) or, for one
// the model calculates, its value evaluated from the start values; the table point's value. The
// differences of a DAVE-ML parameter take their step relative to it (sensitivity::dml_step): an
// offset's own nominal is 0.
double offset_base_value(const models::Vehicle& vehicle, const DmlTarget& target);

// `base` (a scenario's perturbations, by slot) with `offset` added to the variable or table
// point `target`, in its model's unit: that slot's perturbation copied (or made) and offset,
// the others shared.
models::Perturbations with_offset(const models::Vehicle& vehicle, const models::Perturbations& base,
                                  const DmlTarget& target, double offset);

// The run's perturbations, one per model slot that has a setting (null for the others).
// Uncertain samples are set before offsets. Throws std::invalid_argument as find_dml_parameter.
models::Perturbations make_perturbations(const models::Vehicle& vehicle,
                                         const std::vector<DmlSetting>& settings);

}  // namespace gnomon::runner
