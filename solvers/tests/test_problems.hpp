#pragma once
// Small ODEs with known answers, shared by the adapter tests.
#include <cmath>
#include <vector>

#include "solvers/integrator.hpp"

namespace gnomon::solvers::test {

// y' = -y + sin t, y(0) = 1: y = 1.5 e^-t + (sin t - cos t) / 2.
inline OdeSystem forced_decay() {
  OdeSystem s;
  s.size = 1;
  s.rhs = [](double t, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = -y[0] + std::sin(t);
    return 0;
  };
  s.jacobian = [](double, std::span<const double>, Eigen::MatrixXd& j) {
    j(0, 0) = -1.0;
    return 0;
  };
  return s;
}

inline double forced_decay_exact(double t) {
  return 1.5 * std::exp(-t) + 0.5 * (std::sin(t) - std::cos(t));
}

// A stiff nonlinear chain with a lower-bidiagonal Jacobian: rates from 1 to 1e4 s^-1, driven
// by cos t, with a cubic damping term so Newton has something to do.
constexpr int kChain = 8;

inline OdeSystem stiff_chain() {
  OdeSystem s;
  s.size = kChain;
  auto rate = [](int i) { return std::pow(10.0, 4.0 * i / (kChain - 1)); };
  s.rhs = [rate](double t, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = -rate(0) * (y[0] - std::cos(t)) - 0.1 * y[0] * y[0] * y[0];
    for (int i = 1; i < kChain; ++i) {
      ydot[i] = -rate(i) * (y[i] - y[i - 1]) - 0.1 * y[i] * y[i] * y[i];
    }
    return 0;
  };
  s.jacobian = [rate](double, std::span<const double> y, Eigen::MatrixXd& j) {
    j.setZero();
    for (int i = 0; i < kChain; ++i) {
      j(i, i) = -rate(i) - 0.3 * y[i] * y[i];
      if (i > 0) j(i, i - 1) = rate(i);
    }
    return 0;
  };
  for (int i = 0; i < kChain; ++i) {
    s.sparsity.emplace_back(i, i);
    if (i > 0) s.sparsity.emplace_back(i, i - 1);
  }
  return s;
}

// Integrates to each time in `times` and returns the states, concatenated.
inline std::vector<double> trajectory(Integrator& integ, std::span<const double> y0,
                                      const std::vector<double>& times) {
  std::vector<double> y(y0.begin(), y0.end()), out;
  integ.initialize(0.0, y);
  for (double t : times) {
    integ.advance(t, y);
    out.insert(out.end(), y.begin(), y.end());
  }
  return out;
}

// The stiff chain to t = 5 s with method m, linear solver ls and Jacobian jk, at rtol 1e-10 and
// atol 1e-12: the states at 0.01, 0.1, 0.5, 1, 2 and 5 s, concatenated.
inline std::vector<double> stiff_chain_run(Method m, LinearSolver ls, JacobianKind jk) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.linear_solver = ls;
  o.jacobian = jk;
  auto integ = make_integrator(o, stiff_chain());
  std::vector<double> y0(kChain, 0.0);
  return trajectory(*integ, y0, {0.01, 0.1, 0.5, 1.0, 2.0, 5.0});
}

inline double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), 1e-3));
  }
  return m;
}

}  // namespace gnomon::solvers::test
