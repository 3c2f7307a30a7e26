#include "linearize/response.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

#include "simulator/run.hpp"

namespace gnomon::linearize {
namespace {

// Flight states along a run from the operating point with x0 + dx as its first state.
std::vector<std::vector<double>> fly(const simulator::Scenario& sc, const OperatingPoint& p,
                                     const std::vector<double>& x_start, double duration_s) {
  simulator::Scenario s = sc;
  s.environment.turbulence.model = environment::TurbulenceModel::none;
  s.end_time_s = p.t_s + duration_s;
  const std::vector<double> y0 = from_flight_states<double>(s.environment, p.t_s, x_start);
  models::VehicleRunState state = s.vehicle->make_run_state(p.parameters, s.dml_perturbations);
  std::vector<std::vector<double>> xs;
  simulator::run_states(s, p.t_s, y0, state,
                        [&](double t, std::span<const double> y, const models::VehicleRunState&) {
                          xs.push_back(to_flight_states<double>(s.environment, t, y));
                        });
  return xs;
}

double angle_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

}  // namespace

Response response(const simulator::Scenario& sc, const OperatingPoint& p, const LinearModel& m,
                  const Eigen::VectorXd& dx0, double duration_s) {
  const std::vector<double> x0(m.x0.data(), m.x0.data() + m.x0.size());
  std::vector<double> x1 = x0;
  for (Eigen::Index i = 0; i < dx0.size(); ++i) x1[static_cast<std::size_t>(i)] += dx0[i];
  const auto ref = fly(sc, p, x0, duration_s);
  const auto pert = fly(sc, p, x1, duration_s);
  const std::size_t rows = std::min(ref.size(), pert.size());
  const Eigen::Index n = m.x0.size();
  Response r;
  r.nonlinear.resize(static_cast<Eigen::Index>(rows), n);
  r.linear.resize(static_cast<Eigen::Index>(rows), n);
  for (std::size_t k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) * sc.output_interval_s;
    r.times_s.push_back(t);
    const auto row = static_cast<Eigen::Index>(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(i);
      const bool angle = m.states[j].unit == "rad" && i != kLatitude;
      r.nonlinear(row, i) =
          angle ? angle_difference(pert[k][j], ref[k][j]) : pert[k][j] - ref[k][j];
    }
    r.linear.row(row) = ((m.A * t).exp() * dx0).transpose();
  }
  return r;
}

Eigen::VectorXd perturbation(const LinearModel& m, const std::vector<std::string>& items) {
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(m.x0.size());
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    std::size_t k = 0;
    while (k < m.states.size() &&
           (eq == std::string::npos || m.states[k].name != item.substr(0, eq))) {
      ++k;
    }
    if (eq == std::string::npos || k == m.states.size()) {
      throw std::invalid_argument("--response: \"" + item +
                                  "\" is not STATE=VALUE with a state of the model");
    }
    const std::string text = item.substr(eq + 1);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v)) {
      throw std::invalid_argument("--response: \"" + text + "\" in \"" + item +
                                  "\" is not a finite number");
    }
    dx[static_cast<Eigen::Index>(k)] = v;
  }
  return dx;
}

}  // namespace gnomon::linearize
