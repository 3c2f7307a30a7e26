// ARKODE adapters: ERKStep for arkode-erk, ARKStep (implicit part only, ESDIRK table, Newton)
// for arkode-esdirk. Both follow the ARKODE user guide's skeleton: create, user data,
// tolerances, table, linear solver and Jacobian (ARKStep), interpolant, step controls, root
// functions, then Evolve in a loop; ReInit at discontinuities; statistics; free.
#include <arkode/arkode.h>
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "solvers/adapters.hpp"
#include "solvers/butcher_tables.hpp"
#include "solvers/sundials_adapter.hpp"

namespace gnomon::solvers {

namespace {

struct TableDeleter {
  void operator()(ARKodeButcherTable b) const { ARKodeButcherTable_Free(b); }
};
using Table = std::unique_ptr<std::remove_pointer_t<ARKodeButcherTable>, TableDeleter>;

// By ID: ARKODE's loaders by name print to stderr on an unknown one (butcher_tables.hpp).
Table load_table(const IntegratorOptions& options) {
  return Table(load_butcher_table(options.method, options.arkode.table));
}

// What ERKStep and ARKStep share beyond sundials::Adapter: the state vector and the table.
class ArkodeAdapter : public sundials::Adapter {
 public:
  ArkodeAdapter(const IntegratorOptions& options, const OdeSystem& system,
                sundials::FlagNameFn flag_name)
      : Adapter(options, system, flag_name, ARK_ROOT_RETURN),
        y_(system.size, ctx_.get()),
        dense_(system.size, ctx_.get()),
        table_(load_table(options)) {}

 protected:
  void load_state(double, std::span<const double> y) override { sundials::copy(y, y_.get()); }

  void read_state(std::span<double> y) const override {
    const auto state = y_.span();
    std::copy(state.begin(), state.end(), y.begin());
  }

  // The interpolated state at t (the stepper's GetDky) into `out`.
  virtual void dky(double t, N_Vector out) = 0;

  void interpolate(double t, std::span<double> y) override {
    dky(t, dense_.get());
    const auto state = dense_.span();
    std::copy(state.begin(), state.end(), y.begin());
  }

  sundials::Vector y_;
  sundials::Vector dense_;  // interpolate()'s result, apart from the solver's state y_
  Table table_;
};

class ErkIntegrator final : public ArkodeAdapter {
 public:
  ErkIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : ArkodeAdapter(options, system, ERKStepGetReturnFlagName) {}
  ~ErkIntegrator() override {
    if (mem_) ERKStepFree(&mem_);
  }

 private:
  void create(double t0) override {
    mem_ = ERKStepCreate(sundials::ode_rhs, t0, y_.get(), ctx_.get());
    sundials::check_not_null(mem_, "ERKStepCreate", name_);
    ok(ERKStepSetErrHandlerFn(mem_, sundials::capture_error, &callbacks_.diagnostics()),
       "ERKStepSetErrHandlerFn", t0);
    ok(ERKStepSetUserData(mem_, &callbacks_), "ERKStepSetUserData", t0);
    ok(ERKStepSStolerances(mem_, options().rtol, options().atol), "ERKStepSStolerances", t0);
    ok(ERKStepSetTable(mem_, table_.get()), "ERKStepSetTable", t0);
    // Hermite of the highest degree ARKODE offers: outputs and root locations between steps
    // then keep close to the method's own accuracy.
    ok(ERKStepSetInterpolantType(mem_, ARK_INTERP_HERMITE), "ERKStepSetInterpolantType", t0);
    ok(ERKStepSetInterpolantDegree(mem_, ARK_INTERP_MAX_DEGREE), "ERKStepSetInterpolantDegree", t0);
    if (options().fixed_step_s > 0.0) {
      ok(ERKStepSetFixedStep(mem_, options().fixed_step_s), "ERKStepSetFixedStep", t0);
    }
    ok(ERKStepSetMaxNumSteps(mem_, options().max_steps), "ERKStepSetMaxNumSteps", t0);
    if (options().max_step_s > 0.0) {
      ok(ERKStepSetMaxStep(mem_, options().max_step_s), "ERKStepSetMaxStep", t0);
    }
    arm_roots(t0);
  }

  void arm_roots(double t) {
    if (!has_roots()) return;
    ok(ERKStepRootInit(mem_, static_cast<int>(callbacks_.system().num_roots), sundials::ode_roots),
       "ERKStepRootInit", t);
    std::vector<int> dir = root_directions();
    ok(ERKStepSetRootDirection(mem_, dir.data()), "ERKStepSetRootDirection", t);
    // A root identically zero at a restart is expected (the event just fired).
    ok(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn", t);
  }

  int solve(double tout, double* t_reached) override {
    const int flag = ERKStepEvolve(mem_, tout, y_.get(), t_reached, ARK_NORMAL);
    ok(flag, "ERKStepEvolve", *t_reached);
    return flag;
  }

  int solve_one_step(double t_stop, double* t_reached) override {
    const int flag = ERKStepEvolve(mem_, t_stop, y_.get(), t_reached, ARK_ONE_STEP);
    ok(flag, "ERKStepEvolve", *t_reached);
    return flag;
  }

  void dky(double t, N_Vector out) override {
    ok(ERKStepGetDky(mem_, t, 0, out), "ERKStepGetDky", t);
  }

  void root_info(int* roots) override {
    ok(ERKStepGetRootInfo(mem_, roots), "ERKStepGetRootInfo", current_time());
  }

  void apply_stop_time(double t_stop) override {
    ok(ERKStepSetStopTime(mem_, t_stop), "ERKStepSetStopTime", current_time());
  }

  void restart(double t) override {
    ok(ERKStepReInit(mem_, sundials::ode_rhs, t, y_.get()), "ERKStepReInit", t);
    arm_roots(t);
  }

  IntegratorStats counters() const override {
    IntegratorStats s;
    long v = 0;
    auto get = [&](int flag) { return flag == ARK_SUCCESS ? v : 0L; };
    s.steps = get(ERKStepGetNumSteps(mem_, &v));
    s.error_test_fails = get(ERKStepGetNumErrTestFails(mem_, &v));
    return s;
  }
};

class EsdirkIntegrator final : public ArkodeAdapter {
 public:
  EsdirkIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : ArkodeAdapter(options, system, ARKStepGetReturnFlagName) {}
  ~EsdirkIntegrator() override {
    if (mem_) ARKStepFree(&mem_);
  }

 private:
  void create(double t0) override {
    const ArkodeOptions& ark = options().arkode;
    // The whole right-hand side is the implicit part: no explicit fe.
    mem_ = ARKStepCreate(nullptr, sundials::ode_rhs, t0, y_.get(), ctx_.get());
    sundials::check_not_null(mem_, "ARKStepCreate", name_);
    ok(ARKStepSetErrHandlerFn(mem_, sundials::capture_error, &callbacks_.diagnostics()),
       "ARKStepSetErrHandlerFn", t0);
    ok(ARKStepSetUserData(mem_, &callbacks_), "ARKStepSetUserData", t0);
    ok(ARKStepSStolerances(mem_, options().rtol, options().atol), "ARKStepSStolerances", t0);
    ok(ARKStepSetTables(mem_, table_->q, table_->p, table_.get(), nullptr), "ARKStepSetTables", t0);
    linear_ = sundials::make_linear_system(options().linear_solver, callbacks_.pattern(), y_.get(),
                                           ctx_.get(), name_);
    ok(ARKStepSetLinearSolver(mem_, linear_.solver, linear_.matrix), "ARKStepSetLinearSolver", t0);
    // No Jacobian function = ARKODE's internal dense difference quotient.
    ok(ARKStepSetJacFn(mem_, callbacks_.provides_jacobian() ? sundials::ode_jacobian : nullptr),
       "ARKStepSetJacFn", t0);
    // ARKODE 6.4 carries the Newton convergence-rate estimate from one stage to the next, so
    // with an iteration matrix built for an older gamma the first correction can pass the test
    // while still off by ~dgamma/gamma: at rtol 1e-10 that left 1e-5 errors on a scalar linear
    // ODE. Re-forming I - gamma J every step (cheap at our sizes) removes the stale gamma.
    ok(ARKStepSetLSetupFrequency(mem_, ark.linear_setup_frequency), "ARKStepSetLSetupFrequency",
       t0);
    // The default of 3 Newton iterations per stage is too few for the F-16's high-gain
    // autopilot near its saturations: on case 16 it failed 32 000 times and took 61 000 steps;
    // with 6, 436 failures and 9 500 steps, and the same trajectory.
    ok(ARKStepSetMaxNonlinIters(mem_, ark.max_nonlinear_iters), "ARKStepSetMaxNonlinIters", t0);
    // Converge the stage equations well below the error test (default coefficient 0.1), so the
    // trajectory does not depend on how the Jacobian was made: AD and FD runs of case 3 then
    // agree to 1e-8 instead of 3e-8.
    ok(ARKStepSetNonlinConvCoef(mem_, ark.nonlinear_conv_coef), "ARKStepSetNonlinConvCoef", t0);
    ok(ARKStepSetInterpolantType(mem_, ARK_INTERP_HERMITE), "ARKStepSetInterpolantType", t0);
    ok(ARKStepSetInterpolantDegree(mem_, ARK_INTERP_MAX_DEGREE), "ARKStepSetInterpolantDegree", t0);
    if (options().fixed_step_s > 0.0) {
      ok(ARKStepSetFixedStep(mem_, options().fixed_step_s), "ARKStepSetFixedStep", t0);
    }
    ok(ARKStepSetMaxNumSteps(mem_, options().max_steps), "ARKStepSetMaxNumSteps", t0);
    if (options().max_step_s > 0.0) {
      ok(ARKStepSetMaxStep(mem_, options().max_step_s), "ARKStepSetMaxStep", t0);
    }
    arm_roots(t0);
  }

  void arm_roots(double t) {
    if (!has_roots()) return;
    ok(ARKStepRootInit(mem_, static_cast<int>(callbacks_.system().num_roots), sundials::ode_roots),
       "ARKStepRootInit", t);
    std::vector<int> dir = root_directions();
    ok(ARKStepSetRootDirection(mem_, dir.data()), "ARKStepSetRootDirection", t);
    ok(ARKStepSetNoInactiveRootWarn(mem_), "ARKStepSetNoInactiveRootWarn", t);
  }

  int solve(double tout, double* t_reached) override {
    const int flag = ARKStepEvolve(mem_, tout, y_.get(), t_reached, ARK_NORMAL);
    ok(flag, "ARKStepEvolve", *t_reached);
    return flag;
  }

  int solve_one_step(double t_stop, double* t_reached) override {
    const int flag = ARKStepEvolve(mem_, t_stop, y_.get(), t_reached, ARK_ONE_STEP);
    ok(flag, "ARKStepEvolve", *t_reached);
    return flag;
  }

  void dky(double t, N_Vector out) override {
    ok(ARKStepGetDky(mem_, t, 0, out), "ARKStepGetDky", t);
  }

  void root_info(int* roots) override {
    ok(ARKStepGetRootInfo(mem_, roots), "ARKStepGetRootInfo", current_time());
  }

  void apply_stop_time(double t_stop) override {
    ok(ARKStepSetStopTime(mem_, t_stop), "ARKStepSetStopTime", current_time());
  }

  void restart(double t) override {
    ok(ARKStepReInit(mem_, nullptr, sundials::ode_rhs, t, y_.get()), "ARKStepReInit", t);
    arm_roots(t);
  }

  IntegratorStats counters() const override {
    IntegratorStats s;
    long v = 0;
    auto get = [&](int flag) { return flag == ARK_SUCCESS ? v : 0L; };
    s.steps = get(ARKStepGetNumSteps(mem_, &v));
    s.jac_evals = get(ARKStepGetNumJacEvals(mem_, &v));
    s.linear_setups = get(ARKStepGetNumLinSolvSetups(mem_, &v));
    s.newton_iters = get(ARKStepGetNumNonlinSolvIters(mem_, &v));
    // Direct solvers do one solve per Newton iteration.
    s.linear_solves = s.newton_iters;
    s.newton_conv_fails = get(ARKStepGetNumNonlinSolvConvFails(mem_, &v));
    s.error_test_fails = get(ARKStepGetNumErrTestFails(mem_, &v));
    return s;
  }

 private:
  sundials::LinearSystem linear_;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode_integrator(const IntegratorOptions& options,
                                                   const OdeSystem& system) {
  const std::string name = method_name(options.method);
  sundials::validate_tolerances(options, name);
  const ArkodeOptions& ark = options.arkode;
  if (ark.linear_setup_frequency < 0 || ark.max_nonlinear_iters <= 0 ||
      !(ark.nonlinear_conv_coef > 0.0)) {
    throw SolverError(name +
                      ": ArkodeOptions needs linear_setup_frequency >= 0, max_nonlinear_iters > 0 "
                      "and nonlinear_conv_coef > 0");
  }
  if (system.size == 0 || !system.rhs) throw SolverError(name + ": empty system (no rhs)");
  switch (options.method) {
    case Method::arkode_erk:
      return std::make_unique<ErkIntegrator>(options, system);
    case Method::arkode_esdirk:
      return std::make_unique<EsdirkIntegrator>(options, system);
    default:
      throw SolverError(name + ": not an ARKODE method");
  }
}

}  // namespace gnomon::solvers
