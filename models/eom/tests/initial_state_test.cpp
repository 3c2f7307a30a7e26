// The initial body rate in each frame it can be given in. The expected rates are written out by
// hand for the case-15 start (heading east at 89.95 deg N, where the local-level frame turns
// fastest) and the case-16 start (heading north on the equator).
#include "models/eom/initial_state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rotation.hpp"
#include "core/units.hpp"
#include "core/wgs84.hpp"
#include "models/eom/rigid_body.hpp"

namespace gnomon::eom {
namespace {

class Inert : public models::VehicleBase<Inert> {
 public:
  std::string name() const override { return "inert"; }
  template <class T>
  void compute(const models::FlightCondition<T>&, models::VehicleLoads<T>&) const {}
};

// The body rate relative to the Earth, body axes: the state's inertial rate less the Earth's
// rate resolved in body axes through the state's own quaternion.
Eigen::Vector3d rate_wrt_earth(const InitialCondition& ic) {
  const auto y = initial_state(ic, Inert{}, Environment{});
  const Vec4<double> q(y[kQuaternion], y[kQuaternion + 1], y[kQuaternion + 2], y[kQuaternion + 3]);
  const Eigen::Vector3d w(y[kOmega], y[kOmega + 1], y[kOmega + 2]);
  // ECI coincides with ECEF at t = 0.
  return w - dcm_from_quaternion(q) * Eigen::Vector3d(0.0, 0.0, wgs84::omega_earth);
}

double radius_prime_vertical(double lat) {
  return wgs84::a / std::sqrt(1.0 - wgs84::e2 * std::sin(lat) * std::sin(lat));
}

InitialCondition pole_start(InitialCondition::RateFrame frame) {
  InitialCondition ic;
  ic.latitude_rad = 89.95 * units::deg;
  ic.longitude_rad = -45.0 * units::deg;
  ic.altitude_m = 3048.0;
  ic.velocity_ned_m_s = Eigen::Vector3d(0.0, 171.7984, 0.0);
  ic.euler_rad = Eigen::Vector3d(90.0 * units::deg, 2.687 * units::deg, 0.0);
  ic.body_rate_frame = frame;
  return ic;
}

TEST(InitialState, EcefRatesAreZeroRelativeToTheEarth) {
  const Eigen::Vector3d w = rate_wrt_earth(pole_start(InitialCondition::RateFrame::ecef));
  EXPECT_LT(w.norm(), 1e-18);
}

// Heading east with wings level, body y points south: keeping level over the curved Earth is a
// nose-down pitch at V_E / (R_N + h) about it, and nothing else.
TEST(InitialState, WanderAzimuthRatesOnlyKeepTheBodyLevel) {
  const auto ic = pole_start(InitialCondition::RateFrame::wander_azimuth);
  const double level_rate = 171.7984 / (radius_prime_vertical(ic.latitude_rad) + 3048.0);
  const Eigen::Vector3d w = rate_wrt_earth(ic);
  EXPECT_NEAR(w.x(), 0.0, 1e-15);
  EXPECT_NEAR(w.y(), -level_rate, 1e-15);
  EXPECT_NEAR(w.z(), 0.0, 1e-15);
  EXPECT_NEAR(level_rate / units::deg, 1.5e-3, 5e-5);  // CASES.md: -0.0015 deg/s, to its digits
}

// NED rates add the frame's turn about the vertical, -V_E tan(lat) / (R_N + h): 1.76 deg/s to
// the left here, which is the rate of following the 3-nmi latitude circle. Nose-down pitch
// tilts body z, so the turn appears in both body y and z.
TEST(InitialState, NedRatesAlsoTurnWithTheLatitudeCircle) {
  const auto ic = pole_start(InitialCondition::RateFrame::ned);
  const double rn = radius_prime_vertical(ic.latitude_rad) + 3048.0;
  const double turn = -171.7984 * std::tan(ic.latitude_rad) / rn;  // about NED down
  const double theta = 2.687 * units::deg;
  const Eigen::Vector3d w = rate_wrt_earth(ic);
  // NED down in body axes (yaw 90, roll 0): (-sin theta, 0, cos theta).
  EXPECT_NEAR(w.x(), -std::sin(theta) * turn, 1e-14);
  EXPECT_NEAR(w.y(), -171.7984 / rn, 1e-15);
  EXPECT_NEAR(w.z(), std::cos(theta) * turn, 1e-14);
  EXPECT_NEAR(turn / units::deg, -1.76, 0.01);
}

// On the equator heading north the latitude circle is a great circle: the two agree.
TEST(InitialState, WanderAzimuthEqualsNedOnTheEquator) {
  auto ic = pole_start(InitialCondition::RateFrame::ned);
  ic.latitude_rad = 0.0;
  ic.velocity_ned_m_s = Eigen::Vector3d(171.7984, 0.0, 0.0);
  ic.euler_rad = Eigen::Vector3d(0.0, 2.665 * units::deg, 0.0);
  const Eigen::Vector3d ned = rate_wrt_earth(ic);
  ic.body_rate_frame = InitialCondition::RateFrame::wander_azimuth;
  const Eigen::Vector3d wander = rate_wrt_earth(ic);
  EXPECT_LT((ned - wander).norm(), 1e-18);
  EXPECT_GT(ned.norm(), 1e-5);
}

// The altitude the equations read back from position states built for altitudes 1e-10 m apart,
// 7.5 s into the Earth's turn (models/eom/rigid_body.hpp): the largest error of its steps, and
// of its value. Measured from a nearby origin the steps are 1e-10 m to 1e-12 m; measured from
// the planet's centre the state's own rounding (9.3e-10 m) is in them, which is what the origin
// is for. The value keeps a bias of some 1e-11 m, the same for every altitude: the ellipsoid's
// constants, 1 - e^2 among them, are doubles.
struct ReadBack {
  double step_error = 0.0;
  double value_error = 0.0;
};

ReadBack altitude_read_back(const Eigen::Vector3d& origin) {
  Environment env;
  env.position_origin_eci_m = origin;
  const double lat = 36.0 * units::deg, lon = -75.6 * units::deg, t = 7.5, dh = 1e-10;
  ReadBack out;
  double previous = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double h = 3048.0 + dh * k;
    const Vec3<double> state = position_state(env, t, lat, lon, h);
    Vec3<double> r_eci, r_ecef;
    Mat3<double> c_ecef_eci;
    Geodetic<double> position{};
    place(env, t, state, r_eci, c_ecef_eci, r_ecef, position);
    out.value_error = std::max(out.value_error, std::abs(position.altitude_m - h));
    if (k > 0) {
      out.step_error = std::max(out.step_error, std::abs(position.altitude_m - previous - dh));
    }
    previous = position.altitude_m;
    EXPECT_NEAR(position.latitude_rad, lat, 1e-15);
  }
  return out;
}

TEST(PositionState, TheAltitudeReadBackMovesWithTheAltitudeGiven) {
  const Vec3<double> near =
      fixed_from_position(Figure{}, 36.01 * units::deg, -75.61 * units::deg, 3000.0);
  const ReadBack from_near = altitude_read_back(near);
  EXPECT_LT(from_near.step_error, 1e-12);
  EXPECT_LT(from_near.value_error, 1e-10);
  EXPECT_GT(altitude_read_back(Eigen::Vector3d::Zero()).step_error, 1e-11);
}

}  // namespace
}  // namespace gnomon::eom
