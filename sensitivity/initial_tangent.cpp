#include "sensitivity/initial_tangent.hpp"

#include <array>
#include <stdexcept>

#include "models/eom/rigid_body.hpp"
#include "simulator/run.hpp"

namespace gnomon::sensitivity {

namespace {

constexpr std::size_t kFields = 12;

double& field(eom::InitialCondition& ic, std::size_t f) {
  switch (f) {
    case 0:
      return ic.latitude_rad;
    case 1:
      return ic.longitude_rad;
    case 2:
      return ic.altitude_m;
    default:
      break;
  }
  const auto i = static_cast<Eigen::Index>((f - 3) % 3);
  if (f < 6) return ic.velocity_ned_m_s[i];
  if (f < 9) return ic.euler_rad[i];
  return ic.body_rate_rad_s[i];
}

// Steps of the Jacobian's differences, per field: 1e-3 rad (6 km along the surface), 100 m,
// 1 m/s, 1e-3 rad and 1e-3 rad/s. With Richardson's extrapolation over h and 2h the error is
// O(h^4) of maps whose scales are a radian and the planet's radius, and velocity and rates
// enter linearly.
constexpr std::array<double, kFields> kSteps = {1e-3, 1e-3, 100.0, 1.0,  1.0,  1.0,
                                                1e-3, 1e-3, 1e-3,  1e-3, 1e-3, 1e-3};

std::vector<double> rigid_state(eom::InitialCondition ic, const simulator::Scenario& sc) {
  std::vector<double> y = eom::initial_state(ic, *sc.vehicle, sc.environment);
  y.resize(eom::kRigidBodyStates);
  return y;
}

// d(rigid-body state)/d(field f) at the nominal condition.
std::vector<double> column(const simulator::Scenario& sc, std::size_t f) {
  const double h = kSteps[f];
  const auto at = [&](double delta) {
    eom::InitialCondition ic = sc.initial;
    field(ic, f) += delta;
    return rigid_state(ic, sc);
  };
  const auto a = at(h), b = at(-h), a2 = at(2.0 * h), b2 = at(-2.0 * h);
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double d1 = (a[k] - b[k]) / (2.0 * h);
    const double d2 = (a2[k] - b2[k]) / (4.0 * h);
    d[k] = (4.0 * d1 - d2) / 3.0;
  }
  return d;
}

}  // namespace

std::vector<double> initial_sensitivity(const simulator::Scenario& nominal,
                                        const simulator::Scenario& plus,
                                        const simulator::Scenario& minus, double h) {
  const std::vector<double> y_plus = simulator::initial_state(plus);
  const std::vector<double> y_minus = simulator::initial_state(minus);
  if (y_plus.size() != y_minus.size()) {
    throw std::logic_error("sensitivity: the perturbed initial states differ in size");
  }
  // The vehicle's and the turbulence filter's states: small numbers, differenced directly.
  std::vector<double> s(y_plus.size());
  for (std::size_t k = eom::kRigidBodyStates; k < s.size(); ++k) {
    s[k] = (y_plus[k] - y_minus[k]) / (2.0 * h);
  }
  eom::InitialCondition ip = plus.initial, im = minus.initial;
  for (std::size_t f = 0; f < kFields; ++f) {
    const double d_field = (field(ip, f) - field(im, f)) / (2.0 * h);
    if (d_field == 0.0) continue;
    const std::vector<double> c = column(nominal, f);
    for (std::size_t k = 0; k < c.size(); ++k) s[k] += c[k] * d_field;
  }
  return s;
}

}  // namespace gnomon::sensitivity
