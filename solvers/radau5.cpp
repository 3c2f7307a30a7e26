// Radau IIA, 3 stages, order 5, after Hairer & Wanner, "Solving ODEs II", section IV.8: the
// simplified Newton iteration on the transformed stage system (one real and one complex n x n
// matrix), the embedded order-3 error estimate filtered through (gamma/h I - J)^-1, and the
// step-size controller with safety factor, limits and Gustafsson's predictive correction.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>

#include "solvers/adapters.hpp"
#include "solvers/own_integrator.hpp"
#include "solvers/radau5_dense_output.hpp"
#include "solvers/radau5_linear.hpp"
#include "solvers/radau5_tableau.hpp"

namespace gnomon::solvers {
namespace {

using radau5::CollocationPolynomial;
using radau5::StageLinearSolver;
using radau5::Tableau;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kMaxShrink = 5.0;           // h_new >= h / 5
constexpr double kMaxGrowth = 8.0;           // h_new <= 8 h
constexpr double kKeepJacobianTheta = 1e-3;  // contraction below which J is not refreshed
constexpr double kKeepStepLow = 1.0;         // h_new / h in [1, 1.2]: keep h and the LU
constexpr double kKeepStepHigh = 1.2;

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double step_factor = 0.5;  // on failure: the next h relative to this one
};

class Radau5Integrator final : public OwnIntegrator {
 public:
  Radau5Integrator(const IntegratorOptions& options, const OdeSystem& system)
      : OwnIntegrator("radau5", options, system), tab_(radau5::tableau()) {
    const Radau5Options& r5 = opt_.radau5;
    if (r5.max_newton_iters < 1 || r5.max_newton_iters_fixed_step < 1 ||
        !(r5.safety_factor > 0.0 && r5.safety_factor <= 1.0)) {
      throw SolverError(
          "radau5: Radau5Options needs max_newton_iters >= 1, max_newton_iters_fixed_step >= 1 "
          "and safety_factor in (0, 1]");
    }
    // The embedded estimate is of order 3 while the method is of order 5; Hairer & Wanner map
    // the user's tolerance onto the estimate so that the delivered global error tracks it.
    rtol_ = 0.1 * std::pow(opt_.rtol, 2.0 / 3.0);
    atol_ = rtol_ * (opt_.atol / opt_.rtol);
    newton_tol_ = std::max(10.0 * kEps / rtol_, std::min(0.03, std::sqrt(rtol_)));

    linear_ = opt_.linear_solver == LinearSolver::klu
                  ? radau5::make_klu_stage_solver(n_, sys_.sparsity)
                  : radau5::make_dense_stage_solver(n_);
    f0_.resize(n_);
    jac_.resize(n_, n_);
    for (auto* v : {&z1_, &z2_, &z3_, &w1_, &w2_, &w3_, &f1_, &f2_, &f3_, &g3_, &scale_, &tmp_}) {
      v->resize(n_);
    }
  }

 private:
  // ---- restart and output -------------------------------------------------------------------

  void restart(double t, std::span<const double> y) override {
    start(t, y);
    dense_.invalidate();
    first_step_ = true;
    last_rejected_ = false;
    need_jacobian_ = true;
    jacobian_fresh_ = false;
    factored_h_ = 0.0;
    faccon_ = 1.0;
    theta_ = 1.0;
    eval_rhs(t_, y_, f0_, "right-hand side at the initial state");
    h_ = opt_.fixed_step_s > 0.0 ? opt_.fixed_step_s : initial_step();
  }

  void interpolate(double t, Eigen::VectorXd& y) override {
    if (t == t_ || !dense_.valid()) {
      y = y_;
    } else {
      dense_.evaluate(t, y);
    }
  }

  // ---- one accepted step ----------------------------------------------------------------------

  void take_step() override {
    const bool fixed = opt_.fixed_step_s > 0.0;
    for (;;) {
      const double h = limit_step(h_);
      if (h <= 16.0 * kEps * std::max(1.0, std::abs(t_))) {
        throw error("step size " + fmt(h) + " too small at t = " + fmt(t_));
      }
      if (need_jacobian_) evaluate_jacobian();
      if (h != factored_h_ && !factor(h)) {
        if (fixed) throw_fixed_newton_failure(h);
        h_ = 0.5 * h;
        continue;
      }
      const NewtonResult newton = solve_stages(h);
      if (!newton.converged) {
        after_newton_failure(h, newton, fixed);
        continue;
      }
      if (fixed) {
        accept(h);
        need_jacobian_ = theta_ > kKeepJacobianTheta;
        h_ = opt_.fixed_step_s;
        return;
      }

      if (accept_or_shrink(h, newton)) return;
    }
  }

  // Sets up the retry of a step whose Newton iteration did not converge.
  void after_newton_failure(double h, const NewtonResult& newton, bool fixed) {
    ++stats_.newton_conv_fails;
    if (!jacobian_fresh_) {
      need_jacobian_ = true;
      if (fixed) return;  // a stale Jacobian earns one retry before giving up
    }
    if (fixed) throw_fixed_newton_failure(h);
    h_ = h * newton.step_factor;
    last_rejected_ = true;
  }

  // The adaptive step's error test: accepts the step and sets the next size (true), or rejects
  // it and sets the size of the retry (false).
  bool accept_or_shrink(double h, const NewtonResult& newton) {
    const double err = estimate_error(h);
    // Fewer Newton iterations allow a bolder step (Hairer & Wanner's fac).
    const double safety = opt_.radau5.safety_factor;
    const int max_newton = opt_.radau5.max_newton_iters;
    const double fac =
        std::min(safety, safety * (1 + 2 * max_newton) / (newton.iterations + 2 * max_newton));
    double quot = std::clamp(std::pow(err, 0.25) / fac, 1.0 / kMaxGrowth, kMaxShrink);
    double h_new = h / quot;
    if (err >= 1.0) {
      ++stats_.error_test_fails;
      h_ = first_step_ ? 0.1 * h : h_new;
      last_rejected_ = true;
      if (!jacobian_fresh_) need_jacobian_ = true;
      return false;
    }
    if (!first_step_) {
      // Gustafsson's predictive controller: uses the previous accepted step and error to
      // damp the oscillation of the elementary controller on stiff problems.
      double facgus = (h_accepted_ / h) * std::pow(err * err / err_accepted_, 0.25) / safety;
      facgus = std::clamp(facgus, 1.0 / kMaxGrowth, kMaxShrink);
      quot = std::max(quot, facgus);
      h_new = h / quot;
    }
    h_accepted_ = h;
    err_accepted_ = std::max(1e-2, err);
    if (last_rejected_) h_new = std::min(h_new, h);
    accept(h);
    need_jacobian_ = theta_ > kKeepJacobianTheta;
    const double ratio = h_new / h;
    if (!need_jacobian_ && ratio >= kKeepStepLow && ratio <= kKeepStepHigh) h_new = h;
    if (opt_.max_step_s > 0.0) h_new = std::min(h_new, opt_.max_step_s);
    h_ = h_new;
    return true;
  }

  // Never step past the stop time, and do not leave a sliver before it.
  double limit_step(double h) const {
    if (opt_.max_step_s > 0.0 && opt_.fixed_step_s <= 0.0) h = std::min(h, opt_.max_step_s);
    if (!has_stop()) return h;
    const double remaining = stop_time() - t_;
    const double slack = opt_.fixed_step_s > 0.0 ? 1e-8 : 0.05;
    return remaining <= h * (1.0 + slack) ? remaining : h;
  }

  void accept(double h) {
    ++stats_.steps;
    dense_.set(t_, h, y_, z1_, z2_, z3_);
    const bool at_stop = has_stop() && h == stop_time() - t_;
    t_ = at_stop ? stop_time() : t_ + h;
    y_ += z3_;  // stiffly accurate: the last stage is the step's result
    eval_rhs(t_, y_, f0_, "right-hand side at the accepted state");
    first_step_ = false;
    last_rejected_ = false;
    jacobian_fresh_ = false;
  }

  [[noreturn]] void throw_fixed_newton_failure(double h) const {
    throw error("Newton iteration failed to converge at t = " + fmt(t_) +
                " with fixed step h = " + fmt(h) + " (reduce IntegratorOptions::fixed_step_s)");
  }

  // ---- Jacobian and factorization ------------------------------------------------------------

  void evaluate_jacobian() {
    ++stats_.jac_evals;
    if (opt_.jacobian == JacobianKind::ad && sys_.jacobian) {
      jac_.setZero();
      const int flag = sys_.jacobian(t_, std::span<const double>(y_.data(), n_), jac_);
      if (flag != 0 || !jac_.allFinite()) {
        throw SolverError(
            "radau5: Jacobian evaluation failed at t = " + fmt(t_) +
            (flag != 0 ? " (status " + std::to_string(flag) + ")" : " (non-finite entry)"));
      }
    } else {
      // Forward differences with Hairer & Wanner's increment sqrt(eps * max(1e-5, |y_j|)).
      Eigen::VectorXd yp = y_;
      for (int j = 0; j < n_; ++j) {
        const double delta = std::sqrt(kEps * std::max(1e-5, std::abs(y_[j])));
        yp[j] = y_[j] + delta;
        eval_rhs(t_, yp, tmp_, "right-hand side for the finite-difference Jacobian");
        jac_.col(j) = (tmp_ - f0_) / delta;
        yp[j] = y_[j];
      }
    }
    need_jacobian_ = false;
    jacobian_fresh_ = true;
    factored_h_ = 0.0;
  }

  bool factor(double h) {
    ++stats_.linear_setups;
    const std::complex<double> eta(tab_.alpha / h, tab_.beta / h);
    if (!linear_->factor(jac_, tab_.gamma / h, eta)) {
      factored_h_ = 0.0;
      return false;
    }
    factored_h_ = h;
    return true;
  }

  // ---- simplified Newton on the stage system ------------------------------------------------

  // The starting stages (from the last collocation polynomial when there is one), their
  // transformed w, and the error scale of this step.
  void predict_stages(double h) {
    const auto& c = tab_.c;
    if (dense_.valid() && !first_step_) {
      // Predict the stages by extrapolating the previous collocation polynomial.
      for (int i = 0; i < 3; ++i) {
        Eigen::VectorXd& z = i == 0 ? z1_ : (i == 1 ? z2_ : z3_);
        dense_.evaluate(t_ + c[i] * h, z);
        z -= y_;
      }
    } else {
      z1_.setZero();
      z2_.setZero();
      z3_.setZero();
    }
    transform(tab_.t_inv, z1_, z2_, z3_, w1_, w2_, w3_);
    for (int i = 0; i < n_; ++i) scale_[i] = atol_ + rtol_ * std::abs(y_[i]);
  }

  // The scaled RMS norm of one Newton increment over the three stages.
  double increment_norm(const Eigen::VectorXd& r1, const Eigen::VectorXcd& r23) const {
    double sum = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double a = r1[i] / scale_[i], b = r23[i].real() / scale_[i],
                   d = r23[i].imag() / scale_[i];
      sum += a * a + b * b + d * d;
    }
    return std::sqrt(sum / (3.0 * n_));
  }

  // After iteration it >= 2: updates the contraction rate theta_ and faccon_; a result when the
  // iteration diverges or will not converge within the iterations left.
  std::optional<NewtonResult> contraction_check(int it, double dyno, double dyno_old,
                                                double& theta_q_old, bool fixed) {
    const int max_newton = opt_.radau5.max_newton_iters;
    const double theta_q = dyno / dyno_old;
    theta_ = it == 2 ? theta_q : std::sqrt(theta_q * theta_q_old);
    theta_q_old = theta_q;
    if (theta_ >= 0.99) return NewtonResult{false, it, 0.5};
    faccon_ = theta_ / (1.0 - theta_);
    // Predicted error after the remaining iterations; give up early if it will not do.
    const double predicted = faccon_ * dyno * std::pow(theta_, max_newton - 1 - it) / newton_tol_;
    if (predicted >= 1.0 && !fixed) {
      const double q = std::clamp(predicted, 1e-4, 20.0);
      return NewtonResult{false, it, 0.8 * std::pow(q, -1.0 / (4.0 + max_newton - 1 - it))};
    }
    return std::nullopt;
  }

  NewtonResult solve_stages(double h) {
    predict_stages(h);
    faccon_ = std::pow(std::max(faccon_, kEps), 0.8);
    theta_ = 1.0;
    double dyno_old = 0.0, theta_q_old = 1.0;
    const double gh = tab_.gamma / h, ah = tab_.alpha / h, bh = tab_.beta / h;
    Eigen::VectorXd r1(n_);
    Eigen::VectorXcd r23(n_);
    const bool fixed = opt_.fixed_step_s > 0.0;
    const int max_newton = opt_.radau5.max_newton_iters;
    const int max_iter = fixed ? opt_.radau5.max_newton_iters_fixed_step : max_newton;
    for (int it = 1; it <= max_iter; ++it) {
      if (!stage_rhs(h)) return {false, it, 0.5};
      transform(tab_.t_inv, f1_, f2_, f3_, r1, tmp_, g3_);
      r1 -= gh * w1_;
      for (int i = 0; i < n_; ++i) {
        r23[i] = {tmp_[i] - (ah * w2_[i] - bh * w3_[i]), g3_[i] - (bh * w2_[i] + ah * w3_[i])};
      }
      linear_->solve_real(r1);
      linear_->solve_complex(r23);
      ++stats_.linear_solves;
      ++stats_.newton_iters;

      const double dyno = increment_norm(r1, r23);
      if (!std::isfinite(dyno)) return {false, it, 0.5};
      if (it > 1) {
        if (auto gave_up = contraction_check(it, dyno, dyno_old, theta_q_old, fixed)) {
          return *gave_up;
        }
      }
      dyno_old = std::max(dyno, kEps);
      w1_ += r1;
      w2_ += r23.real();
      w3_ += r23.imag();
      transform(tab_.t, w1_, w2_, w3_, z1_, z2_, z3_);
      if (faccon_ * dyno <= newton_tol_) return {true, it, 1.0};
    }
    return {false, max_iter, 0.5};
  }

  // F_i = f(t + c_i h, y + z_i); false on a recoverable failure or a non-finite value.
  bool stage_rhs(double h) {
    const auto& c = tab_.c;
    const Eigen::VectorXd* z[3] = {&z1_, &z2_, &z3_};
    Eigen::VectorXd* f[3] = {&f1_, &f2_, &f3_};
    for (int i = 0; i < 3; ++i) {
      tmp_ = y_ + *z[i];
      const double t = t_ + c[i] * h;
      const int flag = call_rhs(t, tmp_, *f[i]);
      if (flag < 0) throw rhs_failure(t, flag);
      if (flag > 0 || !f[i]->allFinite()) return false;
    }
    return true;
  }

  // (out_k) = sum_i m(k, i) (in_i), block-wise on n-vectors.
  static void transform(const Eigen::Matrix3d& m, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& b, const Eigen::VectorXd& c, Eigen::VectorXd& x,
                        Eigen::VectorXd& y, Eigen::VectorXd& z) {
    x = m(0, 0) * a + m(0, 1) * b + m(0, 2) * c;
    y = m(1, 0) * a + m(1, 1) * b + m(1, 2) * c;
    z = m(2, 0) * a + m(2, 1) * b + m(2, 2) * c;
  }

  // ---- error estimate ------------------------------------------------------------------------

  double estimate_error(double h) {
    const auto& dd = tab_.dd;
    const Eigen::VectorXd combo = (dd[0] * z1_ + dd[1] * z2_ + dd[2] * z3_) / h;
    for (int i = 0; i < n_; ++i) {
      scale_[i] = atol_ + rtol_ * std::max(std::abs(y_[i]), std::abs(y_[i] + z3_[i]));
    }
    Eigen::VectorXd err = f0_ + combo;
    linear_->solve_real(err);
    ++stats_.linear_solves;
    double e = std::max(rms(err), 1e-10);
    if (e >= 1.0 && (first_step_ || last_rejected_)) {
      // The filtered estimate can still be large for very stiff components at a step's start;
      // one more filtering with f evaluated at the corrected point repairs that.
      tmp_ = y_ + err;
      const int flag = call_rhs(t_, tmp_, f1_);
      if (flag < 0) throw rhs_failure(t_, flag);
      if (flag > 0 || !f1_.allFinite()) return 1e10;
      err = f1_ + combo;
      linear_->solve_real(err);
      ++stats_.linear_solves;
      e = std::max(rms(err), 1e-10);
    }
    return e;
  }

  double rms(const Eigen::VectorXd& v) const {
    return std::sqrt((v.array() / scale_.array()).square().sum() / n_);
  }

  // The standard starting step for order 5.
  double initial_step() {
    for (int i = 0; i < n_; ++i) scale_[i] = atol_ + rtol_ * std::abs(y_[i]);
    return starting_step(f0_, scale_, 5);
  }

  const Tableau& tab_;
  double rtol_ = 0.0, atol_ = 0.0, newton_tol_ = 0.0;
  std::unique_ptr<StageLinearSolver> linear_;

  double h_ = 0.0;  // next step to try
  Eigen::VectorXd f0_;
  Eigen::MatrixXd jac_;
  Eigen::VectorXd z1_, z2_, z3_, w1_, w2_, w3_, f1_, f2_, f3_, g3_, scale_, tmp_;
  CollocationPolynomial dense_;

  bool first_step_ = true, last_rejected_ = false;
  bool need_jacobian_ = true, jacobian_fresh_ = false;
  double factored_h_ = 0.0;
  double faccon_ = 1.0, theta_ = 1.0;
  double h_accepted_ = 0.0, err_accepted_ = 1e-2;
};

}  // namespace

std::unique_ptr<Integrator> make_radau5_integrator(const IntegratorOptions& options,
                                                   const OdeSystem& system) {
  return std::make_unique<Radau5Integrator>(options, system);
}

}  // namespace gnomon::solvers
