// The maps between flight states and the integrated state: a round trip returns the flight
// states, the rates are the time derivative of the map along the ODE, and hand-computed rates on
// the sphere and the flat plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "linearize/flight_states.hpp"

namespace gnomon::linearize {
namespace {

// With the position state measured from a point near the sample's, as a case measures it.
eom::Environment env_of(Shape shape) {
  eom::Environment env;
  environment::Planet& p = env.planet;
  p.figure.shape = shape;
  p.figure.origin_latitude_rad = 0.6;
  p.figure.origin_longitude_rad = -1.3;
  env.position_origin_eci_m = fixed_from_position(p.figure, 0.6, -1.3, 3000.0);
  return env;
}

std::vector<double> sample_state() {
  // lat, lon, h, u, v, w, phi, theta, psi, p, q, r and one vehicle state.
  return {0.62, -1.32, 3050.0, 170.0, 3.0, 8.0, 0.1, 0.05, 0.8, 0.01, -0.02, 0.03, 12.0};
}

class ByFigure : public ::testing::TestWithParam<Shape> {};

TEST_P(ByFigure, RoundTripReturnsTheFlightStates) {
  const eom::Environment p = env_of(GetParam());
  const std::vector<double> x = sample_state();
  const std::vector<double> y = from_flight_states<double>(p, 7.5, x);
  ASSERT_EQ(y.size(), eom::kRigidBodyStates + 1);
  const std::vector<double> back = to_flight_states<double>(p, 7.5, y);
  ASSERT_EQ(back.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(back[i], x[i], 1e-12 * std::max(1.0, std::abs(x[i]))) << "state " << i;
  }
}

// d/dt to_flight_states(y(t), t) by a central difference along y' = ydot (any ydot: the map is
// purely kinematic) against flight_state_rates.
TEST_P(ByFigure, RatesAreTheTimeDerivativeOfTheMap) {
  const eom::Environment p = env_of(GetParam());
  const double t = 3.0;
  const std::vector<double> y = from_flight_states<double>(p, t, sample_state());
  std::vector<double> ydot(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) ydot[i] = 0.3 * std::sin(1.0 + 1.7 * double(i));
  for (int i = 0; i < 3; ++i) ydot[eom::kVelocity + i] *= 30.0;                  // m/s^2
  for (int i = 0; i < 3; ++i) ydot[eom::kPosition + i] = y[eom::kVelocity + i];  // r' = v
  // The attitude's rate is the body rate's, as in the equations of motion.
  const Vec4<double> q = Vec4<double>(y[6], y[7], y[8], y[9]);
  const Vec4<double> qdot = quaternion_derivative(q, eom::vec3_at<double>(y, eom::kOmega));
  for (int i = 0; i < 4; ++i) ydot[eom::kQuaternion + i] = qdot[i];
  const std::vector<double> rates = flight_state_rates<double>(p, t, y, ydot);
  const double h = 1e-4;
  const auto at = [&](double s) {
    std::vector<double> ys(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) ys[i] = y[i] + s * ydot[i];
    return to_flight_states<double>(p, t + s, ys);
  };
  const std::vector<double> plus = at(h), minus = at(-h);
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const double fd = (plus[i] - minus[i]) / (2.0 * h);
    // Central-difference truncation h^2 x''' / 6 and rounding eps |x| / h bound the agreement.
    EXPECT_NEAR(rates[i], fd, 1e-6 * std::abs(fd) + 1e-9) << "state " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Figures, ByFigure,
                         ::testing::Values(Shape::ellipsoid, Shape::sphere, Shape::flat));

// Flying north at 100 m/s, level, on a sphere: lat' = V / (R + h), lon' = 0, h' = 0.
TEST(FlightStateRates, NorthOnASphere) {
  eom::Environment p = env_of(Shape::sphere);
  p.planet.rotation_rate_rad_s = 0.0;
  const double h = 1000.0;
  const std::vector<double> x = {0.3, 0.2, h, 100.0, 0, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<double> y = from_flight_states<double>(p, 0.0, x);
  std::vector<double> ydot(y.size(), 0.0);
  for (int i = 0; i < 3; ++i) ydot[eom::kPosition + i] = y[eom::kVelocity + i];
  const std::vector<double> r = flight_state_rates<double>(p, 0.0, y, ydot);
  EXPECT_NEAR(r[kLatitude], 100.0 / (p.planet.figure.radius_m + h), 1e-15);
  EXPECT_NEAR(r[kLongitude], 0.0, 1e-15);
  EXPECT_NEAR(r[kAltitude], 0.0, 1e-9);
  // Held at rest in inertial space, the body pitches up relative to NED, which turns nose-down
  // about east at lat' as it is carried north: theta' = +V / (R + h).
  EXPECT_NEAR(r[kTheta], 100.0 / (p.planet.figure.radius_m + h), 1e-15);
  EXPECT_NEAR(r[kU], 0.0, 1e-12);
}

}  // namespace
}  // namespace gnomon::linearize
