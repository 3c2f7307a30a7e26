#pragma once
// The one JSON form of the integrator statistics: `gnomon run --stats` and the bench file both
// write it, so a field added to IntegratorStats is added here once.
#include "solvers/integrator.hpp"
#include "studies/json_writer.hpp"

namespace gnomon::harness {

// Every IntegratorStats field as "key": value pairs into the object `j` has open.
void write_integrator_stats(JsonWriter& j, const solvers::IntegratorStats& s);

}  // namespace gnomon::harness
