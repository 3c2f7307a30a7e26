#pragma once
// The vehicle a case file's [vehicle] section describes: read into a spec (parse phase), then
// built (build phase). One reader and builder per vehicle family, each in its own file; the F-16
// builder also trims, which sets the initial pitch and the trim feed-forwards.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "models/vehicles/vehicle.hpp"
#include "scenario/case_file.hpp"
#include "scenario/case_spec.hpp"
#include "scenario/vehicle_cache.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::runner {

VehicleSpec read_vehicle(const CaseFile& cf, const std::string& id,
                         const eom::InitialCondition& initial);
// Fills sc.vehicle and sc.vehicle_parameters (and, for a trimmed F-16, sc.initial's pitch and
// sc.trim) from the spec.
void build_vehicle(const CaseSpec& spec, simulator::Scenario& sc, VehicleCache* cache = nullptr);

// The perturbations spec.dml_settings ask for (none when it is empty). Throws CaseError naming
// the case and the parameter.
models::Perturbations dml_perturbations(const CaseSpec& spec, const models::Vehicle& vehicle);

// A DAVE-ML model path from a case file: absolute, relative to the case file, or a bundled
// model under <data>/models/data/.
std::string resolve_model_path(const CaseFile& cf, const std::string& name);

// Repeatable "VARIABLE VALUE" entries (values in the model's own units), each checked against
// the model so a bad one is reported at its line.
std::vector<std::pair<std::string, double>> read_overrides(const CaseFile& cf,
                                                           const std::string& key,
                                                           const std::string& model_path);

// `type = f16`, the compiled F-16 that vehicles/f16.vehicle replaced (issue 16): a one-line
// error at its line saying what to write instead. Runs before the schema check, whose
// answer would only be that f16 is not a type.
void refuse_removed_vehicle_type(const CaseFile& cf);
// file_vehicle_builder.cpp
FileVehicleSpec read_file_vehicle(const CaseFile& cf);
void build_file_vehicle(const CaseSpec& spec, const FileVehicleSpec& v, simulator::Scenario& sc,
                        VehicleCache* cache = nullptr);

}  // namespace gnomon::runner
