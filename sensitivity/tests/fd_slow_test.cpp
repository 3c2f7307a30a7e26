// Every sensitivity column of cases 1, 9, 13.1 and 17 against Richardson-extrapolated central
// differences of whole runs (fd_check.hpp), to 1e-6 relative. The steps are per parameter, in
// its unit: large enough that the difference runs' noise divided by the step stays far below
// 1e-6 of the derivative, small enough that the extrapolation's O(h^4) (or O(h^6)) error does
// too. Cases 1 and 9 difference adaptive runs at rtol 1e-12; cases 13.1 and 17 runs on a fixed
// grid (fd_check.hpp, fixed_step), whose noise is far smaller.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "scenario/scenario_builder.hpp"
#include "sensitivity/tests/fd_check.hpp"

namespace gnomon::sensitivity {
namespace {

using testing::expect_matches_finite_differences;
using testing::FdCheck;
// A step study for one parameter, by environment variables (disabled: run it with
// --gtest_also_run_disabled_tests --gtest_filter='*StepStudy'): P_CASE, P_BASE (overrides
// KEY=VALUE;...), P_PARAM, P_COLS and P_ROWS (;-separated SI column names and row indices),
// P_SRTOLS (the sensitivity runs' tolerances), P_RTOLS and P_STEPS (the difference runs'). It
// prints the sensitivity, then per tolerance and step the Richardson difference, the central
// one (c) and the sixth-order one over h, 2h and 3h (6th):
// (45 (x(p+h) - x(p-h)) - 9 (x(p+2h) - x(p-2h)) + (x(p+3h) - x(p-3h))) / 60h.
std::vector<std::string> env_list(const char* name, const char* dflt) {
  const char* v = std::getenv(name);
  std::string s = v ? v : dflt;
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a <= s.size()) {
    std::size_t b = s.find(';', a);
    if (b == std::string::npos) b = s.size();
    if (b > a) out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}
TEST(SensitivityFdSlow, DISABLED_StepStudy) {
  const std::string id = env_list("P_CASE", "atmos_13p1")[0];
  const std::string path = runner::resolve_case_path(id);
  std::vector<runner::Override> base;
  for (const auto& kv : env_list("P_BASE", "")) {
    const auto e = kv.find('=');
    base.push_back({kv.substr(0, e), kv.substr(e + 1)});
  }
  const std::string pname = env_list("P_PARAM", "initial.altitude_ft")[0];
  const auto cols = env_list("P_COLS", "aileronDeflection_deg");
  std::vector<std::size_t> rowsk;
  for (const auto& r : env_list("P_ROWS", "51")) rowsk.push_back(std::stoul(r));
  const auto names = runner::column_names(runner::UnitSystem::si,
                                          runner::load_case(id).vehicle->extra_column_names());
  std::vector<std::size_t> ci;
  for (const auto& c : cols) {
    std::size_t k = 0;
    while (k < names.size() && names[k] != c) ++k;
    ASSERT_LT(k, names.size()) << c;
    ci.push_back(k);
  }
  for (const auto& rt : env_list("P_SRTOLS", "1e-12")) {
    const double rtol = std::stod(rt);
    const auto finish = [&](simulator::Scenario sc) { return testing::tight(std::move(sc), rtol); };
    const Problem problem =
        make_problem(path, base, {pname}, finish, std::stod(env_list("P_REL", "1e-5")[0]));
    std::vector<std::vector<double>> d_rows;
    run(problem, [&](std::span<const double>, std::span<const double> d) {
      d_rows.emplace_back(d.begin(), d.end());
    });
    std::printf("SENS rtol %s:", rt.c_str());
    for (std::size_t c : ci)
      for (std::size_t k : rowsk) std::printf(" %.10e", d_rows[k][c]);
    std::printf("\n");
  }
  for (const auto& rt : env_list("P_RTOLS", "1e-12")) {
    for (const auto& dt : env_list("P_DTS", "0")) {
      for (const auto& hs : env_list("P_STEPS", "0.3")) {
        const double h = std::stod(hs);
        const testing::FdRuns fd = testing::fd_runs(
            path, base, {pname, h}, testing::reference_finish(std::stod(rt), std::stod(dt)), 1.0);
        std::printf("FD rtol %s dt %s h %s:", rt.c_str(), dt.c_str(), hs.c_str());
        for (std::size_t c : ci)
          for (std::size_t k : rowsk) {
            const double d1 = (fd.plus[k][c] - fd.minus[k][c]) / (2.0 * h);
            const double d2 = (fd.plus2[k][c] - fd.minus2[k][c]) / (4.0 * h);
            const double d3 = (fd.plus3[k][c] - fd.minus3[k][c]) / (6.0 * h);
            std::printf(" %.10e(c%.3e,6th %.10e)", (4.0 * d1 - d2) / 3.0, d1,
                        1.5 * d1 - 0.6 * d2 + 0.1 * d3);
          }
        std::printf("\n");
      }
    }
  }
}

TEST(SensitivityFdSlow, Case01) {
  expect_matches_finite_differences({"atmos_01",
                                     {{"initial.altitude_ft", 300.0},
                                      {"initial.velocity_ned_ft_s[0]", 1.0},
                                      {"initial.euler_deg[1]", 0.1},
                                      {"initial.body_rate_deg_s[0]", 0.1}},
                                     {}});
}

TEST(SensitivityFdSlow, Case09) {
  expect_matches_finite_differences({"atmos_09",
                                     {{"initial.altitude_ft", 10.0},
                                      {"initial.velocity_ned_ft_s[1]", 1.0},
                                      {"initial.velocity_ned_ft_s[2]", 1.0},
                                      {"cannonball_aero:CD", 1e-3}},
                                     {}});
}

// Case 13.1 as bundled saturates the elevator (-25 deg) and the throttle (0 and 100 %) for a few
// tenths of a second after its 100 ft step, which the sensitivities miss (docs/sensitivity.md,
// "What is not differentiated"); with a 0.5 ft step nothing saturates. The trim converges to
// 1e-12 instead of 1e-10: the initial state and the trim feed-forwards reach the sensitivities
// through differences of trims. The sensitivity run at rtol 1e-13. The difference runs take
// fixed steps of 1e-3 s (fd_check.hpp, fixed_step): with CVODE's adaptive steps the command
// time's differences at t < 5 s, exactly zero in truth, were noise, because CVODE's steps
// depend on the distance to the event; on a fixed grid those rows are bitwise the same in every
// run, so the command time takes a small step (5 ms) and the sixth-order differences, which the
// row 0.1 s after the event needs (docs/sensitivity.md, Checks). Fails today in the command
// time's lateral columns at that row (3.3 times the allowance), where the differences do not
// settle with the step or the grid (docs, Checks). The centre of gravity, which failed at 43.9
// while the position state was Earth-centred (the altitude the autopilot reads then carried
// the position's rounding, 1e-9 m, which the altitude-hold loop turned into +-2e-4 N m in the
// pitching moment), passes at 0.18 since it is measured from the initial point
// (docs/position-state.md).
FdCheck check_13p1() {
  return {"atmos_13p1",
          {{"initial.altitude_ft", 0.3},
           {"event.altitude_step.altitude_command_ft", 0.3},
           {"event.altitude_step.time_s", 0.005, 6},
           {"F16_inertia:vrsPositionOfCM", 0.3}},
          {{"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}},
          1e-13,
          1e-6,
          1.0,
          1e-3};
}

// Case 17, the sensitivity run at rtol 1e-13, the difference runs at fixed steps of 1e-3 s
// (with CVODE at 1e-13 three columns by the launch's east speed failed by 2e-6 to 3e-6 of the
// column, on the runs' noise: docs/sensitivity.md). The rows where a column has no derivative
// (t = 79.5 s, the standard atmosphere's top layer at 86 km; the kinks of the aero tables) are
// judged by one-sided differences (fd_check.hpp). The first row takes a step 100 times smaller:
// the launch speed is 0.1 ft/s, and the airspeed, angle of attack and aero force are far from
// linear over 0.02 ft/s of it, while no integration error limits that row's step. The stage-1
// thrust, a DAVE-ML constant (1.7e7 N), moves the burnout time through the fuel flow; the
// stage-1 fuel capacity, a variable the inertia model calculates (180 000 kg), moves it through
// the burnout's threshold and, after it, holds the fuel used on the fuel fraction's kink.
FdCheck check_17() {
  return {"atmos_17",
          {{"vehicle.coast_time_s", 0.3},
           {"initial.euler_deg[1]", 0.005},
           {"initial.velocity_ned_ft_s[1]", 0.02},
           {"twostage_prop:stg1maxThrust", 1700.0},
           {"twostage_inertia:stg1maxFuel", 18.0}},
          {},
          1e-13,
          1e-6,
          0.01,
          1e-3};
}

TEST(SensitivityFdSlow, Case13p1) {
  expect_matches_finite_differences(check_13p1());
}

TEST(SensitivityFdSlow, Case17) {
  expect_matches_finite_differences(check_17());
}

// The fixed-step reference's own error (disabled: run it with --gtest_also_run_disabled_tests
// --gtest_filter='*ReferenceStep' and P_CASE=atmos_13p1 or atmos_17): the central differences
// of the check's runs at its step and at twice it, per parameter the largest difference over
// columns and rows as a fraction of the check's allowance (rows at a moving event left out, as
// in the check).
TEST(SensitivityFdSlow, DISABLED_ReferenceStep) {
  const FdCheck check =
      env_list("P_CASE", "atmos_13p1")[0] == "atmos_17" ? check_17() : check_13p1();
  const std::string path = runner::resolve_case_path(check.case_id);
  std::vector<std::string> names_p;
  for (const auto& p : check.params) names_p.push_back(p.name);
  const auto finish = [&](simulator::Scenario sc) {
    return testing::tight(std::move(sc), check.rtol);
  };
  const testing::SensitivityRuns s =
      testing::sensitivity_runs(make_problem(path, check.base, names_p, finish));
  for (std::size_t j = 0; j < check.params.size(); ++j) {
    const testing::FdParam& p = check.params[j];
    const auto runs_at = [&](double dt) {
      return testing::fd_runs(path, check.base, p, testing::reference_finish(check.rtol, dt),
                              check.first_row_step_ratio);
    };
    const testing::FdRuns a = runs_at(check.reference_step_s),
                          b = runs_at(2.0 * check.reference_step_s);
    const testing::Differences fa{a, p.step, check.first_row_step_ratio, p.order};
    const testing::Differences fb{b, p.step, check.first_row_step_ratio, p.order};
    double worst = 0.0;
    std::size_t worst_c = 0, worst_k = 0;
    for (std::size_t c = 0; c < s.columns(); ++c) {
      const testing::ColumnError e = testing::column_error(s, fa, j, c, check.tolerance);
      for (std::size_t k = 0; k < s.rows.size(); ++k) {
        if (testing::near_moving_event(s, j, (fa.reach() + 0.5) * p.step, s.rows[k][0])) continue;
        const double r = std::abs(fa.central(k, c) - fb.central(k, c)) / e.allowed;
        if (r > worst) {
          worst = r;
          worst_c = c;
          worst_k = k;
        }
      }
    }
    std::printf(
        "%s: d(*)/d(%s): dt %g against %g: the largest difference is %.3g of the allowance, in %s "
        "at t = %g\n",
        check.case_id.c_str(), p.name.c_str(), check.reference_step_s, 2.0 * check.reference_step_s,
        worst, s.names[worst_c].c_str(), s.rows[worst_k][0]);
  }
}

}  // namespace
}  // namespace gnomon::sensitivity
