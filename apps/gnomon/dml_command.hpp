#pragma once
// The pieces of `gnomon dml`: one function per subcommand (args exclude "dml" and the
// subcommand's name) and the wording they share. Exit status as in commands.hpp.
#include <string>
#include <vector>

#include "models/dml/model.hpp"

namespace gnomon::cli::dml_command {

constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

extern const char* const kUsage;

// The problem and the usage text on stderr; returns kBadInput.
int usage_error(const std::string& problem);
// A value as every `gnomon dml` subcommand prints it (%.12g).
std::string number(double v);
// " UNITS", or nothing for a variable without units.
std::string units_of(const dml::VariableInfo& v);

int check(const std::vector<std::string>& files);
int eval(const std::vector<std::string>& args);
int info(const std::vector<std::string>& args);

}  // namespace gnomon::cli::dml_command
