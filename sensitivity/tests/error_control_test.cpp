// The sensitivities' tolerances (docs/sensitivity.md, Cost): CVODES controls their local errors
// with tolerances a factor Problem::tolerance_factor looser than the state's. These tests hold
// that default to what the docs claim: against a run whose sensitivity tolerances are 10 times
// tighter than the state's, every column of case 17 within 2e-7 of its scale, and case 13.1's
// within 5e-7 for the parameters whose sensitivities converge with the tolerance at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "sensitivity/run.hpp"
#include "sensitivity/tests/fd_check.hpp"

namespace gnomon::sensitivity {
namespace {

struct Rows {
  std::vector<std::vector<double>> values, derivatives;
  long steps = 0;
};

Rows rows_of(const Problem& p) {
  Rows r;
  r.steps = run(p, [&](std::span<const double> row, std::span<const double> d) {
              r.values.emplace_back(row.begin(), row.end());
              r.derivatives.emplace_back(d.begin(), d.end());
            }).run.result.stats.steps;
  return r;
}

// Per parameter, the largest difference between `a` and the reference `ref` over every row and
// column, relative to the column's scale: the largest derivative of its vector in `ref`, with a
// floor of 1e-2 of the vector's values (so 2e-9 of them at the 2e-7 case 17 is allowed), for
// columns that are zero.
struct Worst {
  double ratio = 0.0;
  std::string column;
};
std::vector<Worst> worst_differences(const Problem& p, const Rows& ref, const Rows& a) {
  const auto names =
      runner::column_names(runner::UnitSystem::si, p.nominal.vehicle->extra_column_names());
  const std::size_t columns = names.size();
  std::vector<Worst> out(p.parameters.size());
  for (std::size_t j = 0; j < p.parameters.size(); ++j) {
    for (std::size_t c = 0; c < columns; ++c) {
      double scale = 0.0, value_scale = 1.0, err = 0.0;
      for (std::size_t o = 0; o < columns; ++o) {
        if (testing::vector_of(names[o]) != testing::vector_of(names[c])) continue;
        for (const auto& r : ref.derivatives) scale = std::max(scale, std::abs(r[j * columns + o]));
        for (const auto& r : ref.values) value_scale = std::max(value_scale, std::abs(r[o]));
      }
      for (std::size_t k = 0; k < ref.derivatives.size() && k < a.derivatives.size(); ++k) {
        err = std::max(
            err, std::abs(ref.derivatives[k][j * columns + c] - a.derivatives[k][j * columns + c]));
      }
      const double ratio = err / std::max(scale, 1e-2 * value_scale);
      if (ratio >= out[j].ratio) out[j] = {ratio, names[c]};
    }
  }
  return out;
}

// Case 13.1 with the FD check's 0.5 ft step (fd_slow_test.cpp): the bundled 100 ft step
// saturates the elevator and throttle, whose limiters the sensitivities do not see, and there
// the sensitivities depend on the step sequence at any tolerance (docs/sensitivity.md, "What
// is not differentiated").
const std::vector<runner::Override>& case13p1_base() {
  static const std::vector<runner::Override> b = {
      {"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}};
  return b;
}

const std::vector<std::string>& case13p1_parameters() {
  static const std::vector<std::string> p = {
      "initial.altitude_ft",         "initial.euler_deg[0]",
      "initial.euler_deg[2]",        "initial.body_rate_deg_s[0]",
      "F16_inertia:vrsPositionOfCM", "event.altitude_step.altitude_command_ft"};
  return p;
}

const std::vector<std::string>& case17_parameters() {
  static const std::vector<std::string> p = {"vehicle.coast_time_s", "initial.euler_deg[1]",
                                             "initial.velocity_ned_ft_s[1]", "initial.altitude_m"};
  return p;
}

void expect_default_within(const std::string& case_id, const std::vector<runner::Override>& base,
                           const std::vector<std::string>& params, double allowed) {
  Problem p = make_problem(runner::resolve_case_path(case_id), base, params);
  const Rows by_default = rows_of(p);
  p.tolerance_factor = 0.1;
  const Rows tighter = rows_of(p);
  ASSERT_EQ(by_default.derivatives.size(), tighter.derivatives.size());
  const std::vector<Worst> w = worst_differences(p, tighter, by_default);
  for (std::size_t j = 0; j < params.size(); ++j) {
    std::printf("%s: d(%s)/d(%s) differs by %.2g of its scale\n", case_id.c_str(),
                w[j].column.c_str(), params[j].c_str(), w[j].ratio);
    EXPECT_LE(w[j].ratio, allowed)
        << case_id << ": d(" << w[j].column << ")/d(" << params[j] << ")";
  }
}

// Its worst was 9.3e-8 while the position state was Earth-centred and is 1.1e-7 (the pitch rate
// by the initial pitch) measured from the launch point, a different step sequence: a margin
// of five under the 1e-6 the checks against finite differences claim.
TEST(SensitivityTolerances, DefaultAgreesWithTighterOnCase17) {
  expect_default_within("atmos_17", {}, case17_parameters(), 2e-7);
}

// 1e-6, the accuracy the sensitivities claim: the worst, the aileron by the CG as the inertia
// model's DAVE-ML constant (F16_inertia:vrsPositionOfCM), is 9.3e-8 (7.4e-7 while the vehicle's
// own columns were differenced along the sensitivities rather than taken by AD).
TEST(SensitivityTolerances, DefaultAgreesWithTighterOnCase13p1) {
  expect_default_within("atmos_13p1", case13p1_base(), case13p1_parameters(), 1e-6);
}

// The measurement behind docs/sensitivity.md's table of tolerance factors (steps and the worst
// difference per parameter against the factor 0.1), not a check:
//   build/sensitivity/tests/sensitivity_error_control_test --gtest_also_run_disabled_tests
//       --gtest_filter='SensitivityTolerances.DISABLED_*'
// "off" is CVodeSetSensErrCon(false): the steps are the state's alone.
TEST(SensitivityTolerances, DISABLED_StepsAndDifferencesByFactor) {
  struct Case {
    std::string id;
    std::vector<runner::Override> base;
    std::vector<std::string> params;
  };
  std::vector<std::string> all13 = case13p1_parameters();
  for (const char* extra :
       {"initial.velocity_ned_ft_s[0]", "event.altitude_step.time_s", "F16_aero:cm"}) {
    all13.emplace_back(extra);
  }
  for (const Case& c : {Case{"atmos_13p1", case13p1_base(), all13}, Case{"atmos_13p1", {}, all13},
                        Case{"atmos_17", {}, case17_parameters()}}) {
    Problem p = make_problem(runner::resolve_case_path(c.id), c.base, c.params);
    p.tolerance_factor = 0.1;
    const Rows ref = rows_of(p);
    std::printf("%s%s, reference (factor 0.1) %ld steps; parameters:", c.id.c_str(),
                c.base.empty() ? " as bundled" : " with a 0.5 ft step", ref.steps);
    for (const std::string& name : c.params) std::printf(" %s", name.c_str());
    std::printf("\n");
    for (double f : {0.0, 1.0, 10.0, 100.0, 1e3, 1e4}) {
      p.error_control = f > 0.0;
      p.tolerance_factor = f > 0.0 ? f : 1.0;
      const Rows r = rows_of(p);
      if (f > 0.0) {
        std::printf("  factor %-6g %6ld steps:", f, r.steps);
      } else {
        std::printf("  off          %6ld steps:", r.steps);
      }
      for (const Worst& w : worst_differences(p, ref, r)) std::printf(" %.1e", w.ratio);
      std::printf("\n");
    }
  }
}

}  // namespace
}  // namespace gnomon::sensitivity
