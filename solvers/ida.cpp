// IDA adapter: the ODE posed as an index-1 DAE (see ida_dae.hpp), driven in the order of the
// IDA user guide: create, init, tolerances, id, linear solver and Jacobian, roots, stop time,
// consistent initial conditions, solve, statistics, free. Every return code goes through
// sundials::check into a one-line SolverError naming "ida", the time and the flag; the
// bookkeeping around the calls is sundials::Adapter's.
#include <idas/idas.h>
#include <idas/idas_ls.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "solvers/adapters.hpp"
#include "solvers/ida_dae.hpp"
#include "solvers/ida_sensitivity.hpp"
#include "solvers/sundials_adapter.hpp"

namespace gnomon::solvers {
namespace {

constexpr const char* kSolver = "ida";

class IdaIntegrator final : public sundials::Adapter {
 public:
  IdaIntegrator(const IntegratorOptions& options, const OdeSystem& system)
      : Adapter(options, system, IDAGetReturnFlagName, IDA_ROOT_RETURN),
        dae_(system.size, system.quaternion_offset),
        n_(system.size),
        yy_(dae_.size(), ctx_.get()),
        yp_(dae_.size(), ctx_.get()),
        id_(dae_.size(), ctx_.get()),
        dense_yy_(dae_.size(), ctx_.get()),
        y_ode_(n_),
        f_(n_),
        dfdy_(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_)) {
    const bool analytic =
        options.jacobian == JacobianKind::ad && static_cast<bool>(system.jacobian);
    const bool sparse = options.linear_solver == LinearSolver::klu;
    // Dense finite differences are IDA's own difference quotient on F; otherwise the Jacobian
    // of F is assembled here from df/dy.
    own_jacobian_ = analytic || sparse;
    if (sparse) pattern_ = dae_.pattern(system.sparsity);
    if (sparse && !analytic) {
      std::vector<std::pair<int, int>> ode_entries = system.sparsity;
      if (ode_entries.empty()) {
        for (std::size_t j = 0; j < n_; ++j)
          for (std::size_t i = 0; i < n_; ++i)
            ode_entries.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
      fd_.emplace(make_csc_pattern(n_, ode_entries), options.atol);
      fd_values_.resize(fd_->pattern().nnz());
    }
  }

  ~IdaIntegrator() override {
    if (mem_) IDAFree(&mem_);
  }

 private:
  // ---- setup, in the user guide's order -------------------------------------------------------

  void create(double t0) override {
    const IntegratorOptions& o = options();
    mem_ = IDACreate(ctx_.get());
    sundials::check_not_null(mem_, "IDACreate", kSolver);
    void* mem = mem_;
    ok(IDASetErrHandlerFn(mem, sundials::capture_error, &callbacks_.diagnostics()),
       "IDASetErrHandlerFn", t0);
    ok(IDAInit(mem, residual, t0, yy_.get(), yp_.get()), "IDAInit", t0);
    ok(IDASStolerances(mem, o.rtol, o.atol), "IDASStolerances", t0);
    ok(IDASetUserData(mem, this), "IDASetUserData", t0);
    dae_.differential_ids(sundials::view(id_.get()));
    ok(IDASetId(mem, id_.get()), "IDASetId", t0);

    linear_ = sundials::make_linear_system(o.linear_solver, pattern_ ? &*pattern_ : nullptr,
                                           yy_.get(), ctx_.get(), kSolver);
    ok(IDASetLinearSolver(mem, linear_.solver, linear_.matrix), "IDASetLinearSolver", t0);
    if (own_jacobian_) ok(IDASetJacFn(mem, jacobian), "IDASetJacFn", t0);

    ok(IDASetMaxNumSteps(mem, o.max_steps), "IDASetMaxNumSteps", t0);
    if (o.max_step_s > 0.0) ok(IDASetMaxStep(mem, o.max_step_s), "IDASetMaxStep", t0);
    if (o.ida.max_order > 0) ok(IDASetMaxOrd(mem, o.ida.max_order), "IDASetMaxOrd", t0);

    // IDAReInit keeps the root functions, so they are armed here only.
    const OdeSystem& sys = callbacks_.system();
    if (sys.num_roots > 0) {
      ok(IDARootInit(mem, static_cast<int>(sys.num_roots), roots), "IDARootInit", t0);
      if (!sys.root_directions.empty()) {
        std::vector<int> dirs = root_directions();
        ok(IDASetRootDirection(mem, dirs.data()), "IDASetRootDirection", t0);
      }
    }
    if (sys.sensitivity.num_params > 0) init_sensitivities(t0);
    need_ic_ = true;
  }

  // Staggered, with the sensitivities' errors in the step control (SensitivitySystem says how,
  // as for the CVODE adapter); IDACalcIC makes their initial values consistent with the state's.
  void init_sensitivities(double t0) {
    const SensitivitySystem& ss = callbacks_.system().sensitivity;
    if (ss.s0.size() != n_ * ss.num_params) {
      throw SolverError("ida: SensitivitySystem::s0 must have size x num_params entries");
    }
    sens_ = std::make_unique<ida::DaeSensitivities>(dae_, callbacks_.system().quaternion_offset,
                                                    callbacks_.system(), ctx_.get());
    if (sens_->load(t0, ss.s0, sundials::const_view(yy_.get()), y_ode_, f_) != 0) {
      ok(-1, "initial sensitivity right-hand side", t0);
    }
    const int ns = static_cast<int>(ss.num_params);
    ok(IDASensInit(mem_, ns, IDA_STAGGERED, sensitivity_residual, sens_->yy(), sens_->yp()),
       "IDASensInit", t0);
    scale_ = ss.scale;
    scale_.resize(ss.num_params, 1.0);
    ok(IDASetSensParams(mem_, nullptr, scale_.data(), nullptr), "IDASetSensParams", t0);
    if (ss.tolerance_factor == 1.0) {
      ok(IDASensEEtolerances(mem_), "IDASensEEtolerances", t0);
    } else {
      const IntegratorOptions& o = options();
      abstol_s_.resize(ss.num_params);
      for (std::size_t j = 0; j < ss.num_params; ++j) {
        abstol_s_[j] = o.atol * ss.tolerance_factor / scale_[j];
      }
      ok(IDASensSStolerances(mem_, o.rtol * ss.tolerance_factor, abstol_s_.data()),
         "IDASensSStolerances", t0);
    }
    ok(IDASetSensErrCon(mem_, ss.error_control ? SUNTRUE : SUNFALSE), "IDASetSensErrCon", t0);
  }

  void require_sensitivities() const {
    if (!sens_) throw SolverError("ida: the system has no sensitivities");
  }

 public:
  void sensitivities(std::span<double> s) override {
    require_sensitivities();
    double t = 0.0;
    ok(IDAGetSens(mem_, &t, sens_->yy()), "IDAGetSens", current_time());
    sens_->store(sens_->yy(), sundials::const_view(yy_.get()), s);
  }

  void dense_sensitivities(double t, std::span<double> s) override {
    require_sensitivities();
    ok(IDAGetDky(mem_, t, 0, dense_yy_.get()), "IDAGetDky", t);
    ok(IDAGetSensDky(mem_, t, 0, sens_->dense()), "IDAGetSensDky", t);
    sens_->store(sens_->dense(), sundials::const_view(dense_yy_.get()), s);
  }

  // After reinitialize(t, y), whose load_state left y_ode_ and f_ at the new state.
  void reinitialize_sensitivities(std::span<const double> s) override {
    require_sensitivities();
    const double t = current_time();
    if (sens_->load(t, s, sundials::const_view(yy_.get()), y_ode_, f_) != 0) {
      ok(-1, "sensitivity right-hand side after an event", t);
    }
    ok(IDASensReInit(mem_, IDA_STAGGERED, sens_->yy(), sens_->yp()), "IDASensReInit", t);
    need_ic_ = true;
  }

 private:
  void restart(double t) override {
    ok(IDAReInit(mem_, t, yy_.get(), yp_.get()), "IDAReInit", t);
    if (sens_) ok(IDASensReInit(mem_, IDA_STAGGERED, sens_->yy(), sens_->yp()), "IDASensReInit", t);
    // IDACalcIC needs the first output time, so it runs at the next advance().
    need_ic_ = true;
  }

  // Y from the user's state, and a Y' guess from f there.
  void load_state(double t, std::span<const double> y) override {
    if (y.size() != n_) throw SolverError("ida: initial state has the wrong size");
    if (!dae_.dae_state(y, sundials::view(yy_.get()))) {
      throw SolverError("ida: the quaternion has zero norm at t = " + std::to_string(t));
    }
    dae_.ode_state(sundials::const_view(yy_.get()), y_ode_);
    callbacks_.diagnostics().clear();
    if (callbacks_.rhs(t, y_ode_, f_) != 0) ok(-1, "initial right-hand side", t);
    dae_.derivative_guess(f_, sundials::view(yp_.get()));
  }

  // The returned quaternion is the algebraic equation's solution at the output point, q =
  // p / |p|: IDA's own q satisfies it only to the Newton tolerance, and its interpolant between
  // steps not at all.
  void read_state(std::span<double> y) const override {
    dae_.output_state(sundials::const_view(yy_.get()), y);
  }

  void apply_stop_time(double t_stop) override {
    ok(IDASetStopTime(mem_, t_stop), "IDASetStopTime", current_time());
  }

  // IDA takes a tout past the stop time (it stops there); at the stop there is nothing left.
  double target_for(double t_out) const override {
    return current_time() >= stop_time() ? current_time() : t_out;
  }

  bool already_at(double target) const override { return target == current_time(); }

  int solve(double target, double* t_reached) override {
    if (need_ic_) {
      ok(IDACalcIC(mem_, IDA_YA_YDP_INIT, target), "IDACalcIC", current_time());
      need_ic_ = false;
      callbacks_.diagnostics().clear();
    }
    const int flag = IDASolve(mem_, target, t_reached, yy_.get(), yp_.get(), IDA_NORMAL);
    ok(flag, "IDASolve", *t_reached);
    return flag;
  }

  // The stop time, not an output time, is IDA's first output time here: IDACalcIC and
  // IDASolve size their first steps from it.
  int solve_one_step(double t_stop, double* t_reached) override {
    if (need_ic_) {
      ok(IDACalcIC(mem_, IDA_YA_YDP_INIT, t_stop), "IDACalcIC", current_time());
      need_ic_ = false;
      callbacks_.diagnostics().clear();
    }
    const int flag = IDASolve(mem_, t_stop, t_reached, yy_.get(), yp_.get(), IDA_ONE_STEP);
    ok(flag, "IDASolve", *t_reached);
    return flag;
  }

  void interpolate(double t, std::span<double> y) override {
    ok(IDAGetDky(mem_, t, 0, dense_yy_.get()), "IDAGetDky", t);
    dae_.output_state(sundials::const_view(dense_yy_.get()), y);
  }

  bool at_stop() const override { return current_time() >= stop_time(); }

  void root_info(int* found) override {
    ok(IDAGetRootInfo(mem_, found), "IDAGetRootInfo", current_time());
  }

  IntegratorStats counters() const override {
    IntegratorStats s;
    long nli = 0;
    IDAGetNumSteps(mem_, &s.steps);
    IDAGetNumJacEvals(mem_, &s.jac_evals);
    IDAGetNumLinSolvSetups(mem_, &s.linear_setups);
    IDAGetNumNonlinSolvIters(mem_, &s.newton_iters);
    IDAGetNumNonlinSolvConvFails(mem_, &s.newton_conv_fails);
    IDAGetNumErrTestFails(mem_, &s.error_test_fails);
    IDAGetNumLinIters(mem_, &nli);
    // A direct solver does one solve per Newton iteration and no linear iterations.
    s.linear_solves = s.newton_iters + nli;
    return s;
  }

  // ---- callbacks ------------------------------------------------------------------------------

  static int residual(double t, N_Vector yy, N_Vector yp, N_Vector rr, void* user_data) {
    auto* self = static_cast<IdaIntegrator*>(user_data);
    const auto y = sundials::const_view(yy);
    self->dae_.ode_state(y, self->y_ode_);
    const int status = self->callbacks_.rhs(t, self->y_ode_, self->f_);
    if (status != 0) return status;
    if (!self->dae_.residual(y, sundials::const_view(yp), self->f_, sundials::view(rr))) {
      self->callbacks_.diagnostics().cause = "the quaternion carrier p reached zero norm";
      self->callbacks_.diagnostics().cause_t = t;
      return -1;
    }
    return 0;
  }

  // f at Y from the residual (its differential rows are Y' - f), so no extra evaluation.
  static int sensitivity_residual(int, double t, N_Vector yy, N_Vector yp, N_Vector rr,
                                  N_Vector* yy_s, N_Vector* yp_s, N_Vector* rr_s, void* user_data,
                                  N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<IdaIntegrator*>(user_data);
    const auto y = sundials::const_view(yy);
    const auto ypv = sundials::const_view(yp);
    const auto r = sundials::const_view(rr);
    self->dae_.ode_state(y, self->y_ode_);
    for (std::size_t i = 0; i < self->n_; ++i) self->f_[i] = ypv[i] - r[i];
    try {
      return self->sens_->residual(t, y, self->y_ode_, self->f_, yy_s, yp_s, rr_s);
    } catch (const std::exception& e) {
      self->callbacks_.diagnostics().cause =
          std::string("sensitivity right-hand side threw: ") + e.what();
      self->callbacks_.diagnostics().cause_t = t;
      return -1;
    }
  }

  static int roots(double t, N_Vector yy, N_Vector, double* gout, void* user_data) {
    auto* self = static_cast<IdaIntegrator*>(user_data);
    self->dae_.ode_state(sundials::const_view(yy), self->y_ode_);
    return self->callbacks_.roots(t, self->y_ode_,
                                  std::span<double>(gout, self->callbacks_.system().num_roots));
  }

  static int jacobian(double t, double cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix jac,
                      void* user_data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<IdaIntegrator*>(user_data);
    try {
      return self->assemble(t, cj, yy, yp, rr, jac);
    } catch (const std::exception& e) {
      self->callbacks_.diagnostics().cause = std::string("Jacobian threw: ") + e.what();
      self->callbacks_.diagnostics().cause_t = t;
      return -1;
    }
  }

  int assemble(double t, double cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix jac) {
    const auto y = sundials::const_view(yy);
    dae_.ode_state(y, y_ode_);
    const int status = ode_jacobian(t, sundials::const_view(yp), sundials::const_view(rr));
    if (status != 0) return status;
    const std::size_t nn = dae_.size();
    if (SUNMatGetID(jac) == SUNMATRIX_DENSE) {
      for (std::size_t j = 0; j < nn; ++j)
        for (std::size_t i = 0; i < nn; ++i)
          SM_ELEMENT_D(jac, i, j) = dae_.jacobian_entry(i, j, cj, dfdy_, y);
      return 0;
    }
    // IDA zeroes the matrix before this call, and SUNMatZero on a sparse matrix clears the
    // structure too, so the pattern is written every time.
    const CscPattern& pat = *pattern_;
    std::copy(pat.col_ptr.begin(), pat.col_ptr.end(), SM_INDEXPTRS_S(jac));
    std::copy(pat.row_ind.begin(), pat.row_ind.end(), SM_INDEXVALS_S(jac));
    double* values = SM_DATA_S(jac);
    for (std::size_t j = 0; j < nn; ++j) {
      for (long p = pat.col_ptr[j]; p < pat.col_ptr[j + 1]; ++p) {
        values[p] = dae_.jacobian_entry(static_cast<std::size_t>(pat.row_ind[p]), j, cj, dfdy_, y);
      }
    }
    return 0;
  }

  // df/dy at ode_state(Y) into dfdy_: the model's exact Jacobian, or colored differences, for
  // which f there is recovered from the residual as Y' - F (first n rows).
  int ode_jacobian(double t, std::span<const double> yp, std::span<const double> rr) {
    const OdeSystem& sys = callbacks_.system();
    if (!fd_) {
      dfdy_.setZero();
      const int status = sys.jacobian(t, y_ode_, dfdy_);
      if (status != 0 || !dfdy_.allFinite()) {
        callbacks_.diagnostics().cause = status != 0
                                             ? "Jacobian returned " + std::to_string(status)
                                             : std::string("Jacobian has a non-finite entry");
        callbacks_.diagnostics().cause_t = t;
        return status > 0 ? status : -1;
      }
      return 0;
    }
    for (std::size_t i = 0; i < n_; ++i) f_[i] = yp[i] - rr[i];
    auto rhs = [this](double tt, std::span<const double> y, std::span<double> f) {
      return callbacks_.rhs(tt, y, f);
    };
    const int status = fd_->evaluate(rhs, t, y_ode_, f_, fd_values_);
    if (status != 0) return status;
    dfdy_.setZero();
    const CscPattern& pat = fd_->pattern();
    for (std::size_t j = 0; j < n_; ++j) {
      for (long p = pat.col_ptr[j]; p < pat.col_ptr[j + 1]; ++p) {
        dfdy_(pat.row_ind[p], static_cast<Eigen::Index>(j)) = fd_values_[p];
      }
    }
    return 0;
  }

  ida::QuaternionDae dae_;
  std::size_t n_;
  sundials::Vector yy_, yp_, id_;
  sundials::Vector dense_yy_;  // interpolate()'s result, apart from the solver's state
  sundials::LinearSystem linear_;
  std::optional<CscPattern> pattern_;
  std::optional<ColoredFdJacobian> fd_;
  std::vector<double> fd_values_;
  bool own_jacobian_ = false;
  bool need_ic_ = true;
  std::unique_ptr<ida::DaeSensitivities> sens_;  // when the system has sensitivities
  std::vector<double> scale_;
  std::vector<double> abstol_s_;

  std::vector<double> y_ode_, f_;
  Eigen::MatrixXd dfdy_;
};

}  // namespace

std::unique_ptr<Integrator> make_ida_integrator(const IntegratorOptions& options,
                                                const OdeSystem& system) {
  sundials::validate_tolerances(options, kSolver);
  if (options.ida.max_order < 0 || options.ida.max_order > 5) {
    throw SolverError("ida: IdaOptions::max_order must be 0 (IDA's own) or 1..5 (got " +
                      std::to_string(options.ida.max_order) + ")");
  }
  if (!system.rhs) throw SolverError("ida: the system has no right-hand side");
  if (system.quaternion_offset >= 0 &&
      static_cast<std::size_t>(system.quaternion_offset) + 4 > system.size) {
    throw SolverError("ida: quaternion_offset beyond the state vector");
  }
  return std::make_unique<IdaIntegrator>(options, system);
}

}  // namespace gnomon::solvers
