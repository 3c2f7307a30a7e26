// The F-16 vehicle: mass properties at 25 % MAC, the MRC -> CM moment transfer, the control law
// in and out of the loop, the propulsion clamp, exact AD derivatives and an allocation-free
// double right-hand side.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include "core/units.hpp"
#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/trim/level_flight.hpp"
#include "models/vehicles/f16.hpp"
#include "tests/support/count_allocations.hpp"

namespace gnomon::models {
namespace {

F16Config config(const char* control = "F16_control.dml") {
  const std::string d = GNOMON_MODEL_DIR;
  F16Config c;
  c.aero_path = d + "/F16_aero.dml";
  c.prop_path = d + "/F16_prop.dml";
  c.inertia_path = d + "/F16_inertia.dml";
  c.control_path = d + "/" + control;
  return c;
}

// Case 11's initial point.
eom::InitialCondition case11(double pitch_deg = 2.6389) {
  eom::InitialCondition ic;
  ic.latitude_rad = 36.01916667 * units::deg;
  ic.longitude_rad = -75.67444444 * units::deg;
  ic.altitude_m = 10013 * units::ft;
  ic.velocity_ned_m_s = Eigen::Vector3d(400, 400, 0) * units::ft;
  ic.euler_rad = Eigen::Vector3d(45 * units::deg, pitch_deg * units::deg, 0.0);
  ic.body_rate_frame = eom::InitialCondition::RateFrame::ned;
  return ic;
}

// The snapshot's flight condition points at `run`, which must outlive it.
eom::Snapshot<double> snapshot(const F16& f16, const VehicleRunState& run,
                               const eom::InitialCondition& ic) {
  const std::vector<double> y = eom::initial_state(ic, f16);
  std::vector<double> yd(y.size());
  eom::Snapshot<double> s;
  eom::derivatives<double>(eom::Environment{}, f16, run, 0.0, y, yd, s);
  return s;
}

TEST(F16Vehicle, MassPropertiesAtQuarterChord) {
  const F16 f16(config());
  const auto& m = f16.mass_properties();
  EXPECT_NEAR(m.mass_kg / units::slug, 637.1595, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(0, 0) / units::slug_ft2, 9496.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(1, 1) / units::slug_ft2, 55814.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(2, 2) / units::slug_ft2, 63100.0, 1e-9);
  // I_zx = +982 slug ft^2 is the integral of x z dm; the tensor carries it negated.
  EXPECT_NEAR(m.inertia_kg_m2(0, 2) / units::slug_ft2, -982.0, 1e-9);
  EXPECT_NEAR(m.inertia_kg_m2(2, 0) / units::slug_ft2, -982.0, 1e-9);
  // The CM at 25 % MAC sits 1.132 ft ahead of the 35 % MRC.
  EXPECT_NEAR(m.cm_wrt_mrc_m.x() / units::ft, 1.132, 1e-12);
  EXPECT_EQ(m.cm_wrt_mrc_m.y(), 0.0);
  EXPECT_EQ(m.cm_wrt_mrc_m.z(), 0.0);
}

// With the CM at the MRC (35 % MAC) the pitching moment is the MRC moment, which sim_02 reports
// at trim as +23 120 ft lbf; at 25 % it is M_mrc + 1.132 ft * F_z, i.e. about zero at trim.
TEST(F16Vehicle, MomentTransferFromMrcToCm) {
  F16Config c25 = config(), c35 = config();
  c35.cg_percent_mac = 35.0;
  const F16 f25(c25), f35(c35);
  const auto ic = case11();
  std::vector<double> p25 = f25.initial_parameters(), p35 = f35.initial_parameters();
  const trim::LevelFlightTrim t = trim::trim_level_flight(eom::Environment{}, f25, p25, ic);
  f25.apply_trim(p25, t.long_stick, t.throttle, t.equivalent_airspeed_m_s, t.alpha_rad,
                 t.pitch_rad);
  f35.apply_trim(p35, t.long_stick, t.throttle, t.equivalent_airspeed_m_s, t.alpha_rad,
                 t.pitch_rad);
  eom::InitialCondition ict = ic;
  ict.euler_rad[1] = t.pitch_rad;
  const VehicleRunState run25 = f25.make_run_state(p25), run35 = f35.make_run_state(p35);
  const auto s25 = snapshot(f25, run25, ict), s35 = snapshot(f35, run35, ict);
  const double fz = s25.loads.aero_force_N.z();
  EXPECT_NEAR(fz, s35.loads.aero_force_N.z(), 1e-9 * std::abs(fz));
  EXPECT_NEAR(fz / units::lbf, -20401.3, 1.0);
  EXPECT_NEAR(s35.loads.aero_moment_Nm.y() / units::ft_lbf, 23120.0, 30.0);
  EXPECT_NEAR(s25.loads.aero_moment_Nm.y(), s35.loads.aero_moment_Nm.y() + 1.132 * units::ft * fz,
              1e-6);
  EXPECT_NEAR(s25.loads.aero_moment_Nm.y() / units::ft_lbf, 0.0, 0.01);
}

TEST(F16Vehicle, OpenLoopControlsAreTheTrimFeedForwards) {
  F16Config c = config();
  c.long_stick_trim = 0.12;
  c.throttle_trim = 0.3;
  const F16 f16(c);
  const VehicleRunState run = f16.make_run_state();
  const auto s = snapshot(f16, run, case11());
  const F16Controls<double> u = f16.controls(s.condition, 0.12, 0.3, false);
  EXPECT_DOUBLE_EQ(u.elevator_deg, -25.0 * 0.12);
  EXPECT_DOUBLE_EQ(u.power_lever_pct, 30.0);
  EXPECT_EQ(u.aileron_deg, 0.0);
  EXPECT_EQ(u.rudder_deg, 0.0);
}

// Below the commanded altitude the autopilot pitches up: more trailing-edge-up elevator.
TEST(F16Vehicle, AutopilotAltitudeErrorPitchesUp) {
  F16Config c = config();
  c.sas_on = c.autopilot_on = true;
  c.keas_command_m_s = 287.98 * units::knot;
  c.base_course_command_rad = 45 * units::deg;
  c.altitude_command_m = 10013 * units::ft;
  const F16 f16(c);
  VehicleRunState run = f16.make_run_state();
  const auto s = snapshot(f16, run, case11());
  const double at_cmd = f16.controls(s.condition, 0.13, 0.14, false).elevator_deg;
  // An event changes the run's parameter, never the vehicle.
  run.parameters[f16::kAltitudeCommand] = 10113 * units::ft;
  const double below = f16.controls(s.condition, 0.13, 0.14, false).elevator_deg;
  EXPECT_LT(below, at_cmd - 0.1);
  // The open loop ignores the autopilot.
  EXPECT_DOUBLE_EQ(f16.controls(s.condition, 0.13, 0.14, true).elevator_deg, -25.0 * 0.13);
}

TEST(F16Vehicle, ParametersByName) {
  F16Config c = config();
  c.lateral_offset_m = 2000 * units::ft;
  const F16 f16(c);
  EXPECT_EQ(f16.parameter_names().size(), 4u);
  const auto slot = f16.parameter_index("lateral_offset");
  ASSERT_TRUE(slot.has_value());
  EXPECT_EQ(*slot, f16::kLateralOffset);
  EXPECT_DOUBLE_EQ(f16.initial_parameters()[*slot], 2000 * units::ft);
  EXPECT_FALSE(f16.parameter_index("flaps").has_value());
  // Trim feed-forwards are run state too, but no event may set them.
  EXPECT_FALSE(f16.parameter_index("long_stick_trim").has_value());
  const F16 gnc(config("F16_gnc.dml"));
  EXPECT_TRUE(gnc.has_navigator());
  EXPECT_EQ(gnc.parameter_names().size(), 2u);
  EXPECT_FALSE(gnc.parameter_index("lateral_offset").has_value());
  F16Config x = config();
  x.cross_track_state = true;
  const F16 cross(x);
  EXPECT_THROW(cross.check_parameter(f16::kCrossTrackFeedback, 0.5), std::invalid_argument);
  EXPECT_NO_THROW(cross.check_parameter(f16::kCrossTrackFeedback, 1.0));
}

// F16_prop's tables stop at Mach 1 and clamp: Mach 2 gives the Mach 1 thrust.
TEST(F16Vehicle, PropulsionClampsMach) {
  const F16 f16(config());
  const double h = 30013 * units::ft;
  EXPECT_DOUBLE_EQ(f16.thrust_N(91.0, h, 2.01), f16.thrust_N(91.0, h, 1.0));
  EXPECT_GT(f16.thrust_N(91.0, h, 1.0), f16.thrust_N(50.0, h, 1.0));
}

// The cross-track distance grows at V_g sin(chi_g - chi_base): flying east of a north course is
// moving right of it.
TEST(F16Vehicle, CrossTrackRate) {
  F16Config c = config();
  c.cross_track_state = true;
  c.base_course_command_rad = 0.0;
  c.keas_command_m_s = 280 * units::knot;
  const F16 f16(c);
  eom::InitialCondition ic = case11();
  ic.velocity_ned_m_s = Eigen::Vector3d(100.0, 30.0, 0.0);
  const std::vector<double> y = eom::initial_state(ic, f16);
  ASSERT_EQ(y.size(), eom::kRigidBodyStates + 1);
  std::vector<double> yd(y.size());
  const VehicleRunState run = f16.make_run_state();
  eom::Snapshot<double> s;
  eom::derivatives<double>(eom::Environment{}, f16, run, 0.0, y, yd, s);
  EXPECT_NEAR(yd.back(), 30.0, 1e-9);
}

// The AD right-hand side (autopilot engaged) is the derivative of the double one.
TEST(F16Vehicle, AdJacobianMatchesFiniteDifferences) {
  F16Config c = config();
  c.sas_on = c.autopilot_on = true;
  c.keas_command_m_s = 287.98 * units::knot;
  c.base_course_command_rad = 45 * units::deg;
  c.altitude_command_m = 10100 * units::ft;
  c.cross_track_state = true;
  const F16 f16(c);
  eom::InitialCondition ic = case11();
  ic.body_rate_rad_s = Eigen::Vector3d(0.01, -0.02, 0.005);
  // Away from beta = 0, where F16_aero's |beta| tables have a kink.
  ic.euler_rad[0] = 46.0 * units::deg;
  std::vector<double> y = eom::initial_state(ic, f16);
  y.back() = 30.0;
  const std::size_t n = y.size();
  std::vector<AD> ya(n), yda(n);
  for (std::size_t i = 0; i < n; ++i) {
    ya[i] = AD(y[i], static_cast<int>(n), static_cast<int>(i));  // AutoDiffScalar counts in int
  }
  const VehicleRunState run = f16.make_run_state();
  eom::Snapshot<AD> sa;
  eom::derivatives<AD>(eom::Environment{}, f16, run, 1.0, ya, yda, sa);
  auto f = [&](const std::vector<double>& x) {
    std::vector<double> d(n);
    eom::Snapshot<double> s;
    eom::derivatives<double>(eom::Environment{}, f16, run, 1.0, x, d, s);
    return d;
  };
  const std::vector<double> f0 = f(y);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(yda[i].value(), f0[i], 1e-12 * (1 + std::abs(f0[i])));
  // Columns: velocity, attitude, rates and the cross-track state.
  for (std::size_t j : {3u, 5u, 7u, 9u, 11u, 13u}) {
    const double h = j < 6 ? 1e-4 : (j == 13 ? 1e-3 : 1e-7);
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

TEST(F16Vehicle, DoubleRightHandSideAllocatesNothing) {
  F16Config c = config("F16_gnc.dml");
  c.sas_on = c.autopilot_on = true;
  c.keas_command_m_s = 287.0 * units::knot;
  c.altitude_command_m = 10000 * units::ft;
  const F16 f16(c);
  eom::InitialCondition ic;
  ic.latitude_rad = 89.95 * units::deg;
  ic.longitude_rad = -45 * units::deg;
  ic.altitude_m = 10000 * units::ft;
  ic.velocity_ned_m_s = Eigen::Vector3d(0, 563.643, 0) * units::ft;
  ic.euler_rad = Eigen::Vector3d(90 * units::deg, 2.687 * units::deg, 0);
  const std::vector<double> y = eom::initial_state(ic, f16);
  std::vector<double> yd(y.size());
  const VehicleRunState run = f16.make_run_state();
  eom::Snapshot<double> s;
  eom::derivatives<double>(eom::Environment{}, f16, run, 0.0, y, yd, s);  // warm up
  const long before = gnomon::test::allocations();
  for (int k = 0; k < 10; ++k) {
    eom::derivatives<double>(eom::Environment{}, f16, run, 0.1 * k, y, yd, s);
  }
  EXPECT_EQ(gnomon::test::allocations() - before, 0);
}

}  // namespace
}  // namespace gnomon::models
