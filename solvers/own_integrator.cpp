#include "solvers/own_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gnomon::solvers {

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRootTolerance = 1e-12;  // seconds
}  // namespace

OwnIntegrator::OwnIntegrator(std::string name, const IntegratorOptions& options,
                             const OdeSystem& system)
    : opt_(options), sys_(system), n_(static_cast<int>(system.size)), name_(std::move(name)) {
  if (!sys_.rhs) throw error("the system has no right-hand side");
  if (n_ <= 0) throw error("the system has no states");
  if (!(opt_.rtol > 0.0) || !(opt_.atol >= 0.0)) throw error("rtol must be > 0 and atol >= 0");
  if (sys_.quaternion_offset >= 0 && sys_.quaternion_offset + 4 > n_) {
    throw error("quaternion_offset beyond the state vector");
  }
  y_.resize(n_);
  out_.resize(n_);
  root_state_.resize(n_);
  start_y_.resize(n_);
  start_f_.resize(n_);
  g_cursor_.resize(sys_.num_roots);
  g_end_.resize(sys_.num_roots);
}

std::string OwnIntegrator::fmt(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

void OwnIntegrator::initialize(double t0, std::span<const double> y0) {
  restart(t0, y0);
  initialized_ = true;
}

void OwnIntegrator::reinitialize(double t, std::span<const double> y) {
  has_stop_ = false;
  restart(t, y);
  initialized_ = true;
}

void OwnIntegrator::start(double t, std::span<const double> y) {
  if (y.size() != static_cast<std::size_t>(n_)) throw error("initial state has the wrong size");
  t_ = t;
  t_cursor_ = t;
  for (int i = 0; i < n_; ++i) y_[i] = y[i];
  if (sys_.num_roots > 0) eval_roots(t_, y_, g_cursor_);
}

void OwnIntegrator::set_stop_time(double t_stop) {
  // Behind the last step's end but not behind the last output is fine: the stop is then
  // reached by interpolation and no further step is taken.
  if (t_stop < t_cursor_) {
    throw error("stop time " + fmt(t_stop) + " is behind the current time t = " + fmt(t_cursor_));
  }
  t_stop_ = t_stop;
  has_stop_ = true;
}

void OwnIntegrator::check_call(const char* what, std::span<double> y_out) const {
  if (!initialized_) throw error(std::string(what) + " before initialize()");
  if (y_out.size() != static_cast<std::size_t>(n_)) throw error("output state has the wrong size");
}

AdvanceResult OwnIntegrator::advance(double t_out, std::span<double> y_out) {
  check_call("advance()", y_out);
  if (t_out < t_cursor_) {
    throw error("t_out = " + fmt(t_out) + " is behind the current time t = " + fmt(t_cursor_));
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
      throw error("more than max_steps = " + std::to_string(opt_.max_steps) +
                  " steps before t = " + fmt(t_out) + ", reached t = " + fmt(t_));
    }
    take_step();
  }
}

AdvanceResult OwnIntegrator::step(std::span<double> y_out) {
  check_call("step()", y_out);
  if (!has_stop_) throw error("step() needs a stop time");
  // A root returned inside the last step: search the rest of that step before a new one.
  if (t_cursor_ < t_) return finish_step(y_out);
  if (t_ >= t_stop_) return finish_at(t_stop_, y_out);
  take_step();
  return finish_step(y_out);
}

void OwnIntegrator::dense_output(double t, std::span<double> y_out) {
  if (!initialized_) throw error("dense_output() before initialize()");
  interpolate(t, out_);
  for (int i = 0; i < n_; ++i) y_out[i] = out_[i];
  track_quaternion(y_out);
}

// The first root in (t_cursor_, t_], or the end of the step.
AdvanceResult OwnIntegrator::finish_step(std::span<double> y_out) {
  if (sys_.num_roots > 0) {
    if (auto hit = find_root(t_)) return finish_at_root(*hit, y_out);
  }
  return finish_at(t_, y_out);
}

AdvanceResult OwnIntegrator::finish_at(double t, std::span<double> y_out) {
  interpolate(t, out_);
  for (int i = 0; i < n_; ++i) y_out[i] = out_[i];
  t_cursor_ = t;
  track_quaternion(y_out);
  AdvanceResult r;
  r.t = t;
  r.roots.assign(sys_.num_roots, 0);
  return r;
}

AdvanceResult OwnIntegrator::finish_at_root(const radau5::RootHit& hit, std::span<double> y_out) {
  interpolate(hit.t, out_);
  for (int i = 0; i < n_; ++i) y_out[i] = out_[i];
  t_cursor_ = hit.t;
  for (std::size_t i = 0; i < sys_.num_roots; ++i) g_cursor_[i] = hit.g[i];
  track_quaternion(y_out);
  AdvanceResult r;
  r.t = hit.t;
  r.root_found = true;
  r.roots = hit.crossings;
  return r;
}

void OwnIntegrator::track_quaternion(std::span<const double> y) {
  const int k = sys_.quaternion_offset;
  if (k < 0) return;
  const double norm =
      std::sqrt(y[k] * y[k] + y[k + 1] * y[k + 1] + y[k + 2] * y[k + 2] + y[k + 3] * y[k + 3]);
  stats_.max_quaternion_norm_error =
      std::max(stats_.max_quaternion_norm_error, std::abs(norm - 1.0));
}

// The first root in (t_cursor_, b] on the continuous extension, b within the last step.
std::optional<radau5::RootHit> OwnIntegrator::find_root(double b) {
  interpolate(b, root_state_);
  eval_roots(b, root_state_, g_end_);
  auto g_at = [&](double t, std::span<double> g) {
    interpolate(t, root_state_);
    eval_roots(t, root_state_, g);
  };
  const double tol = std::max(kRootTolerance, 4.0 * kEps * std::abs(b));
  auto hit = radau5::locate_earliest_root(t_cursor_, g_cursor_, b, g_end_, sys_.root_directions,
                                          g_at, tol);
  if (!hit) {
    // Keep the cursor's signs current so a crossing is always measured from the last point
    // inspected, not from where the search once started.
    for (std::size_t i = 0; i < sys_.num_roots; ++i) {
      if (g_end_[i] != 0.0 || g_cursor_[i] == 0.0) g_cursor_[i] = g_end_[i];
    }
  }
  return hit;
}

double OwnIntegrator::starting_step(const Eigen::VectorXd& f0, const Eigen::VectorXd& scale,
                                    int order) {
  const auto rms = [&](const Eigen::VectorXd& v) {
    return std::sqrt((v.array() / scale.array()).square().sum() / n_);
  };
  const double d0 = rms(y_), d1 = rms(f0);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  if (has_stop_) h0 = std::min(h0, t_stop_ - t_);
  if (opt_.max_step_s > 0.0) h0 = std::min(h0, opt_.max_step_s);
  start_y_ = y_ + h0 * f0;
  const int flag = call_rhs(t_ + h0, start_y_, start_f_);
  if (flag != 0 || !start_f_.allFinite()) return h0 * 1e-3;
  start_f_ -= f0;
  const double d2 = rms(start_f_) / h0;
  const double dmax = std::max(d1, d2);
  const double h1 =
      dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / (order + 1.0));
  return std::min(100.0 * h0, h1);
}

int OwnIntegrator::call_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
  ++stats_.rhs_evals;
  try {
    return sys_.rhs(t, std::span<const double>(y.data(), n_), std::span<double>(f.data(), n_));
  } catch (const SolverError&) {
    throw;
  } catch (const std::exception& e) {
    throw error("right-hand side threw at t = " + fmt(t) + ": " + e.what());
  }
}

SolverError OwnIntegrator::rhs_failure(double t, int flag) const {
  return error("right-hand side failed at t = " + fmt(t) + " (status " + std::to_string(flag) +
               ")");
}

void OwnIntegrator::eval_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f,
                             const char* what) {
  const int flag = call_rhs(t, y, f);
  if (flag != 0) throw rhs_failure(t, flag);
  if (!f.allFinite()) throw error(std::string(what) + " is not finite at t = " + fmt(t));
}

void OwnIntegrator::eval_roots(double t, const Eigen::VectorXd& y, std::span<double> g) {
  ++stats_.root_evals;
  int flag = 0;
  try {
    flag = sys_.roots(t, std::span<const double>(y.data(), n_), g);
  } catch (const std::exception& e) {
    throw error("root function threw at t = " + fmt(t) + ": " + e.what());
  }
  if (flag != 0) {
    throw error("root function failed at t = " + fmt(t) + " (status " + std::to_string(flag) + ")");
  }
}

}  // namespace gnomon::solvers
