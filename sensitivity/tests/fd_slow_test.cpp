// Every sensitivity column of cases 1, 9, 13.1 and 17 against Richardson-extrapolated central
// differences of whole runs (fd_check.hpp), to 1e-6 relative. The steps are per parameter, in
// its unit: large enough that the runs' error (rtol = atol = 1e-12 times the state's size)
// divided by the step stays far below 1e-6 of the derivative, small enough that the O(h^4)
// error of the extrapolation does too.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "scenario/scenario_builder.hpp"
#include "sensitivity/tests/fd_check.hpp"

namespace gnomon::sensitivity {
namespace {

using testing::expect_matches_finite_differences;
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
    const Problem problem = make_problem(path, base, {pname}, finish);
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
    for (const auto& hs : env_list("P_STEPS", "0.3")) {
      const double h = std::stod(hs);
      const testing::FdRuns fd = testing::fd_runs(path, base, {pname, h}, std::stod(rt), 1.0);
      std::printf("FD rtol %s h %s:", rt.c_str(), hs.c_str());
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
// tenths of a second after its 100 ft step. The right-hand side has kinks there that the
// integrator steps over without locating them, so whole runs a step apart differ by more than
// their tolerance and their differences do not converge to 1e-6 (docs/sensitivity.md). With a
// 5 ft step nothing saturates. The trim converges to 1e-12 instead of 1e-10, because the
// initial state and the trim feed-forwards reach the check through differences of trims.
// Every run at rtol 1e-13: at 1e-12 the initial altitude's rudder and aileron columns missed by
// 2.7 times their allowance, the differences' noise (the sensitivities at 1e-12 ... 3e-14 agree
// to 7e-11 deg per ft there; the differences at 1e-13 come within 1e-10 of them).
// The steps: runs a step apart also differ by the integrator's error (the lateral columns by
// 1e-3 of their derivative at 0.1 ft), so they are as large as the response stays smooth
// (docs/sensitivity.md, "Steps against the runs' own noise"). Fails today at the row 0.1 s after
// the moved command step, where the differences converge on the sensitivity as O(h^4) but
// reach 1e-6 only at steps whose noise fails the rows before the event, and in a few small
// columns by the centre of gravity, where the differences scatter by as much as they miss
// (docs/sensitivity.md, with the step studies run by StepStudy above).
TEST(SensitivityFdSlow, Case13p1) {
  expect_matches_finite_differences(
      {"atmos_13p1",
       {{"initial.altitude_ft", 0.3},
        {"event.altitude_step.altitude_command_ft", 0.3},
        {"event.altitude_step.time_s", 0.02},
        {"F16_inertia:vrsPositionOfCM", 0.3}},
       {{"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}},
       1e-13});
}

// Case 17 at rtol 1e-13: over 200 s the runs' own error at 1e-12 divided by the steps that keep
// stage 2's burnout away from the rows is above 1e-6. The rows where a column has no derivative
// (t = 79.5 s, the standard atmosphere's top layer at 86 km; the kinks of the aero tables at
// t = 39.6 and 61.5 s) are judged by one-sided differences (fd_check.hpp). The first row takes a
// step 100 times smaller: the launch speed is 0.1 ft/s, and the airspeed, angle of attack and
// aero force are far from linear over 0.02 ft/s of it, while no integration error limits that
// row's step. Fails today in three columns by the launch's east speed, by 2e-6 to 3e-6 of the
// column, where the differences scatter among themselves by as much and the sensitivities at
// rtol 1e-12 ... 3e-14 agree to 1e-8 (docs/sensitivity.md).
TEST(SensitivityFdSlow, Case17) {
  expect_matches_finite_differences({"atmos_17",
                                     {{"vehicle.coast_time_s", 0.3},
                                      {"initial.euler_deg[1]", 0.005},
                                      {"initial.velocity_ned_ft_s[1]", 0.02}},
                                     {},
                                     1e-13,
                                     1e-6,
                                     0.01});
}

}  // namespace
}  // namespace gnomon::sensitivity
