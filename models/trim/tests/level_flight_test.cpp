// Level-flight trim of the F-16 at the initial points of NASA cases 11, 12, 15 and 16, against
// the participants whose initial pitch agrees (sim_04 and sim_05, CASES.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/units.hpp"
#include "models/trim/level_flight.hpp"

namespace gnomon::trim {
namespace {

models::F16Config config(const char* control = "F16_control.dml") {
  const std::string d = GNOMON_MODEL_DIR;
  models::F16Config c;
  c.aero_path = d + "/F16_aero.dml";
  c.prop_path = d + "/F16_prop.dml";
  c.inertia_path = d + "/F16_inertia.dml";
  c.control_path = d + "/" + control;
  return c;
}

eom::InitialCondition point(double lat_deg, double lon_deg, double alt_ft, double vn_ft_s,
                            double ve_ft_s, double yaw_deg) {
  eom::InitialCondition ic;
  ic.latitude_rad = lat_deg * units::deg;
  ic.longitude_rad = lon_deg * units::deg;
  ic.altitude_m = alt_ft * units::ft;
  ic.velocity_ned_m_s = Eigen::Vector3d(vn_ft_s, ve_ft_s, 0.0) * units::ft;
  ic.euler_rad = Eigen::Vector3d(yaw_deg * units::deg, 0.0, 0.0);
  ic.body_rate_frame = eom::InitialCondition::RateFrame::ned;
  return ic;
}

struct TrimCase {
  const char* name;
  const char* control;
  eom::InitialCondition ic;
  double sim04_deg, sim05_deg;  // the participants' t = 0 pitch (CASES.md)
};

std::vector<TrimCase> cases() {
  return {
      {"case11", "F16_control.dml", point(36.01916667, -75.67444444, 10013, 400, 400, 45), 2.638726,
       2.638926},
      {"case12", "F16_control.dml",
       point(36.01916667, -75.67444444, 30013, 1414.2136, 1414.2136, 45), -0.741575, -0.741576},
      {"case15", "F16_gnc.dml", point(89.95, -45, 10000, 0, 563.643, 90), 2.687099, 2.687221},
      {"case16", "F16_gnc.dml", point(0, -179.95, 10000, 563.643, 0, 0), 2.665293, 2.665397},
  };
}

class LevelTrim : public ::testing::TestWithParam<TrimCase> {};

// Within 0.001 deg of the interval sim_04 and sim_05 span, with a residual below 1e-10 SI.
TEST_P(LevelTrim, PitchMatchesParticipantsAndResidualVanishes) {
  const TrimCase& tc = GetParam();
  models::F16 f16(config(tc.control));
  const LevelFlightTrim t =
      trim_level_flight(eom::Environment{}, f16, f16.initial_parameters(), tc.ic);
  EXPECT_LT(t.residual.cwiseAbs().maxCoeff(), 1e-10);
  const double theta = t.pitch_rad / units::deg;
  const double lo = std::min(tc.sim04_deg, tc.sim05_deg) - 0.001;
  const double hi = std::max(tc.sim04_deg, tc.sim05_deg) + 0.001;
  EXPECT_GE(theta, lo) << tc.name;
  EXPECT_LE(theta, hi) << tc.name;
  // Level flight with beta = phi = 0: alpha equals pitch.
  EXPECT_NEAR(t.alpha_rad, t.pitch_rad, 1e-12);
  EXPECT_NEAR(t.elevator_deg, -25.0 * t.long_stick, 1e-12);
  EXPECT_NEAR(t.power_lever_pct, 100.0 * t.throttle, 1e-12);
  EXPECT_EQ(t.aileron_deg, 0.0);
  EXPECT_LT(t.iterations, 10);
}

INSTANTIATE_TEST_SUITE_P(Nasa, LevelTrim, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// Case 11: the thrust the participants' specific force implies (CASES.md: 2360.7 lbf) and the
// equivalent airspeed of the initial point (287.98 KEAS).
TEST(LevelTrim, Case11ThrustAndKeas) {
  models::F16 f16(config());
  const LevelFlightTrim t =
      trim_level_flight(eom::Environment{}, f16, f16.initial_parameters(), cases()[0].ic);
  EXPECT_NEAR(t.thrust_N / units::lbf, 2360.7, 1.0);
  EXPECT_NEAR(t.equivalent_airspeed_m_s / units::knot, 287.98, 0.01);
  EXPECT_NEAR(t.throttle, 0.1387, 0.0005);
}

// Case 12 needs afterburner; with F16_prop's Mach clamp at 1.0 that is about 91 % PWR.
TEST(LevelTrim, Case12NeedsAfterburnerWithClampedMach) {
  models::F16 f16(config());
  const LevelFlightTrim t =
      trim_level_flight(eom::Environment{}, f16, f16.initial_parameters(), cases()[1].ic);
  EXPECT_NEAR(t.thrust_N / units::lbf, 12158.9, 5.0);
  EXPECT_GT(t.power_lever_pct, 88.0);
  EXPECT_LT(t.power_lever_pct, 94.0);
}

// The Jacobian the Newton iteration uses is the exact derivative: compare with central
// differences of the residual.
TEST(LevelTrim, JacobianMatchesFiniteDifferences) {
  models::F16 f16(config());
  const auto ic = cases()[0].ic;
  const Eigen::Vector3d x(2.5 * units::deg, 0.12, 0.15);
  const TrimEvaluation e =
      evaluate_trim(eom::Environment{}, f16, f16.initial_parameters(), ic, x[0], x[1], x[2]);
  const Eigen::Vector3d h(1e-6, 1e-6, 1e-6);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d xp = x, xm = x;
    xp[j] += h[j];
    xm[j] -= h[j];
    const auto ep =
        evaluate_trim(eom::Environment{}, f16, f16.initial_parameters(), ic, xp[0], xp[1], xp[2]);
    const auto em =
        evaluate_trim(eom::Environment{}, f16, f16.initial_parameters(), ic, xm[0], xm[1], xm[2]);
    const Eigen::Vector3d fd = (ep.residual - em.residual) / (2.0 * h[j]);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(e.jacobian(i, j), fd[i], 1e-6 * std::max(1.0, std::abs(fd[i])))
          << "d residual " << i << " / d " << unknown_name(j);
    }
  }
}

// 60 ft/s at sea level cannot be trimmed: the error names the unknown that saturated.
TEST(LevelTrim, ImpossibleTrimNamesTheSaturatedUnknown) {
  models::F16 f16(config());
  const auto ic = point(36.01916667, -75.67444444, 0, 60 / std::sqrt(2.0), 60 / std::sqrt(2.0), 45);
  try {
    trim_level_flight(eom::Environment{}, f16, f16.initial_parameters(), ic);
    FAIL() << "expected TrimError";
  } catch (const TrimError& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_NE(m.find("saturated"), std::string::npos) << m;
    const bool names_one = m.find("throttle") != std::string::npos ||
                           m.find("stick") != std::string::npos ||
                           m.find("angle of attack") != std::string::npos;
    EXPECT_TRUE(names_one) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace gnomon::trim
