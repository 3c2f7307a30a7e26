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
// elementary controller. Output between steps and root finding use the cubic Hermite
// interpolant through both ends of the step (order 4: the registry says below_step_order).
// arkode_butcher.h uses FILE without including its header.
#include <cstdio>

#include <arkode/arkode_butcher_erk.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/adapters.hpp"
#include "solvers/radau5_roots.hpp"

namespace gnomon::solvers {
namespace {

constexpr const char* kDefaultTable = "ARKODE_DORMAND_PRINCE_7_4_5";
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRootTolerance = 1e-12;  // seconds
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.2;
// A fixed-step grid point this close to the stop time (relative to h) is the stop time: the
// stop is reached without a sliver of a step after it.
constexpr double kGridSnap = 1e-8;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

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
  const std::string name = chosen.empty() ? kDefaultTable : chosen;
  ARKodeButcherTable raw = ARKodeButcherTable_LoadERKByName(name.c_str());
  if (raw == nullptr) {
    throw SolverError("erk-compensated: unknown explicit Butcher table '" + name +
                      "'; valid names are the ARKODE_* entries of ARKODE_ERKTableID in "
                      "arkode/arkode_butcher_erk.h (default " +
                      kDefaultTable + ")");
  }
  ButcherTable t;
  t.name = name;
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

class ErkCompensatedIntegrator final : public Integrator {
 public:
  ErkCompensatedIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : opt_(options),
        sys_(system),
        n_(static_cast<int>(system.size)),
        fixed_(options.fixed_step_s > 0.0),
        tab_(load_table(options.arkode.table)) {
    if (!sys_.rhs) throw SolverError("erk-compensated: the system has no right-hand side");
    if (n_ <= 0) throw SolverError("erk-compensated: the system has no states");
    if (!(opt_.rtol > 0.0) || !(opt_.atol >= 0.0)) {
      throw SolverError("erk-compensated: rtol must be > 0 and atol >= 0");
    }
    if (!fixed_ && tab_.embedding_order == 0) {
      throw SolverError("erk-compensated: table '" + tab_.name +
                        "' has no embedded method for an adaptive step; give a fixed step "
                        "(IntegratorOptions::fixed_step_s) or a table with an embedding");
    }
    if (sys_.quaternion_offset >= 0 && sys_.quaternion_offset + 4 > n_) {
      throw SolverError("erk-compensated: quaternion_offset beyond the state vector");
    }
    for (auto* v : {&y_, &compensation_, &f0_, &y_prev_, &f_prev_, &stage_, &increment_, &tmp_,
                    &f_third_, &f_two_thirds_, &inner_}) {
      v->resize(n_);
    }
    k_.resize(n_, tab_.stages);
    g_cursor_.resize(sys_.num_roots);
    g_end_.resize(sys_.num_roots);
  }

  std::string name() const override { return "erk-compensated"; }

  void initialize(double t0, std::span<const double> y0) override { restart(t0, y0); }

  void reinitialize(double t, std::span<const double> y) override {
    has_stop_ = false;
    restart(t, y);
  }

  void set_stop_time(double t_stop) override {
    if (t_stop < t_cursor_) {
      throw SolverError("erk-compensated: stop time " + fmt(t_stop) +
                        " is behind the current time t = " + fmt(t_cursor_));
    }
    t_stop_ = t_stop;
    has_stop_ = true;
  }

  IntegratorStats stats() const override { return stats_; }

  AdvanceResult advance(double t_out, std::span<double> y_out) override {
    check_call("advance()", y_out);
    if (t_out < t_cursor_) {
      throw SolverError("erk-compensated: t_out = " + fmt(t_out) +
                        " is behind the current time t = " + fmt(t_cursor_));
    }
    const double target = has_stop_ ? std::min(t_out, t_stop_) : t_out;
    long steps = 0;
    for (;;) {
      const double b = std::min(t_, target);
      if (sys_.num_roots > 0 && b > t_cursor_) {
        if (auto hit = find_root(b)) return finish_at_root(*hit, y_out);
      }
      t_cursor_ = std::max(t_cursor_, b);
      if (t_ >= target) return finish_at(target, y_out);
      if (++steps > opt_.max_steps) {
        throw SolverError(
            "erk-compensated: more than max_steps = " + std::to_string(opt_.max_steps) +
            " steps before t = " + fmt(t_out) + ", reached t = " + fmt(t_));
      }
      take_step();
    }
  }

  AdvanceResult step(std::span<double> y_out) override {
    check_call("step()", y_out);
    if (!has_stop_) throw SolverError("erk-compensated: step() needs a stop time");
    if (t_cursor_ < t_) return finish_step(y_out);  // search the rest of a step cut by a root
    if (t_ >= t_stop_) return finish_at(t_stop_, y_out);
    take_step();
    return finish_step(y_out);
  }

  void dense_output(double t, std::span<double> y_out) override {
    if (!initialized_) throw SolverError("erk-compensated: dense_output() before initialize()");
    interpolate(t, tmp_);
    for (int i = 0; i < n_; ++i) y_out[i] = tmp_[i];
    track_quaternion(y_out);
  }

 private:
  void check_call(const char* what, std::span<double> y_out) const {
    if (!initialized_) {
      throw SolverError(std::string("erk-compensated: ") + what + " before initialize()");
    }
    if (y_out.size() != static_cast<std::size_t>(n_)) {
      throw SolverError("erk-compensated: output state has the wrong size");
    }
  }

  void restart(double t, std::span<const double> y) {
    if (y.size() != static_cast<std::size_t>(n_)) {
      throw SolverError("erk-compensated: initial state has the wrong size");
    }
    t_ = t;
    t_cursor_ = t;
    t_prev_ = t;
    grid_origin_ = t;
    grid_index_ = 1;
    for (int i = 0; i < n_; ++i) y_[i] = y[i];
    compensation_.setZero();
    has_previous_ = false;
    eval_rhs(t_, y_, f0_, "right-hand side at the initial state");
    h_ = fixed_ ? opt_.fixed_step_s : initial_step();
    if (sys_.num_roots > 0) eval_roots(t_, y_, g_cursor_);
    initialized_ = true;
  }

  // ---- output -------------------------------------------------------------------------------

  // Between the ends of the last step: the quintic Hermite interpolant through the values at
  // both ends and the derivatives at s = 0, 1/3, 2/3 and 1 (s = (t - t_prev) / h). The two
  // inner derivatives are f at the cubic Hermite interpolant, evaluated once per step and only
  // when a time inside it is asked for: their O(h^4) error enters multiplied by h, so the
  // interpolant is O(h^5), where the cubic alone is O(h^4). Exact at both ends.
  void interpolate(double t, Eigen::VectorXd& out) {
    if (t == t_ || !has_previous_) {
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
    const Eigen::Matrix<double, 1, 6> w = powers * quintic_inverse_;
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

  AdvanceResult finish_step(std::span<double> y_out) {
    if (sys_.num_roots > 0) {
      if (auto hit = find_root(t_)) return finish_at_root(*hit, y_out);
    }
    return finish_at(t_, y_out);
  }

  AdvanceResult finish_at(double t, std::span<double> y_out) {
    interpolate(t, tmp_);
    for (int i = 0; i < n_; ++i) y_out[i] = tmp_[i];
    t_cursor_ = t;
    track_quaternion(y_out);
    AdvanceResult r;
    r.t = t;
    r.roots.assign(sys_.num_roots, 0);
    return r;
  }

  AdvanceResult finish_at_root(const radau5::RootHit& hit, std::span<double> y_out) {
    interpolate(hit.t, tmp_);
    for (int i = 0; i < n_; ++i) y_out[i] = tmp_[i];
    t_cursor_ = hit.t;
    for (std::size_t i = 0; i < sys_.num_roots; ++i) g_cursor_[i] = hit.g[i];
    track_quaternion(y_out);
    AdvanceResult r;
    r.t = hit.t;
    r.root_found = true;
    r.roots = hit.crossings;
    return r;
  }

  void track_quaternion(std::span<const double> y) {
    const int k = sys_.quaternion_offset;
    if (k < 0) return;
    const double norm =
        std::sqrt(y[k] * y[k] + y[k + 1] * y[k + 1] + y[k + 2] * y[k + 2] + y[k + 3] * y[k + 3]);
    stats_.max_quaternion_norm_error =
        std::max(stats_.max_quaternion_norm_error, std::abs(norm - 1.0));
  }

  // The first root in (t_cursor_, b] on the interpolant, b within the last step.
  std::optional<radau5::RootHit> find_root(double b) {
    interpolate(b, stage_);
    eval_roots(b, stage_, g_end_);
    auto g_at = [&](double t, std::span<double> g) {
      interpolate(t, stage_);
      eval_roots(t, stage_, g);
    };
    const double tol = std::max(kRootTolerance, 4.0 * kEps * std::abs(b));
    auto hit = radau5::locate_earliest_root(t_cursor_, g_cursor_, b, g_end_, sys_.root_directions,
                                            g_at, tol);
    if (!hit) {
      for (std::size_t i = 0; i < sys_.num_roots; ++i) {
        if (g_end_[i] != 0.0 || g_cursor_[i] == 0.0) g_cursor_[i] = g_end_[i];
      }
    }
    return hit;
  }

  // ---- stepping -----------------------------------------------------------------------------

  // The end of the next step: the next grid point, or t_ + h_; never past the stop time.
  double next_time() const {
    if (fixed_) {
      const double grid = grid_origin_ + static_cast<double>(grid_index_) * opt_.fixed_step_s;
      if (has_stop_ && grid >= t_stop_ - kGridSnap * opt_.fixed_step_s) return t_stop_;
      return grid;
    }
    double h = h_;
    if (opt_.max_step_s > 0.0) h = std::min(h, opt_.max_step_s);
    if (has_stop_ && t_stop_ - t_ <= 1.05 * h) return t_stop_;
    return t_ + h;
  }

  void take_step() {
    for (;;) {
      const double t_end = next_time();
      const double h = t_end - t_;
      if (h <= 16.0 * kEps * std::max(1.0, std::abs(t_))) {
        throw SolverError("erk-compensated: step size " + fmt(h) + " too small at t = " + fmt(t_));
      }
      if (!evaluate_stages(h)) {
        if (fixed_) {
          throw SolverError("erk-compensated: right-hand side failed (recoverable) at t = " +
                            fmt(t_) + " with fixed step h = " + fmt(h));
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
        const double grid = grid_origin_ + static_cast<double>(grid_index_) * opt_.fixed_step_s;
        if (grid <= t_end + kGridSnap * opt_.fixed_step_s) ++grid_index_;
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
    has_previous_ = true;
    inner_derivatives_ = false;
    eval_rhs(t_, y_, f0_, "right-hand side at the accepted state");
  }

  // Hairer & Wanner's starting step (Solving ODEs I, II.4) for the table's order.
  double initial_step() {
    const auto wrms = [&](const Eigen::VectorXd& v) {
      double sum = 0.0;
      for (int i = 0; i < n_; ++i) {
        const double w = opt_.atol + opt_.rtol * std::abs(y_[i]);
        sum += (v[i] / w) * (v[i] / w);
      }
      return std::sqrt(sum / n_);
    };
    const double d0 = wrms(y_), d1 = wrms(f0_);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    if (has_stop_) h0 = std::min(h0, t_stop_ - t_);
    if (opt_.max_step_s > 0.0) h0 = std::min(h0, opt_.max_step_s);
    stage_ = y_ + h0 * f0_;
    const int flag = call_rhs(t_ + h0, stage_, tmp_);
    if (flag != 0 || !tmp_.allFinite()) return h0 * 1e-3;
    const double d2 = wrms(tmp_ - f0_) / h0;
    const double dmax = std::max(d1, d2);
    const double h1 =
        dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / (tab_.order + 1.0));
    return std::min(100.0 * h0, h1);
  }

  // ---- guarded calls into the system ---------------------------------------------------------

  int call_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    ++stats_.rhs_evals;
    try {
      return sys_.rhs(t, std::span<const double>(y.data(), n_), std::span<double>(f.data(), n_));
    } catch (const SolverError&) {
      throw;
    } catch (const std::exception& e) {
      throw SolverError("erk-compensated: right-hand side threw at t = " + fmt(t) + ": " +
                        e.what());
    }
  }

  static SolverError rhs_failure(double t, int flag) {
    return SolverError("erk-compensated: right-hand side failed at t = " + fmt(t) + " (status " +
                       std::to_string(flag) + ")");
  }

  void eval_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, const char* what) {
    const int flag = call_rhs(t, y, f);
    if (flag != 0) throw rhs_failure(t, flag);
    if (!f.allFinite()) {
      throw SolverError(std::string("erk-compensated: ") + what +
                        " is not finite at t = " + fmt(t));
    }
  }

  void eval_roots(double t, const Eigen::VectorXd& y, std::span<double> g) {
    ++stats_.root_evals;
    int flag = 0;
    try {
      flag = sys_.roots(t, std::span<const double>(y.data(), n_), g);
    } catch (const std::exception& e) {
      throw SolverError("erk-compensated: root function threw at t = " + fmt(t) + ": " + e.what());
    }
    if (flag != 0) {
      throw SolverError("erk-compensated: root function failed at t = " + fmt(t) + " (status " +
                        std::to_string(flag) + ")");
    }
  }

  IntegratorOptions opt_;
  OdeSystem sys_;
  int n_;
  bool fixed_;
  ButcherTable tab_;

  bool initialized_ = false;
  double t_ = 0.0;         // end of the last accepted step
  double t_prev_ = 0.0;    // its start
  double t_cursor_ = 0.0;  // last time returned or searched for roots
  double h_ = 0.0;         // adaptive: the next step to try
  double grid_origin_ = 0.0;
  long grid_index_ = 1;  // fixed: the next grid point is grid_origin_ + grid_index_ h
  bool has_stop_ = false;
  double t_stop_ = 0.0;
  bool has_previous_ = false;
  bool inner_derivatives_ = false;  // f_third_ and f_two_thirds_ are of the last step
  Eigen::VectorXd y_, compensation_, f0_, y_prev_, f_prev_, stage_, increment_, tmp_;
  Eigen::VectorXd f_third_, f_two_thirds_, inner_;
  Eigen::Matrix<double, 6, 6> quintic_inverse_ = make_quintic_inverse();
  Eigen::MatrixXd k_;
  std::vector<double> g_cursor_, g_end_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<Integrator> make_erk_compensated_integrator(const IntegratorOptions& options,
                                                            const OdeSystem& system) {
  return std::make_unique<ErkCompensatedIntegrator>(options, system);
}

}  // namespace gnomon::solvers
