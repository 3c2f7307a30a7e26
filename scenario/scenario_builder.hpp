#pragma once
// The build phase: a CaseSpec becomes a Scenario (vehicle loaded, event parameters resolved to
// slots, trimmed when the case asks for it). The spec is not changed.
#include <memory>
#include <string>
#include <vector>

#include "scenario/case_spec.hpp"
#include "scenario/vehicle_cache.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::runner {

// With a cache, a vehicle whose configuration was loaded before is shared, not loaded again.
simulator::Scenario build_scenario(const CaseSpec& spec, VehicleCache* cache = nullptr);

// parse_case then build_scenario.
simulator::Scenario load_case(const std::string& id_or_path);

}  // namespace gnomon::runner
