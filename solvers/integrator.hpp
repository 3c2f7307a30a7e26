#pragma once
// The one integrator interface. Cases, the run loop and the harness talk only to this and to
// the registry (registry.hpp); every method (CVODE, ARKODE, IDA, Radau IIA) is an adapter
// behind it, one file per family.
//
// Roles, as in Drake: the system (OdeSystem) computes derivatives and holds no state; the
// integrator only steps; the run loop (events/) owns output times and events.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace gnomon::solvers {

// Forward sensitivities s_j = dy/dp_j of y' = f(t, y; p), j < num_params, for the methods
// whose registry entry says they have them (CVODES, IDAS). Off (num_params = 0) a run is
// exactly what it is without them.
struct SensitivitySystem {
  std::size_t num_params = 0;
  // s_j' = df/dy(t, y) s_j + df/dp_j for every j: s[j] and sdot[j] point to size entries.
  // ydot is f(t, y). Returns 0, > 0 (recoverable) or < 0 as OdeSystem::rhs. Must not allocate.
  std::function<int(double t, std::span<const double> y, std::span<const double> ydot,
                    std::span<const double* const> s, std::span<double* const> sdot)>
      rhs;
  std::vector<double> s0;  // size x num_params, column j = s_j(t0)
  // |p_j| or another scale of parameter j: the sensitivities' absolute tolerance is
  // atol / scale_j (CVodeSensEEtolerances). Empty: 1 for all.
  std::vector<double> scale;
  // Whether the sensitivities' local errors take part in the step-size control
  // (CVodeSetSensErrCon, IDASetSensErrCon). Off, the steps are the state's alone and the
  // sensitivities are as accurate as those steps make them (docs/sensitivity.md measures how
  // accurate).
  bool error_control = true;
  // The sensitivities' tolerances are the state's times this: relative rtol x factor, absolute
  // atol x factor / scale_j.
  double tolerance_factor = 1.0;
};

// y' = f(t, y), optionally with an exact Jacobian and root (event) functions.
struct OdeSystem {
  std::size_t size = 0;

  // Returns 0 on success, > 0 for a recoverable failure (the solver retries with a smaller
  // step), < 0 for an unrecoverable one (NaN from a model, a table lookup out of domain).
  std::function<int(double t, std::span<const double> y, std::span<double> ydot)> rhs;

  // Optional exact Jacobian df/dy (size x size, column-major Eigen matrix). When empty the
  // adapters fall back to finite differences.
  std::function<int(double t, std::span<const double> y, Eigen::MatrixXd& jac)> jacobian;

  // Structural nonzeros of df/dy as (row, col) pairs, from the model's structure; used to
  // build SUNSparseMatrix patterns for KLU and for colored finite differences. Empty means
  // dense.
  std::vector<std::pair<int, int>> sparsity;

  // Index of a 4-component unit quaternion block in y, or -1 if none. IDA turns this block
  // into the algebraic part of an index-1 DAE; ODE methods report its norm drift.
  int quaternion_offset = -1;

  // Root functions g_i(t, y) for state events; located by the solver's root finding.
  std::size_t num_roots = 0;
  std::function<int(double t, std::span<const double> y, std::span<double> g)> roots;
  // Per root: +1 only rising, -1 only falling, 0 both. Empty means 0 for all.
  std::vector<int> root_directions;

  SensitivitySystem sensitivity;
};

// The methods of the registry (solvers/registry.hpp), which holds each one's name,
// capabilities and factory.
enum class Method {
  cvode_bdf,
  cvode_adams,
  arkode_erk,
  arkode_esdirk,
  ida,
  radau5,
  erk_compensated
};
enum class LinearSolver { dense, klu };
enum class JacobianKind { ad, fd };

// Each family's own knobs. Every default is the value the adapter was tuned with (the reasons
// are at the calls in its .cpp); a family ignores the other families' structs.
struct CvodeOptions {
  int max_order = 0;  // 0: CVODE's own maximum (5 for BDF, 12 for Adams)
};

struct ArkodeOptions {
  // Butcher table by SUNDIALS name, e.g. "ARKODE_DORMAND_PRINCE_7_4_5" (arkode-erk and
  // erk-compensated, which reads its table here too) or
  // "ARKODE_ESDIRK547L2SA_7_4_5" (arkode-esdirk). Empty: that default.
  std::string table;
  // arkode-esdirk only: Newton matrix re-formed every this many steps, Newton iterations per
  // stage, and the stage convergence coefficient (SUNDIALS' default 0.1).
  int linear_setup_frequency = 1;  // 0: SUNDIALS' own (20)
  int max_nonlinear_iters = 6;
  double nonlinear_conv_coef = 0.01;
};

struct IdaOptions {
  int max_order = 0;  // 0: IDA's own maximum (5)
};

struct Radau5Options {
  int max_newton_iters = 7;
  // With a fixed step there is no smaller step to fall back on, so Newton may iterate longer.
  int max_newton_iters_fixed_step = 30;
  double safety_factor = 0.9;  // of the step-size controller
};

struct IntegratorOptions {
  Method method = Method::cvode_bdf;
  double rtol = 1e-10;
  double atol = 1e-10;
  // > 0: fixed step, for the methods whose registry entry says they take one; make_integrator
  // refuses it for the others.
  double fixed_step_s = 0.0;
  LinearSolver linear_solver = LinearSolver::dense;  // ignored by explicit methods
  JacobianKind jacobian = JacobianKind::ad;          // ignored by explicit methods
  double max_step_s = 0.0;                           // 0: no limit
  long max_steps = 1000000;                          // per advance() call
  CvodeOptions cvode;
  ArkodeOptions arkode;
  IdaOptions ida;
  Radau5Options radau5;
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;
  long linear_setups = 0;
  long linear_solves = 0;
  long newton_iters = 0;
  long newton_conv_fails = 0;
  long error_test_fails = 0;
  long root_evals = 0;
  double max_quaternion_norm_error = 0.0;  // max |norm(q) - 1| seen at returned states
  // Warnings the solver library raised (SUNDIALS' "t + h = t", ...): counted, never printed;
  // the first one's text is kept for a one-line summary.
  long solver_warnings = 0;
  std::string first_solver_warning;
};

// Outcome of one advance() call.
struct AdvanceResult {
  double t = 0.0;           // time reached (t_out, the stop time, or a root)
  bool root_found = false;  // stopped at a root of OdeSystem::roots
  std::vector<int> roots;   // per root function: +1 rising / -1 falling crossing, 0 none
};

// Thrown on any solver failure; what() is one line naming the solver, the time and the cause.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  // The registry name ("cvode-bdf", "radau5", ...).
  virtual std::string name() const = 0;

  // Start at t0 with state y0. Called once before the first advance().
  virtual void initialize(double t0, std::span<const double> y0) = 0;

  // Integrate towards t_out, never past the stop time (if set). Returns at t_out with the state
  // interpolated by the method's dense output, or earlier at a root. y receives the state at
  // the returned time.
  virtual AdvanceResult advance(double t_out, std::span<double> y) = 0;

  // One internal step towards the stop time, which must be set: returns at the end of the
  // step, at the stop time, or earlier at a root, with y the state there. The step sizes depend
  // only on the system, the options and the stop time, never on when output is wanted, so a
  // run gives the same states whichever rows it keeps (the run loop takes its rows from
  // dense_output()).
  virtual AdvanceResult step(std::span<double> y) = 0;

  // The state at a time t between the previous time step() (or initialize/reinitialize)
  // returned and the last one, from the method's dense output. Takes no step and changes
  // nothing the next step depends on.
  virtual void dense_output(double t, std::span<double> y) = 0;

  // The solver never steps past this time (a time event, the end of the run). Cleared by
  // reinitialize().
  virtual void set_stop_time(double t_stop) = 0;

  // Restart after a discrete change of the state at time t (an event): all history is
  // discarded, so no step straddles the discontinuity.
  virtual void reinitialize(double t, std::span<const double> y) = 0;

  virtual IntegratorStats stats() const = 0;

  // ---- forward sensitivities (OdeSystem::sensitivity.num_params > 0) ----
  // S (size x num_params, column j = s_j) at the time step() last returned.
  virtual void sensitivities(std::span<double> s);
  // S at t inside the last step, from the dense output, as dense_output().
  virtual void dense_sensitivities(double t, std::span<double> s);
  // After reinitialize(t, y): restart the sensitivities from S (their jump at an event).
  virtual void reinitialize_sensitivities(std::span<const double> s);
};

// Builds the integrator for options.method through its registry entry (solvers/registry.hpp);
// throws SolverError for an impossible combination (for example a fixed step with CVODE).
std::unique_ptr<Integrator> make_integrator(const IntegratorOptions& options,
                                            const OdeSystem& system);

// "cvode-bdf" <-> Method, from the registry; parse_method throws std::invalid_argument on an
// unknown name, listing the valid ones.
Method parse_method(const std::string& name);
std::string method_name(Method m);

}  // namespace gnomon::solvers
