#pragma once
// The batch's result files, built from the journal's records: /summary (a compound table, one
// row per run) and /trajectories/run_K in HDF5, and the same summary as CSV beside it. Both
// appear whole or not at all (written to a temporary name, then renamed).
#include <string>
#include <utility>
#include <vector>

#include "montecarlo/run_record.hpp"

namespace gnomon::montecarlo {

// The summary's field names in order: run, seed, status, message, the inputs, the outputs,
// the event times, steps, rhs_evals, wall_time_s.
std::vector<std::string> summary_fields(const BatchLayout& layout);

// Longest message kept in the fixed-length `message` field (longer ones are cut).
constexpr std::size_t kMessageBytes = 256;

// `runs` sorted by run index. Attributes are written on the root group: text ones as strings,
// and n_runs and n_failed as integers.
void write_hdf5(const std::string& path, const BatchLayout& layout,
                const std::vector<RunRecord>& runs,
                const std::vector<std::pair<std::string, std::string>>& text_attributes,
                bool trajectories);
void write_summary_csv(const std::string& path, const BatchLayout& layout,
                       const std::vector<RunRecord>& runs);

}  // namespace gnomon::montecarlo
