#pragma once
// What `gnomon mc` and `gnomon run --mc-run` share: the batch's dispersions and the scenario of
// one run, built the same way by both so that a single run reproduces its batch row exactly.
#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "montecarlo/batch.hpp"
#include "montecarlo/dispersion.hpp"

namespace gnomon::cli {

// --dispersions FILE, else the case's own [dispersion] and [correlation] sections, with the
// nominal values from the case after the --set overrides. Throws runner::CaseError.
montecarlo::DispersionSpec load_batch_dispersions(const boost::program_options::variables_map& vm,
                                                  const std::string& case_path);

// A run's scenario: the case read with --set and then the run's dispersed values, built
// (re-trimmed when the case trims), with the command line's solver options.
montecarlo::ScenarioFactory scenario_factory(const boost::program_options::variables_map& vm,
                                             const std::string& case_path);

// The solver settings as one line ("cvode-bdf rtol=1e-06 ..."), recorded with the batch.
std::string solver_settings(const simulator::Scenario& c);

}  // namespace gnomon::cli
