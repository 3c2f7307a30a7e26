#pragma once
// A batch of one case file, as `gnomon mc` and gnomon.mc() (Python) both make it: the
// dispersions read once, and each run's scenario built from the case through the case
// reader's override path, so that a run reproduces its batch row whoever started it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo/batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/case_spec.hpp"

namespace gnomon::montecarlo {

// dispersions_file when given (its own sections only), else the case's [dispersion] and
// [correlation] sections, with the nominal values from the case read with `overrides`.
// Throws runner::CaseError naming the file and line.
DispersionSpec load_case_dispersions(const std::string& case_path,
                                     const std::vector<runner::Override>& overrides,
                                     const std::optional<std::string>& dispersions_file);

// What a caller does to each built scenario (the CLI applies its solver options).
using ScenarioFinish = std::function<simulator::Scenario(simulator::Scenario)>;

// Run k's scenario: the case read with `base`, then the run's dispersed values, built
// (re-trimmed when the case trims) and passed through `finish` when one is given. One vehicle
// cache serves the batch: the vehicle is loaded once unless a run disperses it.
ScenarioFactory case_scenario_factory(const std::string& case_path,
                                      const std::vector<runner::Override>& base,
                                      ScenarioFinish finish = {});

}  // namespace gnomon::montecarlo
