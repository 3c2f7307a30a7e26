// Gnomon's own explicit Runge-Kutta, on any of ARKODE's ERK Butcher tables, whose state is
// accumulated with compensated (Kahan) summation.
//
// Why a second ERK beside ARKODE's: over N fixed steps, y_{n+1} = fl(y_n + dy) loses up to half
// an ulp of y per step, and where dy is far below |y| (a position of 6e6 m moving by 0.2 m a
// step) those losses add up along the run. They are the same in every run only while the runs
// are bitwise the same: two runs whose parameters differ by a difference step round differently,
// so whole-run finite differences see N ulps of y divided by the step, growing with N. Kahan's
// compensation carries each step's rounding into the next, so the committed state is the exact
// sum of the increments to about one ulp whatever N (Higham, "Accuracy and Stability of
// Numerical Algorithms", 4.3). SUNDIALS 6.4's ERKStep has no such option (its compensated sums
// arrived later, for SPRKStep only).
//
// Stepping: fixed steps lie on a grid anchored where the integration (re)started, t0 + k h, so
// the step times do not drift by the rounding of repeated additions either; the step before the
// stop time is shortened to land on it. Adaptive steps use the table's embedding and an
// elementary controller. Output between steps and root finding use a quintic Hermite
// interpolant (interpolate() says how; below the default table's order, so the registry says
// below_step_order). What every Gnomon integrator shares is in own_integrator.hpp.

// arkode_butcher.h uses FILE without including its header.
#include <cstdio>

#include <arkode/arkode_butcher_erk.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "solvers/adapters.hpp"
#include "solvers/butcher_tables.hpp"
#include "solvers/own_integrator.hpp"

namespace gnomon::solvers {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.2;
// A fixed-step grid point this close to the stop time (relative to h) is the stop time: the
// stop is reached without a sliver of a step after it.
constexpr double kGridSnap = 1e-8;

// The table's coefficients, copied out of SUNDIALS' struct.
struct ButcherTable {
  std::string name;
  int stages = 0;
  int order = 0;            // of the solution
  int embedding_order = 0;  // 0: no embedding
  Eigen::MatrixXd a;
  Eigen::VectorXd b, c, b_minus_d;
};

ButcherTable load_table(const std::string& chosen) {
  ARKodeButcherTable raw = load_butcher_table(Method::erk_compensated, chosen);
  ButcherTable t;
  t.name = chosen.empty() ? default_butcher_table(Method::erk_compensated) : chosen;
  t.stages = raw->stages;
  t.order = raw->q;
  t.embedding_order = raw->d != nullptr ? raw->p : 0;
  t.a.setZero(t.stages, t.stages);
  t.b.resize(t.stages);
  t.c.resize(t.stages);
  t.b_minus_d.setZero(t.stages);
  for (int i = 0; i < t.stages; ++i) {
    for (int j = 0; j < i; ++j) t.a(i, j) = raw->A[i][j];
    t.b[i] = raw->b[i];
    t.c[i] = raw->c[i];
    if (raw->d != nullptr) t.b_minus_d[i] = raw->b[i] - raw->d[i];
  }
  ARKodeButcherTable_Free(raw);
  return t;
}

class ErkCompensatedIntegrator final : public OwnIntegrator {
 public:
  ErkCompensatedIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : OwnIntegrator("erk-compensated", options, system),
        fixed_(options.fixed_step_s > 0.0),
        tab_(load_table(options.arkode.table)) {
    if (!fixed_ && tab_.embedding_order == 0) {
      throw SolverError("erk-compensated: table '" + tab_.name +
                        "' has no embedded method for an adaptive step; give a fixed step "
                        "(IntegratorOptions::fixed_step_s) or a table with an embedding");
    }
    for (auto* v : {&compensation_, &f0_, &y_prev_, &f_prev_, &stage_, &increment_, &tmp_,
                    &f_third_, &f_two_thirds_, &inner_}) {
      v->resize(n_);
    }
    k_.resize(n_, tab_.stages);
  }

 private:
  void restart(double t, std::span<const double> y) override {
    start(t, y);
    t_prev_ = t;
    grid_origin_ = t;
    grid_index_ = 1;
    compensation_.setZero();
    eval_rhs(t_, y_, f0_, "right-hand side at the initial state");
    h_ = fixed_ ? opt_.fixed_step_s : initial_step();
  }

  // ---- output -------------------------------------------------------------------------------

  // Between the ends of the last step: the quintic Hermite interpolant through the values at
  // both ends and the derivatives at s = 0, 1/3, 2/3 and 1 (s = (t - t_prev) / h). The two
  // inner derivatives are f at the cubic Hermite interpolant, evaluated once per step and only
  // when a time inside it is asked for: their O(h^4) error enters multiplied by h, so the
  // interpolant is O(h^5), where the cubic alone is O(h^4). Exact at both ends.
  void interpolate(double t, Eigen::VectorXd& out) override {
    if (t == t_ || t_prev_ == t_) {  // at the end, or no step since the (re)start
      out = y_;
      return;
    }
    const double h = t_ - t_prev_;
    if (t == t_prev_) {
      out = y_prev_;
      return;
    }
    if (!inner_derivatives_) {
      for (int m = 0; m < 2; ++m) {
        const double s = (m + 1) / 3.0;
        cubic(s, h, inner_);
        eval_rhs(t_prev_ + s * h, inner_, m == 0 ? f_third_ : f_two_thirds_,
                 "right-hand side for the dense output");
      }
      inner_derivatives_ = true;
    }
    const auto w = quintic_weights((t - t_prev_) / h);
    out = w[0] * y_prev_ + w[1] * y_ + (w[2] * h) * f_prev_ + (w[3] * h) * f_third_ +
          (w[4] * h) * f_two_thirds_ + (w[5] * h) * f0_;
  }

  void cubic(double s, double h, Eigen::VectorXd& out) const {
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
    const double h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s);
    const double h11 = s * s * (s - 1.0);
    out = h00 * y_prev_ + (h10 * h) * f_prev_ + h01 * y_ + (h11 * h) * f0_;
  }

  // The weights of y(0), y(1), y'(0), y'(1/3), y'(2/3), y'(1) in the quintic at s: the monomials
  // at s times the inverse of the conditions' matrix (computed once).
  std::array<double, 6> quintic_weights(double s) const {
    Eigen::Matrix<double, 1, 6> powers;
    double p = 1.0;
    for (int m = 0; m < 6; ++m, p *= s) powers[m] = p;
    static const Eigen::Matrix<double, 6, 6> kInverse = make_quintic_inverse();
    const Eigen::Matrix<double, 1, 6> w = powers * kInverse;
    return {w[0], w[1], w[2], w[3], w[4], w[5]};
  }

  static Eigen::Matrix<double, 6, 6> make_quintic_inverse() {
    // Row r: condition r on the coefficients a_0..a_5 of sum a_m s^m.
    Eigen::Matrix<double, 6, 6> v = Eigen::Matrix<double, 6, 6>::Zero();
    v(0, 0) = 1.0;                              // p(0)
    for (int m = 0; m < 6; ++m) v(1, m) = 1.0;  // p(1)
    const double at[4] = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
    for (int r = 0; r < 4; ++r) {  // p'(at[r])
      for (int m = 1; m < 6; ++m) v(2 + r, m) = m * std::pow(at[r], m - 1);
    }
    return v.inverse();
  }

  // ---- stepping -----------------------------------------------------------------------------

  // Fixed steps: the next grid point, a product so that no rounding accumulates.
  double grid_point() const {
    return grid_origin_ + static_cast<double>(grid_index_) * opt_.fixed_step_s;
  }

  // The end of the next step: the next grid point, or t_ + h_; never past the stop time.
  double next_time() const {
    if (fixed_) {
      const double grid = grid_point();
      if (has_stop() && grid >= stop_time() - kGridSnap * opt_.fixed_step_s) return stop_time();
      return grid;
    }
    double h = h_;
    if (opt_.max_step_s > 0.0) h = std::min(h, opt_.max_step_s);
    if (has_stop() && stop_time() - t_ <= 1.05 * h) return stop_time();
    return t_ + h;
  }

  void take_step() override {
    for (;;) {
      const double t_end = next_time();
      const double h = t_end - t_;
      if (h <= 16.0 * kEps * std::max(1.0, std::abs(t_))) {
        throw error("step size " + fmt(h) + " too small at t = " + fmt(t_));
      }
      if (!evaluate_stages(h)) {
        if (fixed_) {
          throw error("right-hand side failed (recoverable) at t = " + fmt(t_) +
                      " with fixed step h = " + fmt(h));
        }
        ++stats_.error_test_fails;
        h_ = kMaxShrink * h;
        continue;
      }
      increment_.noalias() = h * (k_ * tab_.b);
      double factor = kMaxGrowth;
      if (!fixed_) {
        const double err = error_norm(h);
        factor = err == 0.0 ? kMaxGrowth
                            : std::clamp(kSafety * std::pow(err, -1.0 / (tab_.embedding_order + 1)),
                                         kMaxShrink, kMaxGrowth);
        if (err > 1.0) {
          ++stats_.error_test_fails;
          h_ = h * std::min(factor, kSafety);
          continue;
        }
      }
      accept(t_end);
      if (fixed_) {
        if (grid_point() <= t_end + kGridSnap * opt_.fixed_step_s) ++grid_index_;
      } else {
        h_ = h * factor;
      }
      return;
    }
  }

  // k_i = f(t + c_i h, y + h sum_j a_ij k_j); false if f asked for a smaller step.
  bool evaluate_stages(double h) {
    k_.col(0) = f0_;
    for (int i = 1; i < tab_.stages; ++i) {
      stage_ = y_;
      for (int j = 0; j < i; ++j) {
        if (tab_.a(i, j) != 0.0) stage_ += (h * tab_.a(i, j)) * k_.col(j);
      }
      const int flag = call_rhs(t_ + tab_.c[i] * h, stage_, tmp_);
      if (flag < 0) throw rhs_failure(t_ + tab_.c[i] * h, flag);
      if (flag > 0 || !tmp_.allFinite()) return false;
      k_.col(i) = tmp_;
    }
    return true;
  }

  // The embedded error estimate's weighted RMS norm.
  double error_norm(double h) {
    tmp_.noalias() = h * (k_ * tab_.b_minus_d);
    double sum = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double w =
          opt_.atol + opt_.rtol * std::max(std::abs(y_[i]), std::abs(y_[i] + increment_[i]));
      sum += (tmp_[i] / w) * (tmp_[i] / w);
    }
    return std::sqrt(sum / n_);
  }

  // y += increment, with Kahan's compensation of what the addition rounds away.
  void accept(double t_end) {
    ++stats_.steps;
    y_prev_ = y_;
    f_prev_ = f0_;
    t_prev_ = t_;
    for (int i = 0; i < n_; ++i) {
      const double d = increment_[i] - compensation_[i];
      const double sum = y_[i] + d;
      compensation_[i] = (sum - y_[i]) - d;
      y_[i] = sum;
    }
    t_ = t_end;
    inner_derivatives_ = false;
    eval_rhs(t_, y_, f0_, "right-hand side at the accepted state");
  }

  // The standard starting step for the table's order.
  double initial_step() {
    for (int i = 0; i < n_; ++i) tmp_[i] = opt_.atol + opt_.rtol * std::abs(y_[i]);
    return starting_step(f0_, tmp_, tab_.order);
  }

  bool fixed_;
  ButcherTable tab_;

  double t_prev_ = 0.0;  // the start of the last step
  double h_ = 0.0;       // adaptive: the next step to try
  double grid_origin_ = 0.0;
  long grid_index_ = 1;             // fixed: the next grid point is grid_origin_ + grid_index_ h
  bool inner_derivatives_ = false;  // f_third_ and f_two_thirds_ are of the last step
  Eigen::VectorXd compensation_, f0_, y_prev_, f_prev_, stage_, increment_, tmp_;
  Eigen::VectorXd f_third_, f_two_thirds_, inner_;
  Eigen::MatrixXd k_;
};

}  // namespace

std::unique_ptr<Integrator> make_erk_compensated_integrator(const IntegratorOptions& options,
                                                            const OdeSystem& system) {
  return std::make_unique<ErkCompensatedIntegrator>(options, system);
}

}  // namespace gnomon::solvers
