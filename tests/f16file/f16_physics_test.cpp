// The F-16 of vehicles/f16*.vehicle against what its data and NASA's participants say, not
// against our own output: F16_inertia's mass properties at 25 % MAC, the MRC -> CM moment
// transfer, the open-loop control law, the autopilot's sign, the cross-track rate, exact AD
// derivatives, an allocation-free right-hand side, and the level trim of cases 11, 12, 15 and
// 16 (pitch against sim_04 and sim_05, the thrust and KEAS of CASES.md, an exact Jacobian, an
// impossible trim). These were the compiled F-16's own tests (models/vehicles/tests/
// f16_vehicle_test.cpp, models/trim/tests/level_flight_test.cpp) before issue 16 removed it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/trim/level_flight.hpp"
#include "models/vehicles/composed_vehicle.hpp"
#include "scenario/scenario_builder.hpp"
// GCC 12 pairs gtest's inlined `new TestClass` with the replacement operator delete's free()
// here and calls it mismatched; the replacement operator new is malloc, so it is not.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include "tests/support/count_allocations.hpp"
#pragma GCC diagnostic pop

namespace gnomon::runner {
namespace {

simulator::Scenario scenario(const std::string& id, const std::vector<Override>& more = {}) {
  return build_scenario(parse_case(id, more));
}

const models::ComposedVehicle& composed(const simulator::Scenario& sc) {
  const auto* v = dynamic_cast<const models::ComposedVehicle*>(sc.vehicle.get());
  if (!v) throw std::runtime_error(sc.id + ": not a vehicle file");
  return *v;
}

std::size_t parameter(const simulator::Scenario& sc, const std::string& name) {
  const auto slot = sc.vehicle->parameter_index(name);
  if (!slot) throw std::runtime_error(sc.id + ": no parameter " + name);
  return *slot;
}

// The snapshot at the scenario's initial (trimmed) state; `run` must outlive it.
eom::Snapshot<double> snapshot(const simulator::Scenario& sc, const models::Vehicle& vehicle,
                               const models::VehicleRunState& run,
                               const eom::InitialCondition& ic) {
  const std::vector<double> y = eom::initial_state(ic, vehicle, sc.environment);
  std::vector<double> yd(y.size());
  eom::Snapshot<double> s;
  eom::derivatives<double>(sc.environment, vehicle, run, 0.0, y, yd, s);
  return s;
}

// The vehicle file's [columns] at a flight condition, by name.
double column(const models::Vehicle& vehicle, const models::FlightCondition<double>& fc,
              const std::string& name) {
  const std::vector<std::string> names = vehicle.extra_column_names();
  std::vector<double> values(names.size());
  vehicle.extra_columns(fc, values);
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::runtime_error("no column " + name);
  return values[static_cast<std::size_t>(it - names.begin())];
}

TEST(F16Physics, MassPropertiesAtQuarterChord) {
  const simulator::Scenario sc = scenario("atmos_11");
  const auto m = composed(sc).mass_properties(sc.vehicle->initial_vehicle_states());
  EXPECT_NEAR(m.mass_kg / units::slug, 637.1595, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(0, 0) / units::slug_ft2, 9496.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(1, 1) / units::slug_ft2, 55814.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(2, 2) / units::slug_ft2, 63100.0, 1e-9);
  // I_zx = +982 slug ft^2 is the integral of x z dm; the tensor carries it negated.
  EXPECT_NEAR(m.inertia_kg_m2(0, 2) / units::slug_ft2, -982.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(2, 0) / units::slug_ft2, -982.0, 1e-9);
  // The CM at 25 % MAC sits 1.132 ft ahead of the 35 % MRC (MAC 11.32 ft).
  EXPECT_NEAR(m.cm_wrt_mrc_m.x() / units::ft, 1.132, 1e-12);
  EXPECT_EQ(m.cm_wrt_mrc_m.y(), 0.0);
  EXPECT_EQ(m.cm_wrt_mrc_m.z(), 0.0);
}

// With the CM at the MRC (35 % MAC) the pitching moment is the MRC moment, which sim_02 reports
// at trim as +23 120 ft lbf; at 25 % it is M_mrc + 1.132 ft * F_z, i.e. about zero at trim.
TEST(F16Physics, MomentTransferFromMrcToCm) {
  const simulator::Scenario s25 = scenario("atmos_11");
  const simulator::Scenario s35 =
      scenario("atmos_11", {{"vehicle.inertia_override", "vrsPositionOfCM 35"}});
  // Both at case 11's trim at 25 % MAC.
  const models::VehicleRunState run25 = s25.vehicle->make_run_state(s25.vehicle_parameters);
  const models::VehicleRunState run35 = s35.vehicle->make_run_state(s25.vehicle_parameters);
  const auto a = snapshot(s25, *s25.vehicle, run25, s25.initial);
  const auto b = snapshot(s25, *s35.vehicle, run35, s25.initial);
  const double fz = a.loads.aero_force_N.z();
  EXPECT_NEAR(fz, b.loads.aero_force_N.z(), 1e-9 * std::abs(fz));
  EXPECT_NEAR(fz / units::lbf, -20401.3, 1.0);
  EXPECT_NEAR(b.loads.aero_moment_Nm.y() / units::ft_lbf, 23120.0, 30.0);
  EXPECT_NEAR(a.loads.aero_moment_Nm.y(), b.loads.aero_moment_Nm.y() + 1.132 * units::ft * fz,
              1e-6);
  EXPECT_NEAR(a.loads.aero_moment_Nm.y() / units::ft_lbf, 0.0, 0.01);
}

// SAS and autopilot off: F16_control's open loop, el = -25 longStkTrim and PWR = 100
// throttleTrim, no aileron or rudder.
TEST(F16Physics, OpenLoopControlsAreTheTrimFeedForwards) {
  const simulator::Scenario sc = scenario("atmos_11");
  std::vector<double> p = sc.vehicle_parameters;
  p[parameter(sc, "long_stick_trim")] = 0.12;
  p[parameter(sc, "throttle_trim")] = 0.3;
  const models::VehicleRunState run = sc.vehicle->make_run_state(p);
  const auto s = snapshot(sc, *sc.vehicle, run, sc.initial);
  EXPECT_NEAR(column(*sc.vehicle, s.condition, "elevatorDeflection_deg"), -25.0 * 0.12, 1e-12);
  EXPECT_NEAR(column(*sc.vehicle, s.condition, "throttle_pct"), 30.0, 1e-12);
  EXPECT_EQ(column(*sc.vehicle, s.condition, "aileronDeflection_deg"), 0.0);
  EXPECT_EQ(column(*sc.vehicle, s.condition, "rudderDeflection_deg"), 0.0);
}

// Below the commanded altitude the autopilot pitches up: more trailing-edge-up elevator. An
// event changes the run's parameter, never the vehicle.
TEST(F16Physics, AutopilotAltitudeErrorPitchesUp) {
  const simulator::Scenario sc = scenario("atmos_13p1");
  std::vector<double> p = sc.vehicle_parameters;
  const models::VehicleRunState at = sc.vehicle->make_run_state(p);
  const double el_at = column(*sc.vehicle, snapshot(sc, *sc.vehicle, at, sc.initial).condition,
                              "elevatorDeflection_deg");
  p[parameter(sc, "altitude_command")] += 100 * units::ft;
  const models::VehicleRunState below = sc.vehicle->make_run_state(p);
  const double el_below =
      column(*sc.vehicle, snapshot(sc, *sc.vehicle, below, sc.initial).condition,
             "elevatorDeflection_deg");
  EXPECT_LT(el_below, el_at - 0.1);
}

// The cross-track distance grows at V_E cos chi - V_N sin chi for the course chi: flying east
// of a north course is moving right of it.
TEST(F16Physics, CrossTrackRate) {
  const simulator::Scenario sc = scenario("atmos_13p4");
  std::vector<double> p = sc.vehicle_parameters;
  p[parameter(sc, "base_course_command")] = 0.0;
  const models::VehicleRunState run = sc.vehicle->make_run_state(p);
  eom::InitialCondition ic = sc.initial;
  ic.velocity_ned_m_s = Eigen::Vector3d(100.0, 30.0, 0.0);
  const std::vector<double> y = eom::initial_state(ic, *sc.vehicle, sc.environment);
  std::vector<double> yd(y.size());
  eom::Snapshot<double> s;
  eom::derivatives<double>(sc.environment, *sc.vehicle, run, 0.0, y, yd, s);
  const auto names = sc.vehicle->vehicle_state_names();
  const auto it = std::find(names.begin(), names.end(), "cross_track_m");
  ASSERT_NE(it, names.end());
  EXPECT_NEAR(yd[eom::kRigidBodyStates + static_cast<std::size_t>(it - names.begin())], 30.0, 1e-9);
}

// The AD right-hand side (autopilot engaged, the cross-track state integrating) is the
// derivative of the double one.
TEST(F16Physics, AdJacobianMatchesFiniteDifferences) {
  const simulator::Scenario sc = scenario("atmos_13p4");
  std::vector<double> p = sc.vehicle_parameters;
  p[parameter(sc, "altitude_command")] += 87 * units::ft;
  const models::VehicleRunState run = sc.vehicle->make_run_state(p);
  eom::InitialCondition ic = sc.initial;
  ic.body_rate_rad_s = Eigen::Vector3d(0.01, -0.02, 0.005);
  // Away from beta = 0, where F16_aero's |beta| tables have a kink.
  ic.euler_rad[0] = 46.0 * units::deg;
  std::vector<double> y = eom::initial_state(ic, *sc.vehicle, sc.environment);
  const auto names = sc.vehicle->vehicle_state_names();
  const auto track = std::find(names.begin(), names.end(), "cross_track_m");
  ASSERT_NE(track, names.end());
  const std::size_t j_track =
      eom::kRigidBodyStates + static_cast<std::size_t>(track - names.begin());
  y[j_track] = 30.0;
  const std::size_t n = y.size();
  std::vector<AD> ya(n), yda(n);
  for (std::size_t i = 0; i < n; ++i) {
    ya[i] = AD(y[i], static_cast<int>(n), static_cast<int>(i));  // AutoDiffScalar counts in int
  }
  eom::Snapshot<AD> sa;
  eom::derivatives<AD>(sc.environment, *sc.vehicle, run, 1.0, ya, yda, sa);
  auto f = [&](const std::vector<double>& x) {
    std::vector<double> d(n);
    eom::Snapshot<double> s;
    eom::derivatives<double>(sc.environment, *sc.vehicle, run, 1.0, x, d, s);
    return d;
  };
  const std::vector<double> f0 = f(y);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(yda[i].value(), f0[i], 1e-12 * (1 + std::abs(f0[i])));
  // Columns: velocity, attitude, rates and the cross-track state.
  for (std::size_t j :
       {std::size_t{3}, std::size_t{5}, std::size_t{7}, std::size_t{9}, std::size_t{11}, j_track}) {
    const double h = j < 6 ? 1e-4 : (j == j_track ? 1e-3 : 1e-7);
    std::vector<double> yp = y, ym = y;
    yp[j] += h;
    ym[j] -= h;
    const auto fp = f(yp), fm = f(ym);
    for (std::size_t i = 3; i < n; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      const double ad = yda[i].derivatives()[static_cast<Eigen::Index>(j)];
      EXPECT_NEAR(ad, fd, 1e-5 * (1.0 + std::abs(fd))) << "d f" << i << " / d y" << j;
    }
  }
}

TEST(F16Physics, DoubleRightHandSideAllocatesNothing) {
  const simulator::Scenario sc = scenario("atmos_15");
  const std::vector<double> y = eom::initial_state(sc.initial, *sc.vehicle, sc.environment);
  std::vector<double> yd(y.size());
  const models::VehicleRunState run = sc.vehicle->make_run_state(sc.vehicle_parameters);
  eom::Snapshot<double> s;
  eom::derivatives<double>(sc.environment, *sc.vehicle, run, 0.0, y, yd, s);  // warm up
  const long before = gnomon::test::allocations();
  for (int k = 0; k < 10; ++k) {
    eom::derivatives<double>(sc.environment, *sc.vehicle, run, 0.1 * k, y, yd, s);
  }
  EXPECT_EQ(gnomon::test::allocations() - before, 0);
}

struct TrimCase {
  const char* id;
  double sim04_deg, sim05_deg;  // the participants' t = 0 pitch (CASES.md)
};

class LevelTrim : public ::testing::TestWithParam<TrimCase> {};

// Within 0.001 deg of the interval sim_04 and sim_05 span, with a residual below 1e-10 SI.
TEST_P(LevelTrim, PitchMatchesParticipantsAndResidualVanishes) {
  const TrimCase& tc = GetParam();
  const simulator::Scenario sc = scenario(tc.id);
  ASSERT_TRUE(sc.trim);
  const trim::LevelFlightTrim& t = *sc.trim;
  EXPECT_LT(t.residual.cwiseAbs().maxCoeff(), 1e-10);
  const double theta = t.pitch_rad / units::deg;
  EXPECT_GE(theta, std::min(tc.sim04_deg, tc.sim05_deg) - 0.001) << tc.id;
  EXPECT_LE(theta, std::max(tc.sim04_deg, tc.sim05_deg) + 0.001) << tc.id;
  // Level flight with beta = phi = 0: alpha equals pitch.
  EXPECT_NEAR(t.alpha_rad, t.pitch_rad, 1e-12);
  EXPECT_LT(t.iterations, 10);
}

INSTANTIATE_TEST_SUITE_P(Nasa, LevelTrim,
                         ::testing::Values(TrimCase{"atmos_11", 2.638726, 2.638926},
                                           TrimCase{"atmos_12", -0.741575, -0.741576},
                                           TrimCase{"atmos_15", 2.687099, 2.687221},
                                           TrimCase{"atmos_16", 2.665293, 2.665397}),
                         [](const auto& param_info) { return std::string(param_info.param.id); });

// Case 11: the thrust the participants' specific force implies (CASES.md: 2360.7 lbf) and the
// equivalent airspeed of the initial point (287.98 KEAS).
TEST(LevelTrim, Case11ThrustAndKeas) {
  const simulator::Scenario sc = scenario("atmos_11");
  EXPECT_NEAR(sc.trim->thrust_N / units::lbf, 2360.7, 1.0);
  EXPECT_NEAR(sc.trim->equivalent_airspeed_m_s / units::knot, 287.98, 0.01);
  EXPECT_NEAR(sc.trim->controls.at(1), 0.1387, 0.0005);
}

// Case 12 needs afterburner; with F16_prop's Mach clamp at 1.0 that is about 91 % PWR.
TEST(LevelTrim, Case12NeedsAfterburnerWithClampedMach) {
  const simulator::Scenario sc = scenario("atmos_12");
  EXPECT_NEAR(sc.trim->thrust_N / units::lbf, 12158.9, 5.0);
  EXPECT_GT(100.0 * sc.trim->controls.at(1), 88.0);
  EXPECT_LT(100.0 * sc.trim->controls.at(1), 94.0);
}

// The Jacobian the Newton iteration uses is the exact derivative: compare with central
// differences of the residual, away from the trim.
TEST(LevelTrim, JacobianMatchesFiniteDifferences) {
  const simulator::Scenario sc = scenario("atmos_11");
  const Eigen::Vector3d x(2.5 * units::deg, 0.12, 0.15);
  auto at = [&](const Eigen::Vector3d& p) {
    return trim::evaluate_level_trim(sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial,
                                     p);
  };
  const trim::TrimEvaluation e = at(x);
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Eigen::Vector3d fd = (at(xp).residual - at(xm).residual) / (2.0 * h);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(e.jacobian(i, j), fd[i], 1e-6 * std::max(1.0, std::abs(fd[i])))
          << "d residual " << i << " / d unknown " << j;
    }
  }
}

// 60 ft/s at sea level cannot be trimmed: the one-line error names the unknown that saturated.
TEST(LevelTrim, ImpossibleTrimNamesTheSaturatedUnknown) {
  try {
    scenario(std::string(GNOMON_F16_TEST_DIR) + "/data/no_trim_60fps.case");
    FAIL() << "expected a trim error";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("saturated"), std::string::npos) << m;
    const bool names_one = m.find("throttle_trim") != std::string::npos ||
                           m.find("long_stick_trim") != std::string::npos ||
                           m.find("pitch") != std::string::npos;
    EXPECT_TRUE(names_one) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace gnomon::runner
