// The linear-algebra and Jacobian choices change how a trajectory is computed, not what it is:
// dense vs KLU and AD vs FD to 1e-8, relative to each column's scale, on a real case. Both
// differ by rounding, which an adaptive method may carry into a different step sequence, and
// from there the two runs differ by the integration's own error: on case 3's aero moments (a
// scale of 4e-4 ft lbf) that is some 1e-8 of the scale (IDA, dense: 1.4e-8 between the state's
// position measured from the planet's centre and from the initial point, 2026-12-17), and
// dense and KLU then differ by 3.5e-9 with IDA.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {

using Rows = std::vector<std::vector<double>>;

Rows run(const std::string& id, solvers::Method m, solvers::LinearSolver ls,
         solvers::JacobianKind jk) {
  simulator::Scenario c = load_case(id);
  c.solver.method = m;
  c.solver.linear_solver = ls;
  c.solver.jacobian = jk;
  Rows rows;
  simulator::run(c, [&](std::span<const double> r) { rows.emplace_back(r.begin(), r.end()); });
  return rows;
}

// Largest difference over the run, relative to the column's largest magnitude.
double max_relative_difference(const Rows& a, const Rows& b) {
  EXPECT_EQ(a.size(), b.size());
  const std::size_t ncol = a.front().size();
  double worst = 0.0;
  for (std::size_t j = 0; j < ncol; ++j) {
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      scale = std::max({scale, std::abs(a[i][j]), std::abs(b[i][j])});
      diff = std::max(diff, std::abs(a[i][j] - b[i][j]));
    }
    if (scale > 0.0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

class Implicit : public ::testing::TestWithParam<solvers::Method> {};

TEST_P(Implicit, DenseAndKluAgree) {
  const auto m = GetParam();
  const Rows dense = run("atmos_03", m, solvers::LinearSolver::dense, solvers::JacobianKind::ad);
  const Rows klu = run("atmos_03", m, solvers::LinearSolver::klu, solvers::JacobianKind::ad);
  EXPECT_LE(max_relative_difference(dense, klu), 1e-8);
}

TEST_P(Implicit, AdAndFdAgree) {
  const auto m = GetParam();
  const Rows ad = run("atmos_03", m, solvers::LinearSolver::dense, solvers::JacobianKind::ad);
  const Rows fd = run("atmos_03", m, solvers::LinearSolver::dense, solvers::JacobianKind::fd);
  EXPECT_LE(max_relative_difference(ad, fd), 1e-8);
  const Rows fd_klu = run("atmos_03", m, solvers::LinearSolver::klu, solvers::JacobianKind::fd);
  EXPECT_LE(max_relative_difference(ad, fd_klu), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Methods, Implicit,
                         ::testing::Values(solvers::Method::cvode_bdf,
                                           solvers::Method::arkode_esdirk, solvers::Method::ida,
                                           solvers::Method::radau5),
                         [](const auto& param_info) {
                           return test::method_test_name(param_info.param);
                         });

}  // namespace
}  // namespace gnomon::runner
