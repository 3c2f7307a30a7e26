// CVODE adapter (cvode-bdf, cvode-adams). The calls follow the CVODE user guide's skeleton:
// create, init, user data, tolerances, linear solver and Jacobian, optional inputs, root
// functions, then CVode() in a loop; ReInit at discontinuities; statistics; free. The
// bookkeeping around them is sundials::Adapter's.
#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>

#include <memory>
#include <string>
#include <vector>

#include "solvers/adapters.hpp"
#include "solvers/sundials_adapter.hpp"

namespace gnomon::solvers {

namespace {

class CvodeIntegrator final : public sundials::Adapter {
 public:
  CvodeIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : Adapter(options, system, CVodeGetReturnFlagName, CV_ROOT_RETURN),
        y_(system.size, ctx_.get()),
        dense_(system.size, ctx_.get()) {}

  ~CvodeIntegrator() override {
    if (mem_) CVodeFree(&mem_);
  }

 private:
  void load_state(double, std::span<const double> y) override { sundials::copy(y, y_.get()); }

  void read_state(std::span<double> y) const override {
    const auto state = y_.span();
    std::copy(state.begin(), state.end(), y.begin());
  }

  void create(double t0) override {
    const IntegratorOptions& o = options();
    const int lmm = o.method == Method::cvode_adams ? CV_ADAMS : CV_BDF;
    mem_ = CVodeCreate(lmm, ctx_.get());
    sundials::check_not_null(mem_, "CVodeCreate", name_);
    // The error handler goes first so that CVodeInit's own complaints are captured too.
    ok(CVodeSetErrHandlerFn(mem_, sundials::capture_error, &callbacks_.diagnostics()),
       "CVodeSetErrHandlerFn", t0);
    ok(CVodeInit(mem_, sundials::ode_rhs, t0, y_.get()), "CVodeInit", t0);
    ok(CVodeSetUserData(mem_, &callbacks_), "CVodeSetUserData", t0);
    ok(CVodeSStolerances(mem_, o.rtol, o.atol), "CVodeSStolerances", t0);

    // Adams also gets Newton on the same linear solver: the check cases are mostly non-stiff,
    // but aerodynamic short-period modes make fixed-point iteration fail to converge at the
    // tight tolerances we run, and one code path keeps the linear solver and Jacobian options
    // meaningful.
    linear_ = sundials::make_linear_system(o.linear_solver, callbacks_.pattern(), y_.get(),
                                           ctx_.get(), name_);
    ok(CVodeSetLinearSolver(mem_, linear_.solver, linear_.matrix), "CVodeSetLinearSolver", t0);
    // No Jacobian function = CVODE's internal dense difference quotient.
    ok(CVodeSetJacFn(mem_, callbacks_.provides_jacobian() ? sundials::ode_jacobian : nullptr),
       "CVodeSetJacFn", t0);

    ok(CVodeSetMaxNumSteps(mem_, o.max_steps), "CVodeSetMaxNumSteps", t0);
    if (o.max_step_s > 0.0) ok(CVodeSetMaxStep(mem_, o.max_step_s), "CVodeSetMaxStep", t0);
    if (o.cvode.max_order > 0) ok(CVodeSetMaxOrd(mem_, o.cvode.max_order), "CVodeSetMaxOrd", t0);
    if (callbacks_.system().sensitivity.num_params > 0) init_sensitivities(t0);
    arm_roots(t0);
  }

  // Staggered: the sensitivities are corrected after the state with the same Newton matrix.
  // Their errors take part in the step-size control (SensErrCon) unless the system says not;
  // their tolerances are the state's times SensitivitySystem::tolerance_factor, the absolute
  // ones divided by scale_j (EEtolerances with pbar = scale when the factor is 1).
  void init_sensitivities(double t0) {
    const SensitivitySystem& ss = callbacks_.system().sensitivity;
    const std::size_t n = callbacks_.system().size;
    sens_ = std::make_unique<sundials::VectorArray>(ss.num_params, n, ctx_.get());
    dense_sens_ = std::make_unique<sundials::VectorArray>(ss.num_params, n, ctx_.get());
    if (ss.s0.size() != n * ss.num_params) {
      throw SolverError(name_ + ": SensitivitySystem::s0 must have size x num_params entries");
    }
    sens_->load(ss.s0);
    const int ns = static_cast<int>(ss.num_params);
    ok(CVodeSensInit(mem_, ns, CV_STAGGERED, sundials::ode_sensitivity_rhs, sens_->get()),
       "CVodeSensInit", t0);
    scale_ = ss.scale;
    scale_.resize(ss.num_params, 1.0);
    ok(CVodeSetSensParams(mem_, nullptr, scale_.data(), nullptr), "CVodeSetSensParams", t0);
    if (ss.tolerance_factor == 1.0) {
      ok(CVodeSensEEtolerances(mem_), "CVodeSensEEtolerances", t0);
    } else {
      const IntegratorOptions& o = options();
      abstol_s_.resize(ss.num_params);
      for (std::size_t j = 0; j < ss.num_params; ++j) {
        abstol_s_[j] = o.atol * ss.tolerance_factor / scale_[j];
      }
      ok(CVodeSensSStolerances(mem_, o.rtol * ss.tolerance_factor, abstol_s_.data()),
         "CVodeSensSStolerances", t0);
    }
    ok(CVodeSetSensErrCon(mem_, ss.error_control ? SUNTRUE : SUNFALSE), "CVodeSetSensErrCon", t0);
  }

  void restart(double t) override {
    ok(CVodeReInit(mem_, t, y_.get()), "CVodeReInit", t);
    if (sens_) ok(CVodeSensReInit(mem_, CV_STAGGERED, sens_->get()), "CVodeSensReInit", t);
    arm_roots(t);
  }

  void require_sensitivities() const {
    if (!sens_) throw SolverError(name_ + ": the system has no sensitivities");
  }

 public:
  void sensitivities(std::span<double> s) override {
    require_sensitivities();
    double t = 0.0;
    ok(CVodeGetSens(mem_, &t, sens_->get()), "CVodeGetSens", current_time());
    sens_->store(s);
  }

  void dense_sensitivities(double t, std::span<double> s) override {
    require_sensitivities();
    ok(CVodeGetSensDky(mem_, t, 0, dense_sens_->get()), "CVodeGetSensDky", t);
    dense_sens_->store(s);
  }

  void reinitialize_sensitivities(std::span<const double> s) override {
    require_sensitivities();
    sens_->load(s);
    ok(CVodeSensReInit(mem_, CV_STAGGERED, sens_->get()), "CVodeSensReInit", current_time());
  }

 private:
  void arm_roots(double t) {
    if (!has_roots()) return;
    const int n = static_cast<int>(callbacks_.system().num_roots);
    ok(CVodeRootInit(mem_, n, sundials::ode_roots), "CVodeRootInit", t);
    std::vector<int> dir = root_directions();
    ok(CVodeSetRootDirection(mem_, dir.data()), "CVodeSetRootDirection", t);
    // A root identically zero at a restart is expected (the event just fired); CVODE masks it
    // until it moves away from zero, which is what we want, without a warning.
    ok(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn", t);
  }

  void apply_stop_time(double t_stop) override {
    ok(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime", current_time());
  }

  int solve(double target, double* t_reached) override {
    const int flag = CVode(mem_, target, y_.get(), t_reached, CV_NORMAL);
    ok(flag, "CVode", *t_reached);
    return flag;
  }

  void root_info(int* roots) override {
    ok(CVodeGetRootInfo(mem_, roots), "CVodeGetRootInfo", current_time());
  }

  int solve_one_step(double t_stop, double* t_reached) override {
    const int flag = CVode(mem_, t_stop, y_.get(), t_reached, CV_ONE_STEP);
    ok(flag, "CVode", *t_reached);
    return flag;
  }

  void interpolate(double t, std::span<double> y) override {
    ok(CVodeGetDky(mem_, t, 0, dense_.get()), "CVodeGetDky", t);
    const auto state = dense_.span();
    std::copy(state.begin(), state.end(), y.begin());
  }

  IntegratorStats counters() const override {
    IntegratorStats s;
    long v = 0;
    auto get = [&](int flag) { return flag == CV_SUCCESS ? v : 0L; };
    s.steps = get(CVodeGetNumSteps(mem_, &v));
    s.jac_evals = get(CVodeGetNumJacEvals(mem_, &v));
    s.linear_setups = get(CVodeGetNumLinSolvSetups(mem_, &v));
    s.newton_iters = get(CVodeGetNumNonlinSolvIters(mem_, &v));
    // Direct solvers do one solve per Newton iteration (CVodeGetNumLinIters counts only
    // iterative-solver iterations and is 0 here).
    s.linear_solves = s.newton_iters;
    s.newton_conv_fails = get(CVodeGetNumNonlinSolvConvFails(mem_, &v));
    s.error_test_fails = get(CVodeGetNumErrTestFails(mem_, &v));
    return s;
  }

  sundials::Vector y_;
  sundials::Vector dense_;  // interpolate()'s result, apart from the solver's state y_
  sundials::LinearSystem linear_;
  // Forward sensitivities, when the system has them: the solver's and interpolate()'s.
  std::unique_ptr<sundials::VectorArray> sens_;
  std::unique_ptr<sundials::VectorArray> dense_sens_;
  std::vector<double> scale_;
  std::vector<double> abstol_s_;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode_integrator(const IntegratorOptions& options,
                                                  const OdeSystem& system) {
  const std::string name = method_name(options.method);
  if (options.method != Method::cvode_bdf && options.method != Method::cvode_adams) {
    throw SolverError(name + ": not a CVODE method");
  }
  sundials::validate_tolerances(options, name);
  const int max_order = options.method == Method::cvode_adams ? 12 : 5;
  if (options.cvode.max_order < 0 || options.cvode.max_order > max_order) {
    throw SolverError(name + ": CvodeOptions::max_order must be 0 (CVODE's own) or 1.." +
                      std::to_string(max_order) + " (got " +
                      std::to_string(options.cvode.max_order) + ")");
  }
  if (system.size == 0 || !system.rhs) throw SolverError(name + ": empty system (no rhs)");
  return std::make_unique<CvodeIntegrator>(options, system);
}

}  // namespace gnomon::solvers
