#pragma once
// The [planet] and [stop] sections of a case file (docs/planets.md).
#include <string>
#include <vector>

#include "models/environment/planet.hpp"
#include "models/vehicles/vehicle.hpp"
#include "scenario/case_file.hpp"
#include "scenario/case_spec.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::runner {

// The planet of [planet] (the wgs84 preset when the section is absent). Warnings (a harmonics
// file whose GM differs from the planet's) are appended to `notes`. The flat figure's origin is
// set by the caller once the initial point is known.
environment::Planet read_planet(const CaseFile& cf, std::vector<std::string>& notes);

// [stop]: `when` (repeatable) and `ground_impact`, as written; the columns are resolved against
// the vehicle's output when the scenario is built.
std::vector<StopSpec> read_stop(const CaseFile& cf);

// Columns are NASA or SI names of the output, or the vehicle's extra columns; VALUE is in the
// unit of the name given. Throws CaseError naming the case file and line of an unknown column.
std::vector<simulator::StopCondition> resolve_stops(const CaseSpec& spec,
                                                    const models::Vehicle& vehicle);

}  // namespace gnomon::runner
