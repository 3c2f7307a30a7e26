#pragma once
// The run-time bookkeeping every SUNDIALS adapter (CVODE, ARKODE's two steppers, IDA) shares,
// so that each family file holds only its own calls:
// - counters summed across ReInit (SUNDIALS zeroes them there),
// - the stop time, its re-application after create and its "clearing" at a restart (SUNDIALS 6.4
//   has no ClearStopTime: a stop at DBL_MAX is the same as none),
// - max |norm(q) - 1| at every returned state,
// - the warnings the error handler counted,
// - the "already there" shortcut and the root report of advance().
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "solvers/integrator.hpp"
#include "solvers/sundials_common.hpp"

namespace gnomon::solvers::sundials {

class Adapter : public Integrator {
 public:
  // flag_name: CVodeGetReturnFlagName or a sibling; root_return: the solve flag that means
  // "stopped at a root" (CV_ROOT_RETURN, ARK_ROOT_RETURN, IDA_ROOT_RETURN).
  Adapter(const IntegratorOptions& options, const OdeSystem& system, FlagNameFn flag_name,
          int root_return);

  std::string name() const final { return name_; }
  void initialize(double t0, std::span<const double> y0) final;
  AdvanceResult advance(double t_out, std::span<double> y) final;
  AdvanceResult step(std::span<double> y) final;
  void dense_output(double t, std::span<double> y) final;
  void set_stop_time(double t_stop) final;
  void reinitialize(double t, std::span<const double> y) final;
  IntegratorStats stats() const final;

 protected:
  // ---- what each family supplies ----
  // The user's state y at t into the family's own vectors.
  virtual void load_state(double t, std::span<const double> y) = 0;
  // The family's current state, as the user's y.
  virtual void read_state(std::span<double> y) const = 0;
  // Creates the solver memory at t0 from the loaded state, root functions included.
  virtual void create(double t0) = 0;
  // ReInit at t from the loaded state (and re-arms roots if the family needs it).
  virtual void restart(double t) = 0;
  virtual void apply_stop_time(double t_stop) = 0;
  // One solver call towards target; checks its flag (ok()) and returns it.
  virtual int solve(double target, double* t_reached) = 0;
  virtual void root_info(int* roots) = 0;
  // One internal step (ONE_STEP) towards tout = the stop time, so the solver sizes its first
  // step from the stop time only; checks its flag and returns it.
  virtual int solve_one_step(double t_stop, double* t_reached) = 0;
  // The interpolated state at t (GetDky), as the user's y, apart from the solver's own state.
  virtual void interpolate(double t, std::span<double> y) = 0;
  // Whether step() has nothing left to do (IDA at its stop time).
  virtual bool at_stop() const { return false; }
  // The solver's own counters since the last ReInit.
  virtual IntegratorStats counters() const = 0;
  // The time advance() integrates to for a requested t_out, and whether the solver stands
  // there already. Default (CVODE, ARKODE): never past the stop time, which they refuse as a
  // tout, and "there" within roundoff, where they would reject the tout as ill-posed.
  virtual double target_for(double t_out) const;
  virtual bool already_at(double target) const;

  // SolverError "<name>: <call> failed at t = ..." for a negative flag.
  void ok(int flag, const char* call, double t) const;
  void require_initialized() const;

  const IntegratorOptions& options() const { return options_; }
  double current_time() const { return t_; }
  double stop_time() const { return t_stop_; }  // +inf: none
  bool has_roots() const;
  // Per root function: +1 rising only, -1 falling only, 0 both.
  std::vector<int> root_directions() const;

  IntegratorOptions options_;
  std::string name_;
  Context ctx_;  // declared before everything that uses it, so destroyed last
  OdeCallbacks callbacks_;
  void* mem_ = nullptr;  // freed by the family's destructor, with the family's Free

 private:
  void push_stop_time(double t_stop);
  void track_current_state();
  void require_state_size(std::span<const double> y) const;
  // Integrates with `solve_call` (solve or solve_one_step, to `target`) and reports: the roots
  // found, the state at the time reached, the quaternion-norm check.
  AdvanceResult integrate(bool integrate_now, double target, std::span<double> y,
                          int (Adapter::*solve_call)(double, double*));

  FlagNameFn flag_name_;
  int root_return_;
  bool initialized_ = false;
  bool stop_applied_ = false;
  double t_ = 0.0;
  double t_stop_ = std::numeric_limits<double>::infinity();
  IntegratorStats before_restart_;
  double max_q_error_ = 0.0;
  std::vector<double> scratch_;
};

}  // namespace gnomon::solvers::sundials
