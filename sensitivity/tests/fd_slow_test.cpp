// Every sensitivity column of cases 1, 9, 13.1 and 17 against Richardson-extrapolated central
// differences of whole runs (fd_check.hpp), to 1e-6 relative. The steps are per parameter, in
// its unit: large enough that the runs' error (rtol = atol = 1e-12 times the state's size)
// divided by the step stays far below 1e-6 of the derivative, small enough that the O(h^4)
// error of the extrapolation does too.
#include <gtest/gtest.h>

#include "sensitivity/tests/fd_check.hpp"

namespace gnomon::sensitivity {
namespace {

using testing::expect_matches_finite_differences;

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
// The steps: runs a step apart also differ by the integrator's error (the lateral columns by
// 1e-3 of their derivative at 0.1 ft), so they are as large as the response stays smooth
// (docs/sensitivity.md, "Steps against the runs' own noise"). Fails today at the row 0.1 s after
// the moved command step, and in a few small columns by the centre of gravity and the initial
// altitude, where the differences scatter by as much as they miss (docs/sensitivity.md).
TEST(SensitivityFdSlow, Case13p1) {
  expect_matches_finite_differences(
      {"atmos_13p1",
       {{"initial.altitude_ft", 0.3},
        {"event.altitude_step.altitude_command_ft", 0.3},
        {"event.altitude_step.time_s", 0.02},
        {"F16_inertia:vrsPositionOfCM", 0.3}},
       {{"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}}});
}

// Case 17 at rtol 1e-13: over 200 s the runs' own error at 1e-12 divided by the steps that keep
// stage 2's burnout away from the rows is above 1e-6. The rows where a column has no derivative
// (t = 79.5 s, the standard atmosphere's top layer at 86 km; the kinks of the aero tables at
// t = 39.6 and 61.5 s) are judged by one-sided differences (fd_check.hpp). The first row takes a
// step 100 times smaller: the launch speed is 0.1 ft/s, and the airspeed, angle of attack and
// aero force are far from linear over 0.02 ft/s of it, while no integration error limits that
// row's step. Fails today in three columns by the launch's east speed, by 2e-6 to 3e-6 of the
// column, where the differences scatter among themselves by as much (docs/sensitivity.md).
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
