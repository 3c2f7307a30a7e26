#pragma once
// The solver options shared by `run` and `validate`: they override a case file's [solver].
#include <boost/program_options.hpp>

#include "apps/gnomon/command_line.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace gnomon::cli {

void add_solver_options(boost::program_options::options_description& desc);
// The scenario with the command line's solver options in place of the case file's (a copy;
// the loaded scenario is not changed). Throws std::invalid_argument with a one-line message for
// a bad value.
simulator::Scenario with_solver_options(const boost::program_options::variables_map& vm,
                                        const simulator::Scenario& scenario);

// --set SECTION.KEY=VALUE (repeatable): case-file values from the command line. Throws
// std::invalid_argument naming the option for one without '='.
std::vector<runner::Override> read_overrides(const boost::program_options::variables_map& vm);

// The case of the positional CASE with the command line's --set values applied when it is read.
simulator::Scenario load_case_with_overrides(const boost::program_options::variables_map& vm,
                                             const std::string& id_or_path);

}  // namespace gnomon::cli
