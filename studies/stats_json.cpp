#include "studies/stats_json.hpp"

namespace gnomon::harness {

void write_integrator_stats(JsonWriter& j, const solvers::IntegratorStats& s) {
  j.key("steps");
  j.value(s.steps);
  j.key("rhs_evals");
  j.value(s.rhs_evals);
  j.key("jac_evals");
  j.value(s.jac_evals);
  j.key("linear_setups");
  j.value(s.linear_setups);
  j.key("linear_solves");
  j.value(s.linear_solves);
  j.key("newton_iters");
  j.value(s.newton_iters);
  j.key("newton_conv_fails");
  j.value(s.newton_conv_fails);
  j.key("error_test_fails");
  j.value(s.error_test_fails);
  j.key("root_evals");
  j.value(s.root_evals);
  j.key("max_quaternion_norm_error");
  j.value(s.max_quaternion_norm_error);
  j.key("solver_warnings");
  j.value(s.solver_warnings);
  j.key("first_solver_warning");
  if (s.solver_warnings > 0) {
    j.value(s.first_solver_warning);
  } else {
    j.null();
  }
}

}  // namespace gnomon::harness
