#pragma once
// The shape every `gnomon COMMAND CASE ...` shares: parsing with CASE as the positional, --help,
// a missing CASE, and which failures exit 1 (the solver gave up) or 2 (bad input).
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/program_options.hpp>

namespace gnomon::cli {

// Parses args against desc (with CASE as the first positional); unknown options are errors.
boost::program_options::variables_map parse_command(
    const std::vector<std::string>& args, const boost::program_options::options_description& desc,
    const char* positional_name);

// parse_command for `gnomon COMMAND CASE`: nullopt when the command is done before it starts,
// with exit_status 0 after --help and 2 after a one-line error (a bad option, no CASE).
std::optional<boost::program_options::variables_map> parse_case_command(
    std::string_view command, const std::vector<std::string>& args,
    const boost::program_options::options_description& desc, int& exit_status);

// Runs body and turns what it throws into one line on stderr: 1 for a solver that gave up, 2 for
// anything else (bad input). Returns body's status when it returns.
int report_failures(std::string_view command, const std::function<int()>& body);

}  // namespace gnomon::cli
