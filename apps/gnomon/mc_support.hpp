#pragma once
// What `gnomon mc` and `gnomon run --mc-run` share: the batch's dispersions and the scenario of
// one run, built the same way by both so that a single run reproduces its batch row exactly.
#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "montecarlo/batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "views/export_format.hpp"

namespace gnomon::cli {

// --dispersions FILE, else the case's own [dispersion] and [correlation] sections, with the
// nominal values from the case after the --set overrides. Throws runner::CaseError.
montecarlo::DispersionSpec load_batch_dispersions(const boost::program_options::variables_map& vm,
                                                  const std::string& case_path);

// A run's scenario: the case read with --set and then the run's dispersed values, built
// (re-trimmed when the case trims), with the command line's solver options.
montecarlo::ScenarioFactory scenario_factory(const boost::program_options::variables_map& vm,
                                             const std::string& case_path);

// --trajectories none | all | K,K,...: whether rows are kept and for which runs (sorted; empty
// for all). Throws std::invalid_argument naming the option.
void read_trajectory_runs(const std::string& text, std::uint64_t runs,
                          montecarlo::BatchSettings& settings);

// --export FORMAT DIR (repeatable): checked against the case's body before any run. Throws
// views::ExportError naming the option.
std::vector<std::pair<views::ExportFormat, std::string>> read_mc_exports(
    const boost::program_options::variables_map& vm, const simulator::Scenario& nominal,
    bool keeps_trajectories);

// Writes DIR/CASE_run_K.kml (or .acmi) for every run whose rows were kept, each file whole or
// not at all. Returns how many files were written.
std::size_t write_mc_exports(
    const std::vector<std::pair<views::ExportFormat, std::string>>& exports,
    const simulator::Scenario& nominal, const montecarlo::BatchLayout& layout,
    const std::vector<montecarlo::RunRecord>& rows);

// The solver settings as one line ("cvode-bdf rtol=1e-06 ..."), recorded with the batch.
std::string solver_settings(const simulator::Scenario& c);

}  // namespace gnomon::cli
