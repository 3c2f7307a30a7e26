#pragma once
// Test problems with known solutions or invariants, shared by the IDA and Radau IIA tests.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "core/scalar.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::solvers::testing {

// y1' = -y1^2, y2' = y1 with y(0) = (1, 0): y1 = 1 / (1 + t), y2 = ln(1 + t). Nonlinear, so
// the Newton iteration and the Jacobian matter, and smooth, so the order shows cleanly.
inline OdeSystem riccati() {
  OdeSystem s;
  s.size = 2;
  s.rhs = [](double, std::span<const double> y, std::span<double> f) {
    f[0] = -y[0] * y[0];
    f[1] = y[0];
    return 0;
  };
  s.jacobian = [](double, std::span<const double> y, Eigen::MatrixXd& j) {
    j.setZero(2, 2);
    j(0, 0) = -2.0 * y[0];
    j(1, 0) = 1.0;
    return 0;
  };
  s.sparsity = {{0, 0}, {1, 0}};
  return s;
}

inline std::vector<double> riccati_exact(double t) {
  return {1.0 / (1.0 + t), std::log1p(t)};
}

// Torque-free asymmetric rigid body: y = (q0, q1, q2, q3, wx, wy, wz), q scalar-first, body
// rates w. q' = q (x) (0, w) / 2, I w' = (I w) x w. Energy w.Iw / 2 and the inertial angular
// momentum R(q) I w are invariants.
struct RigidBody {
  double ix = 1.0, iy = 2.0, iz = 3.0;

  template <class T>
  void rhs(std::span<const T> y, std::span<T> f) const {
    const T &q0 = y[0], &q1 = y[1], &q2 = y[2], &q3 = y[3];
    const T &wx = y[4], &wy = y[5], &wz = y[6];
    f[0] = 0.5 * (-q1 * wx - q2 * wy - q3 * wz);
    f[1] = 0.5 * (q0 * wx + q2 * wz - q3 * wy);
    f[2] = 0.5 * (q0 * wy + q3 * wx - q1 * wz);
    f[3] = 0.5 * (q0 * wz + q1 * wy - q2 * wx);
    f[4] = (iy - iz) * wy * wz / ix;
    f[5] = (iz - ix) * wz * wx / iy;
    f[6] = (ix - iy) * wx * wy / iz;
  }

  double energy(std::span<const double> y) const {
    return 0.5 * (ix * y[4] * y[4] + iy * y[5] * y[5] + iz * y[6] * y[6]);
  }

  // R(q) (I w): body-frame angular momentum rotated to the inertial frame.
  Eigen::Vector3d inertial_momentum(std::span<const double> y) const {
    Eigen::Quaterniond q(y[0], y[1], y[2], y[3]);
    q.normalize();
    return q * Eigen::Vector3d(ix * y[4], iy * y[5], iz * y[6]);
  }

  OdeSystem system() const {
    OdeSystem s;
    s.size = 7;
    s.quaternion_offset = 0;
    const RigidBody body = *this;
    s.rhs = [body](double, std::span<const double> y, std::span<double> f) {
      body.rhs<double>(y, f);
      return 0;
    };
    // Exact Jacobian from the same equations through forward-mode AutoDiff.
    s.jacobian = [body](double, std::span<const double> y, Eigen::MatrixXd& j) {
      std::vector<AD> ya(7), fa(7);
      for (int i = 0; i < 7; ++i) ya[i] = AD(y[i], 7, i);
      body.rhs<AD>(std::span<const AD>(ya), std::span<AD>(fa));
      j.setZero(7, 7);
      for (int i = 0; i < 7; ++i) {
        // A constant output carries an empty derivative vector.
        if (fa[i].derivatives().size() == 7) j.row(i) = fa[i].derivatives().transpose();
      }
      return 0;
    };
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 7; ++c) {
        if (c != r) s.sparsity.emplace_back(r, c);
      }
    }
    s.sparsity.emplace_back(4, 5);
    s.sparsity.emplace_back(4, 6);
    s.sparsity.emplace_back(5, 4);
    s.sparsity.emplace_back(5, 6);
    s.sparsity.emplace_back(6, 4);
    s.sparsity.emplace_back(6, 5);
    return s;
  }

  static std::vector<double> initial_state() {
    const double s = 1.0 / std::sqrt(2.0);
    return {s, 0.0, 0.0, s, 0.4, -1.1, 0.7};
  }
};

// Ball falling under gravity from h0 at rest; root h = 0 when falling.
constexpr double kGravity = 9.81;

inline OdeSystem bouncing_ball() {
  OdeSystem s;
  s.size = 2;
  s.rhs = [](double, std::span<const double> y, std::span<double> f) {
    f[0] = y[1];
    f[1] = -kGravity;
    return 0;
  };
  s.jacobian = [](double, std::span<const double>, Eigen::MatrixXd& j) {
    j.setZero(2, 2);
    j(0, 1) = 1.0;
    return 0;
  };
  s.sparsity = {{0, 1}};
  s.num_roots = 1;
  s.roots = [](double, std::span<const double> y, std::span<double> g) {
    g[0] = y[0];
    return 0;
  };
  s.root_directions = {-1};
  return s;
}

inline double max_relative_difference(std::span<const double> a, std::span<const double> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  }
  return worst;
}

// Options for method m with rtol = atol = tol.
inline IntegratorOptions options(Method m, double tol) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = tol;
  o.atol = tol;
  return o;
}

// Integrates from t = 0 straight to t_end (the stop time) and returns the state there.
inline std::vector<double> run_to(const IntegratorOptions& o, const OdeSystem& s,
                                  std::vector<double> y0, double t_end,
                                  IntegratorStats* stats = nullptr) {
  auto integ = make_integrator(o, s);
  integ->initialize(0.0, y0);
  integ->set_stop_time(t_end);
  std::vector<double> y(y0.size());
  const AdvanceResult r = integ->advance(t_end, y);
  EXPECT_DOUBLE_EQ(r.t, t_end);
  if (stats) *stats = integ->stats();
  return y;
}

// The rigid body to t_end with dense and with KLU linear solves: one trajectory.
inline void expect_dense_and_klu_agree(const IntegratorOptions& dense, double t_end) {
  const OdeSystem s = RigidBody().system();
  IntegratorOptions klu = dense;
  klu.linear_solver = LinearSolver::klu;
  const auto a = run_to(dense, s, RigidBody::initial_state(), t_end);
  const auto b = run_to(klu, s, RigidBody::initial_state(), t_end);
  EXPECT_LT(max_relative_difference(a, b), 1e-9);
}

// The rigid body to t_end with the exact and the differenced Jacobian, under both linear
// solvers: one trajectory, and the differencing really happens.
inline void expect_ad_and_fd_agree(const IntegratorOptions& o, double t_end) {
  const OdeSystem s = RigidBody().system();
  for (LinearSolver ls : {LinearSolver::dense, LinearSolver::klu}) {
    IntegratorOptions ad = o;
    ad.linear_solver = ls;
    IntegratorOptions fd = ad;
    fd.jacobian = JacobianKind::fd;
    IntegratorStats st_ad, st_fd;
    const auto a = run_to(ad, s, RigidBody::initial_state(), t_end, &st_ad);
    const auto b = run_to(fd, s, RigidBody::initial_state(), t_end, &st_fd);
    EXPECT_LT(max_relative_difference(a, b), 1e-8);
    EXPECT_GT(st_fd.rhs_evals, st_ad.rhs_evals) << "fd must actually difference";
  }
}

// The Riccati problem with a model that breaks after t = 0.5: NaN, and `status` returned.
inline OdeSystem riccati_nan_after_half(int status) {
  OdeSystem s = riccati();
  s.rhs = [status](double t, std::span<const double> y, std::span<double> f) {
    f[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -y[0] * y[0];
    f[1] = y[0];
    return t > 0.5 ? status : 0;
  };
  return s;
}

}  // namespace gnomon::solvers::testing
