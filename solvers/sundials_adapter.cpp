#include "solvers/sundials_adapter.hpp"

#include <algorithm>
#include <cmath>

namespace gnomon::solvers::sundials {

Adapter::Adapter(const IntegratorOptions& options, const OdeSystem& system, FlagNameFn flag_name,
                 int root_return)
    : options_(options),
      name_(method_name(options.method)),
      callbacks_(system, options),
      flag_name_(flag_name),
      root_return_(root_return),
      scratch_(system.size) {}

void Adapter::ok(int flag, const char* call, double t) const {
  check(flag, call, name_, t, flag_name_, &callbacks_.diagnostics());
}

void Adapter::require_initialized() const {
  if (!initialized_) throw SolverError(name_ + ": advance called before initialize");
}

bool Adapter::has_roots() const {
  return callbacks_.system().num_roots > 0 && static_cast<bool>(callbacks_.system().roots);
}

std::vector<int> Adapter::root_directions() const {
  const OdeSystem& sys = callbacks_.system();
  std::vector<int> dir(sys.num_roots, 0);
  std::copy_n(sys.root_directions.begin(), std::min(dir.size(), sys.root_directions.size()),
              dir.begin());
  return dir;
}

void Adapter::push_stop_time(double t_stop) {
  apply_stop_time(t_stop);
  stop_applied_ = true;
}

void Adapter::track_current_state() {
  read_state(scratch_);
  max_q_error_ = std::max(max_q_error_, quaternion_norm_error(callbacks_.system(), scratch_));
}

void Adapter::initialize(double t0, std::span<const double> y0) {
  if (initialized_) {
    reinitialize(t0, y0);
    return;
  }
  load_state(t0, y0);
  create(t0);
  initialized_ = true;
  t_ = t0;
  if (t_stop_ < std::numeric_limits<double>::infinity()) push_stop_time(t_stop_);
  track_current_state();
}

void Adapter::reinitialize(double t, std::span<const double> y) {
  if (!initialized_) {
    initialize(t, y);
    return;
  }
  before_restart_ = sum(before_restart_, counters());
  load_state(t, y);
  restart(t);
  t_ = t;
  t_stop_ = std::numeric_limits<double>::infinity();
  if (stop_applied_) push_stop_time(std::numeric_limits<double>::max());
  track_current_state();
}

void Adapter::set_stop_time(double t_stop) {
  t_stop_ = t_stop;
  if (initialized_) push_stop_time(t_stop);
}

double Adapter::target_for(double t_out) const {
  return std::min(t_out, t_stop_);
}

bool Adapter::already_at(double target) const {
  return target - t_ <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_));
}

void Adapter::require_state_size(std::span<const double> y) const {
  if (y.size() != callbacks_.system().size) {
    throw SolverError(name_ + ": output state has the wrong size");
  }
}

AdvanceResult Adapter::integrate(bool integrate_now, double target, std::span<double> y,
                                 int (Adapter::*solve_call)(double, double*)) {
  AdvanceResult result;
  result.roots.assign(callbacks_.system().num_roots, 0);
  if (integrate_now) {
    double t_reached = t_;
    const int flag = (this->*solve_call)(target, &t_reached);
    t_ = t_reached;
    if (flag == root_return_) {
      result.root_found = true;
      root_info(result.roots.data());
    }
  }
  read_state(y);
  max_q_error_ = std::max(max_q_error_, quaternion_norm_error(callbacks_.system(), y));
  result.t = t_;
  return result;
}

AdvanceResult Adapter::advance(double t_out, std::span<double> y) {
  require_initialized();
  require_state_size(y);
  callbacks_.diagnostics().clear();
  const double target = target_for(t_out);
  return integrate(!already_at(target), target, y, &Adapter::solve);
}

AdvanceResult Adapter::step(std::span<double> y) {
  require_initialized();
  if (!(t_stop_ < std::numeric_limits<double>::infinity())) {
    throw SolverError(name_ + ": step() needs a stop time");
  }
  require_state_size(y);
  const bool integrate_now = !at_stop();
  if (integrate_now) callbacks_.diagnostics().clear();
  return integrate(integrate_now, t_stop_, y, &Adapter::solve_one_step);
}

void Adapter::dense_output(double t, std::span<double> y) {
  require_initialized();
  require_state_size(y);
  interpolate(t, y);
  max_q_error_ = std::max(max_q_error_, quaternion_norm_error(callbacks_.system(), y));
}

IntegratorStats Adapter::stats() const {
  IntegratorStats s = sum(before_restart_, initialized_ ? counters() : IntegratorStats{});
  s.rhs_evals = callbacks_.rhs_calls();
  s.root_evals = callbacks_.root_calls();
  s.max_quaternion_norm_error = max_q_error_;
  s.solver_warnings = callbacks_.diagnostics().warnings;
  s.first_solver_warning = callbacks_.diagnostics().first_warning;
  return s;
}

}  // namespace gnomon::solvers::sundials
