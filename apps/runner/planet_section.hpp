#pragma once
// The [planet] and [stop] sections of a case file (docs/planets.md).
#include <string>
#include <vector>

#include "apps/runner/case_file.hpp"
#include "models/environment/planet.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::runner {

// The planet of [planet] (the wgs84 preset when the section is absent). Warnings (a harmonics
// file whose GM differs from the planet's) are appended to `notes`. The flat figure's origin is
// set by the caller once the initial point is known.
environment::Planet read_planet(const CaseFile& cf, std::vector<std::string>& notes);

// One `when = COLUMN below|above VALUE` of [stop], or ground_impact.
struct StopCondition {
  std::string reason;      // as the summary prints it: "altitudeMsl_ft below 0", "ground impact"
  std::size_t column = 0;  // in output_row's layout
  double threshold_si = 0.0;
  int direction = -1;  // -1 below, +1 above
};

// [stop]: `when` (repeatable) and `ground_impact`. Columns are NASA or SI names of the output, or
// the vehicle's extra columns; VALUE is in the unit of the name given.
std::vector<StopCondition> read_stop(const CaseFile& cf, const models::Vehicle& vehicle,
                                     const environment::Planet& planet);

}  // namespace gnomon::runner
