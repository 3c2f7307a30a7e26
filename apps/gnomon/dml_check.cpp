// `gnomon dml check FILE...`: every file's check cases, one line each and a total per file.
#include <iostream>
#include <string>
#include <vector>

#include "apps/gnomon/dml_command.hpp"

namespace gnomon::cli::dml_command {

namespace {

std::string mismatch_text(const dml::CheckMismatch& m) {
  return "'" + m.var_id + "' expected " + number(m.expected) + ", found " + number(m.found) +
         " (tol " + number(m.tol) + ")";
}

void print_shot(const dml::CheckShot& s) {
  std::cout << "  " << (s.passed ? "PASS" : "FAIL") << "  " << s.name;
  if (!s.worst_var.empty()) {
    std::cout << "  (worst " << s.worst_var << ": |error| " << number(s.worst_deviation)
              << " vs tol " << number(s.worst_tol) << ")";
  }
  std::cout << "\n";
  // The earliest computed internal value that disagrees is where to start looking.
  if (s.internal_failed) {
    std::cout << "        first internal value out of tolerance: "
              << mismatch_text(s.first_bad_internal) << "\n";
  } else if (s.output_failed) {
    std::cout << "        internal values agree; first output out of tolerance: "
              << mismatch_text(s.first_bad_output) << "\n";
  }
}

// One file's check cases; kFailed when any of them fails. Throws dml::LoadError.
int check_file(const std::string& file) {
  const dml::Model m = dml::Model::load(file);
  const auto shots = m.run_check_cases();
  std::size_t passed = 0, internal = 0;
  double worst = 0.0;
  std::string worst_var;
  std::cout << file << ": " << shots.size() << " check case(s)\n";
  for (const dml::CheckShot& s : shots) {
    passed += s.passed;
    internal += s.internal_checked;
    if (!s.worst_var.empty() && (worst_var.empty() || s.worst_ratio > worst)) {
      worst = s.worst_ratio;
      worst_var = s.worst_var + " in '" + s.name + "'";
    }
    print_shot(s);
  }
  if (shots.empty()) {
    std::cout << "  no check data: nothing to check, counted as a pass\n";
  } else {
    std::cout << "  " << passed << "/" << shots.size() << " passed, " << internal
              << " internal value(s) checked, largest |found - expected|/tol " << number(worst)
              << " (" << worst_var << ")\n";
  }
  return passed == shots.size() ? kOk : kFailed;
}

}  // namespace

int check(const std::vector<std::string>& files) {
  if (files.empty()) return usage_error("check needs at least one FILE");
  for (const std::string& f : files) {
    if (f.starts_with("--")) return usage_error("unknown option '" + f + "'");
  }
  int status = kOk;
  for (const std::string& file : files) {
    try {
      if (check_file(file) == kFailed && status == kOk) status = kFailed;
    } catch (const dml::LoadError& e) {
      std::cerr << e.what() << "\n";
      status = kBadInput;
    }
  }
  return status;
}

}  // namespace gnomon::cli::dml_command
