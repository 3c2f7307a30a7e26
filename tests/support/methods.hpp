#pragma once
// The integrators the parameterized tests run, and a test-name fragment for each.
#include <algorithm>
#include <array>
#include <string>

#include "solvers/integrator.hpp"

namespace gnomon::test {

inline constexpr std::array<solvers::Method, 6> kAllMethods = {
    solvers::Method::cvode_bdf,     solvers::Method::cvode_adams, solvers::Method::arkode_erk,
    solvers::Method::arkode_esdirk, solvers::Method::ida,         solvers::Method::radau5};

// "arkode-esdirk" -> "arkode_esdirk": GoogleTest names take no '-'.
inline std::string method_test_name(solvers::Method m) {
  std::string name = solvers::method_name(m);
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace gnomon::test
