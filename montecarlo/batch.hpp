#pragma once
// A batch of runs: run k samples its dispersions from (seed, k), builds its scenario through
// the case reader's override path, runs it without writing rows, and is handed to one
// consumer thread in completion order. Runs are pulled from an atomic counter by T threads.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "montecarlo/dispersion.hpp"
#include "montecarlo/run_record.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::montecarlo {

// Builds the scenario of one run from its dispersed values (as case-file overrides). Throws
// runner::CaseError when the values are rejected or the trim fails.
using ScenarioFactory =
    std::function<simulator::Scenario(const std::vector<runner::Override>& dispersed)>;

struct BatchSettings {
  std::uint64_t seed = 1;
  bool keep_trajectories = false;
  // With keep_trajectories: the runs whose rows are kept, sorted; empty means every run.
  std::vector<std::uint64_t> trajectory_runs;
  bool keeps_trajectory(std::uint64_t run) const;
};

// The summary's columns for a batch of this scenario and these dispersions.
BatchLayout make_layout(const simulator::Scenario& nominal, const DispersionSpec& spec);

// Run k alone. Failures are recorded in the record, never thrown.
RunRecord run_one(const DispersionSpec& spec, const BatchLayout& layout,
                  const ScenarioFactory& factory, const BatchSettings& settings, std::uint64_t k);

// Runs `todo` on `threads` threads. `consume` is called on the calling thread only, with every
// record finished since its last call (so the caller may commit them in one go), until all are
// done. An exception from `consume` stops the batch (the workers finish their current run) and
// is rethrown.
void run_batch(const DispersionSpec& spec, const BatchLayout& layout,
               const ScenarioFactory& factory, const BatchSettings& settings,
               const std::vector<std::uint64_t>& todo, unsigned threads,
               const std::function<void(std::vector<RunRecord>&&)>& consume);

}  // namespace gnomon::montecarlo
