// The initial body rate in each frame it can be given in. The expected rates are written out by
// hand for the case-15 start (heading east at 89.95 deg N, where the local-level frame turns
// fastest) and the case-16 start (heading north on the equator).
#include "models/eom/initial_state.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gnomon::eom
