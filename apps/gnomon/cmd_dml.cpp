// `gnomon dml check|eval|info`: the DAVE-ML engine at the command line.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/dml_command.hpp"

namespace gnomon::cli {

namespace dml_command {

const char* const kUsage =
    "usage: gnomon dml check FILE...\n"
    "       gnomon dml eval FILE [--internal] NAME=VALUE...   (--all = --internal)\n"
    "       gnomon dml eval FILE [--internal] [NAME=VALUE...] --sweep VAR=FROM:TO:COUNT\n"
    "                [--sweep VAR2=...] --output sweep.csv [--plot sweep.png]\n"
    "       gnomon dml info FILE\n";

int usage_error(const std::string& problem) {
  std::cerr << "gnomon dml: " << problem << "\n" << kUsage;
  return kBadInput;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string units_of(const dml::VariableInfo& v) {
  return v.units.empty() ? "" : " " + v.units;
}

}  // namespace dml_command

int cmd_dml(const std::vector<std::string>& args) {
  using namespace dml_command;
  if (args.empty()) return usage_error("missing subcommand");
  const std::string& sub = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (sub == "check") return check(rest);
  if (sub == "eval") return eval(rest);
  if (sub == "info") return info(rest);
  if (sub == "--help" || sub == "-h" || sub == "help") {
    std::cout << kUsage;
    return kOk;
  }
  return usage_error("unknown subcommand '" + sub + "'");
}

}  // namespace gnomon::cli
