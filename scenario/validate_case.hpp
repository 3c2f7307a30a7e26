#pragma once
// A case run straight into a validation table and scored against NASA's participants, the
// way `gnomon validate` and the tests do it.
#include <functional>
#include <string>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "validation/compare.hpp"
#include "validation/table.hpp"

namespace gnomon::runner {

// Our trajectory in NASA's columns and units. `on_row` (optional) runs before each row is
// stored, e.g. to check for an interrupt.
validation::Table run_to_table(const simulator::Scenario& c,
                               simulator::RunSummary* summary = nullptr,
                               const std::function<void()>& on_row = {});

// The participant trajectories of a reference data set ("atmos_01").
std::vector<validation::Table> participants(const std::string& reference_id);

// Runs the case and compares it with the participants of `reference_id` (default: the case id).
validation::Report validate_case(const simulator::Scenario& c,
                                 const std::string& reference_id = {});

}  // namespace gnomon::runner
