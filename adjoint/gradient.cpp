// The CVODES adjoint, segment by segment between the command events before the objective's
// time: the forward pass stores checkpoints (CVodeAdjInit, CVodeF), then from the last segment
// to the first the adjoint and its parameter quadratures run backwards (CVodeCreateB,
// CVodeInitB, CVodeQuadInitB, CVodeB, CVodeGetB, CVodeGetQuadB), each segment's adjoint starting
// from where the next one's ended. A command event changes run parameters only (the state is
// continuous, h_x = I), so the adjoint carries over unchanged; its time's derivative adds
// lambda^T (f- - f+) dtau/dp.
#include "adjoint/gradient.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <sundials/sundials_math.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "adjoint/reverse_products.hpp"
#include "adjoint/trim.hpp"
#include "models/eom/rigid_body.hpp"
#include "sensitivity/parameters.hpp"
#include "simulator/run.hpp"
#include "solvers/sundials_common.hpp"

namespace gnomon::adjoint {

namespace {

using solvers::sundials::const_view;
using solvers::sundials::view;

// Steps between checkpoints: each backward step re-integrates at most this many forward
// steps from its checkpoint, and the stored Hermite data grows with it.
constexpr long kCheckpointSteps = 100;

// The backward pass runs at the forward's relative tolerance. At 1e-10 against the forward's
// 1e-12 (what it ran at before vehicle events were handled) case 13.1's gradients met 1e-6 in
// two thirds of the steps, but case 17's, over 190 s and its staging, missed forward
// sensitivities by up to 7e-6 (1e-11: 2e-6; 1e-12: 7e-7; docs/adjoint.md).

// The quadratures' relative tolerance: 100 times below the 1e-6 the gradient is wanted to. On
// case 13.1 (F16_aero:*, altitude at 20 s) the backward pass takes 3 160 steps with it, 3 370
// with the quadratures at the adjoint's 1e-12, and every one of the 744 components stays within
// 5e-9 of the largest of a pass with both at 1e-12 (two small ones by more than 1e-6 of
// themselves; docs/adjoint.md). Without the quadratures
// in the error test (CVodeSetQuadErrConB false) far fewer steps, but components off by more
// than 1e-6 of themselves and 1e-9 of the largest: their integrands have kinks at the tables'
// breakpoints, which only the error test makes the steps resolve.
constexpr double kQuadratureRtol = 1e-8;

struct User {
  ReverseProducts* products = nullptr;
  Eigen::MatrixXd jac;
  solvers::sundials::Diagnostics diagnostics;
  // The backward pass asks for J at one (t, y) several times (every Newton iteration of a step,
  // its Jacobian update): one AD pass serves them all.
  double jac_t = std::numeric_limits<double>::quiet_NaN();
  // The quadratures are the integrated parameters' (ReverseProducts::integrated_params), by
  // position in `integrated`; `full` takes every parameter's products before they are gathered.
  std::vector<std::size_t> integrated;
  std::vector<std::uint8_t> is_integrated;
  std::vector<double> full;
  bool missed = false;  // a parameter not integrated had a nonzero product
  std::vector<double> jac_y;
  void jacobian_at(double t, std::span<const double> y) {
    if (t == jac_t && std::equal(y.begin(), y.end(), jac_y.begin(), jac_y.end())) return;
    products->backward_jacobian(t, y, jac);
    jac_t = t;
    jac_y.assign(y.begin(), y.end());
  }
};

// Exceptions must not cross SUNDIALS' C frames; an unrecoverable status stops the solver.
template <class F>
int guarded(User& u, F&& body) {
  try {
    body();
    return 0;
  } catch (const std::exception& e) {
    u.diagnostics.cause = e.what();
    return -1;
  }
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  User& u = *static_cast<User*>(data);
  return guarded(u, [&] { u.products->f(t, const_view(y), view(ydot)); });
}

int jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
        N_Vector) {
  User& u = *static_cast<User*>(data);
  return guarded(u, [&] {
    u.jac_t = std::numeric_limits<double>::quiet_NaN();
    u.products->jacobian(t, const_view(y), u.jac);
    const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(J));
    for (Eigen::Index c = 0; c < n; ++c) {
      double* col = SUNDenseMatrix_Column(J, static_cast<sunindextype>(c));
      for (Eigen::Index r = 0; r < n; ++r) col[r] = u.jac(r, c);
    }
  });
}

// lambda' = -J^T lambda.
int rhs_b(sunrealtype t, N_Vector y, N_Vector yb, N_Vector ybdot, void* data) {
  User& u = *static_cast<User*>(data);
  return guarded(u, [&] {
    u.jacobian_at(t, const_view(y));
    const auto lambda = const_view(yb);
    const auto out = view(ybdot);
    const auto n = static_cast<Eigen::Index>(lambda.size());
    for (Eigen::Index c = 0; c < n; ++c) {
      double s = 0.0;
      for (Eigen::Index r = 0; r < n; ++r) s += u.jac(r, c) * lambda[static_cast<std::size_t>(r)];
      out[static_cast<std::size_t>(c)] = -s;
    }
  });
}

int jac_b(sunrealtype t, N_Vector y, N_Vector, N_Vector, SUNMatrix JB, void* data, N_Vector,
          N_Vector, N_Vector) {
  User& u = *static_cast<User*>(data);
  return guarded(u, [&] {
    u.jacobian_at(t, const_view(y));
    const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(JB));
    for (Eigen::Index c = 0; c < n; ++c) {
      double* col = SUNDenseMatrix_Column(JB, static_cast<sunindextype>(c));
      for (Eigen::Index r = 0; r < n; ++r) col[r] = -u.jac(c, r);
    }
  });
}

// q' = -lambda^T df/dp, so that q(t0) = int_t0^T lambda^T df/dp dt from q(T) = 0.
int quad_b(sunrealtype t, N_Vector y, N_Vector yb, N_Vector qbdot, void* data) {
  User& u = *static_cast<User*>(data);
  return guarded(u, [&] {
    const auto q = view(qbdot);
    std::fill(u.full.begin(), u.full.end(), 0.0);
    u.products->add_lambda_fp(t, const_view(y), const_view(yb), -1.0, u.full);
    for (std::size_t k = 0; k < u.integrated.size(); ++k) q[k] = u.full[u.integrated[k]];
    for (std::size_t j = 0; j < u.full.size(); ++j) {
      if (u.full[j] != 0.0 && !u.is_integrated[j]) u.missed = true;
    }
  });
}

class Cvodes {
 public:
  Cvodes(SUNContext ctx, int lmm, User& user, double t0, std::span<const double> y0,
         const solvers::IntegratorOptions& o)
      : user_(user), y_(y0.size(), ctx), a_(SUNDenseMatrix(len(y0), len(y0), ctx)) {
    mem_ = CVodeCreate(lmm, ctx);
    solvers::sundials::check_not_null(mem_, "CVodeCreate", kName);
    ok(CVodeSetErrHandlerFn(mem_, solvers::sundials::capture_error, &user.diagnostics),
       "CVodeSetErrHandlerFn", t0);
    solvers::sundials::copy(y0, y_.get());
    ok(CVodeInit(mem_, rhs, t0, y_.get()), "CVodeInit", t0);
    ok(CVodeSetUserData(mem_, &user), "CVodeSetUserData", t0);
    ok(CVodeSStolerances(mem_, o.rtol, o.atol), "CVodeSStolerances", t0);
    ls_ = SUNLinSol_Dense(y_.get(), a_, ctx);
    ok(CVodeSetLinearSolver(mem_, ls_, a_), "CVodeSetLinearSolver", t0);
    ok(CVodeSetJacFn(mem_, jac), "CVodeSetJacFn", t0);
    ok(CVodeSetMaxNumSteps(mem_, o.max_steps), "CVodeSetMaxNumSteps", t0);
    if (o.max_step_s > 0.0) ok(CVodeSetMaxStep(mem_, o.max_step_s), "CVodeSetMaxStep", t0);
    if (o.cvode.max_order > 0) ok(CVodeSetMaxOrd(mem_, o.cvode.max_order), "CVodeSetMaxOrd", t0);
    ok(CVodeAdjInit(mem_, kCheckpointSteps, CV_HERMITE), "CVodeAdjInit", t0);
  }
  ~Cvodes() {
    if (ls_b_) SUNLinSolFree(ls_b_);
    if (a_b_) SUNMatDestroy(a_b_);
    if (mem_) CVodeFree(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (a_) SUNMatDestroy(a_);
  }
  Cvodes(const Cvodes&) = delete;
  Cvodes& operator=(const Cvodes&) = delete;

  // To t1 with checkpoints; the state there into y.
  void forward(double t1, std::span<double> y) {
    ok(CVodeSetStopTime(mem_, t1), "CVodeSetStopTime", t1);
    double t = 0.0;
    int checkpoints = 0;
    user_.diagnostics.clear();
    ok(CVodeF(mem_, t1, y_.get(), &t, CV_NORMAL, &checkpoints), "CVodeF", t1);
    const auto s = y_.span();
    std::copy(s.begin(), s.end(), y.begin());
    long steps = 0;
    CVodeGetNumSteps(mem_, &steps);
    forward_steps = steps;
  }

  // From (t1, lambda) back to t0: lambda(t0) into lambda, the quadratures added to q.
  void backward(SUNContext ctx, int lmm, double t1, double t0, std::span<double> lambda,
                std::span<double> q, const solvers::IntegratorOptions& o) {
    // lambda = 0 stays 0 and adds nothing (an objective that is its own stop's column): no
    // tolerance scales with it.
    if (std::all_of(lambda.begin(), lambda.end(), [](double v) { return v == 0.0; })) return;
    const std::size_t n = lambda.size();
    solvers::sundials::Vector yb(n, ctx), qb(std::max<std::size_t>(q.size(), 1), ctx);
    solvers::sundials::copy(lambda, yb.get());
    const auto q0 = qb.span();
    std::fill(q0.begin(), q0.end(), 0.0);
    int which = 0;
    ok(CVodeCreateB(mem_, lmm, &which), "CVodeCreateB", t1);
    ok(CVodeInitB(mem_, which, rhs_b, t1, yb.get()), "CVodeInitB", t1);
    ok(CVodeSetUserDataB(mem_, which, &user_), "CVodeSetUserDataB", t1);
    // The adjoint's scale is that of the objective's derivative by the state.
    double scale = 0.0;
    for (const double v : lambda) scale = std::max(scale, std::abs(v));
    const double rtol_b = o.rtol;
    const double atol_b = o.atol * std::max(scale, 1e-300);
    ok(CVodeSStolerancesB(mem_, which, rtol_b, atol_b), "CVodeSStolerancesB", t1);
    a_b_ = SUNDenseMatrix(len(lambda), len(lambda), ctx);
    ls_b_ = SUNLinSol_Dense(yb.get(), a_b_, ctx);
    ok(CVodeSetLinearSolverB(mem_, which, ls_b_, a_b_), "CVodeSetLinearSolverB", t1);
    ok(CVodeSetJacFnB(mem_, which, jac_b), "CVodeSetJacFnB", t1);
    ok(CVodeSetMaxNumStepsB(mem_, which, o.max_steps), "CVodeSetMaxNumStepsB", t1);
    user_.diagnostics.clear();
    const bool quadratures = !q.empty();
    if (quadratures) {
      ok(CVodeQuadInitB(mem_, which, quad_b, qb.get()), "CVodeQuadInitB", t1);
      // The quadratures' absolute tolerance: 0.1 of the adjoint's, which keeps the smallest
      // gradient components of case 13.1 within 1e-6 of forward sensitivities; their relative
      // one kQuadratureRtol.
      ok(CVodeQuadSStolerancesB(mem_, which, std::max(rtol_b, kQuadratureRtol), 0.1 * atol_b),
         "CVodeQuadSStolerancesB", t1);
      ok(CVodeSetQuadErrConB(mem_, which, SUNTRUE), "CVodeSetQuadErrConB", t1);
    }
    ok(CVodeB(mem_, t0, CV_NORMAL), "CVodeB", t0);
    double t = 0.0;
    ok(CVodeGetB(mem_, which, &t, yb.get()), "CVodeGetB", t0);
    if (quadratures) {
      ok(CVodeGetQuadB(mem_, which, &t, qb.get()), "CVodeGetQuadB", t0);
      const auto qs = qb.span();
      for (std::size_t j = 0; j < q.size(); ++j) q[j] += qs[j];
    }
    const auto l = yb.span();
    std::copy(l.begin(), l.end(), lambda.begin());
    long steps = 0;
    CVodeGetNumSteps(CVodeGetAdjCVodeBmem(mem_, which), &steps);
    backward_steps = steps;
  }

  long forward_steps = 0, backward_steps = 0;

 private:
  static constexpr const char* kName = "cvodes-adjoint";
  static sunindextype len(std::span<const double> y) { return static_cast<sunindextype>(y.size()); }
  void ok(int flag, const char* call, double t) const {
    solvers::sundials::check(flag, call, kName, t, CVodeGetReturnFlagName, &user_.diagnostics);
  }

  User& user_;
  void* mem_ = nullptr;
  solvers::sundials::Vector y_;
  SUNMatrix a_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNMatrix a_b_ = nullptr;
  SUNLinearSolver ls_b_ = nullptr;
};

// A vehicle event the nominal run fired before the objective's time: its time and its index in
// Vehicle::vehicle_events().
struct VehicleEventAt {
  double t = 0.0;
  std::size_t index = 0;
};

// The run up to the objective's time with its events: the vehicle events the backward pass
// splits at, and a refusal of what it does not handle. Skipped when nothing but command events
// can happen.
std::vector<VehicleEventAt> check_events(const GradientProblem& p) {
  const simulator::Scenario& sc = p.nominal;
  if (sc.environment.turbulence.active()) {
    throw std::invalid_argument("--objective " + p.objective.text +
                                ": the case has turbulence, whose sampled noise the adjoint "
                                "does not differentiate");
  }
  const std::vector<models::VehicleEvent> events = sc.vehicle->vehicle_events(sc.dml_perturbations);
  if (events.empty() && sc.stops.empty()) return {};
  simulator::Scenario to_t = sc;
  to_t.end_time_s = p.objective.time_s;
  models::VehicleRunState state =
      sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const events::RunResult r =
      simulator::run_states(to_t, 0.0, simulator::initial_state(sc), state,
                            [](double, std::span<const double>, const models::VehicleRunState&) {});
  if (r.stopped && r.t_final < p.objective.time_s && !p.objective.at_stop) {
    throw std::invalid_argument("--objective " + p.objective.text +
                                ": the run stops at t = " + std::to_string(r.t_final) + " s (" +
                                r.stop_reason + "), before the objective's time");
  }
  std::vector<VehicleEventAt> out;
  for (const events::EventLogEntry& e : r.log) {
    if (e.t >= p.objective.time_s || (p.objective.at_stop && e.name == "stop")) continue;
    const bool command = std::any_of(sc.time_events.begin(), sc.time_events.end(),
                                     [&](const auto& ev) { return ev.name == e.name; });
    if (command) continue;
    const auto it = std::find_if(events.begin(), events.end(),
                                 [&](const auto& ev) { return ev.name == e.name; });
    if (it == events.end()) {
      throw std::invalid_argument("--objective " + p.objective.text + ": the event " + e.name +
                                  " at t = " + std::to_string(e.t) +
                                  " s comes before the objective's time; the adjoint handles "
                                  "command and vehicle events only (docs/adjoint.md); gnomon "
                                  "sensitivity differentiates through it");
    }
    out.push_back({e.t, static_cast<std::size_t>(it - events.begin())});
  }
  return out;
}

}  // namespace

namespace {

// An event between two segments: a command event (index into Scenario::time_events) or a
// vehicle event (index into Vehicle::vehicle_events()).
struct Break {
  double t = 0.0;
  bool vehicle = false;
  std::size_t index = 0;
};

struct Segment {
  double t0 = 0.0, t1 = 0.0;
  std::vector<double> y0;  // the state at t0 (after its event)
  std::vector<double> parameters;
  std::vector<std::vector<double>> dparam;
  std::unique_ptr<Cvodes> solver;
  Break event;  // at t0 (segments after the first)
  // A vehicle event's state and run parameters just before it.
  std::vector<double> y_minus, parameters_minus;
};

// The vehicle's map h of one event at (t, x-, the run parameters before it), differenced:
// along(d, e) = (h(x + e d) - h(x - e d)) / 2e on the vehicle's states.
class MapDifferences {
 public:
  MapDifferences(const models::VehicleEvent& ev, double t, std::span<const double> xv,
                 const std::vector<double>& parameters)
      : ev_(ev),
        t_(t),
        xv_(xv),
        parameters_(parameters),
        a_(xv.size()),
        b_(xv.size()),
        hd_(xv.size()) {}

  const std::vector<double>& along(std::span<const double> d, double e) {
    for (std::size_t k = 0; k < xv_.size(); ++k) {
      a_[k] = xv_[k] + e * d[k];
      b_[k] = xv_[k] - e * d[k];
    }
    pa_ = parameters_;
    pb_ = parameters_;
    ev_.apply(t_, a_, pa_);
    ev_.apply(t_, b_, pb_);
    for (std::size_t k = 0; k < xv_.size(); ++k) hd_[k] = (a_[k] - b_[k]) / (2.0 * e);
    return hd_;
  }

  // h_x d with a step that moves no component by more than 1e-7 of its size (0 for d = 0).
  std::vector<double> hx_times(std::span<const double> d) {
    double ratio = 0.0;
    for (std::size_t k = 0; k < xv_.size(); ++k) {
      ratio = std::max(ratio, std::abs(d[k]) / std::max(std::abs(xv_[k]), 1.0));
    }
    if (!(ratio > 0.0)) return std::vector<double>(xv_.size(), 0.0);
    return along(d, 1e-7 / ratio);
  }

  // h_x^T l, column by column of h_x.
  std::vector<double> hx_transpose_times(std::span<const double> l) {
    const std::size_t nv = xv_.size();
    std::vector<double> out(nv, 0.0), unit(nv, 0.0);
    for (std::size_t m = 0; m < nv; ++m) {
      unit[m] = 1.0;
      along(unit, 1e-6 * std::max(std::abs(xv_[m]), 1.0));
      unit[m] = 0.0;
      for (std::size_t k = 0; k < nv; ++k) out[m] += l[k] * hd_[k];
    }
    return out;
  }

 private:
  const models::VehicleEvent& ev_;
  double t_;
  std::span<const double> xv_;
  const std::vector<double>& parameters_;
  std::vector<double> a_, b_, pa_, pb_, hd_;
};

// g_x f- + g_t of a state event at (t, xv), along the trajectory's vehicle part fv.
double event_function_rate(const models::VehicleEvent& ev, double t, std::span<const double> xv,
                           std::span<const double> fv) {
  const double e = sensitivity::trajectory_step(t);
  std::vector<double> a(xv.size()), b(xv.size());
  for (std::size_t k = 0; k < xv.size(); ++k) {
    a[k] = xv[k] + e * fv[k];
    b[k] = xv[k] - e * fv[k];
  }
  const double g_dot = (ev.g(t + e, a) - ev.g(t - e, b)) / (2.0 * e);
  if (!(std::abs(g_dot) > 0.0)) {
    throw std::runtime_error("the event " + ev.name + " at t = " + std::to_string(t) +
                             " s: its function does not cross zero (dg/dt = 0)");
  }
  return g_dot;
}

// Across the vehicle event at s.t0 with the jump x+ = h(x-, p) on the vehicle's states, at
// tau(p) (a state event g(t, x) = 0, or one scheduled a delay after another): lambda holds
// lambda+ on entry and lambda- on return. With w = h_x f- - f+ and mu = lambda+^T w (plus the mu
// of the events this one scheduled, whose times move with this one's),
//   lambda- = h_x^T lambda+ - mu g_x^T / (g_x f- + g_t)      (a state event)
//   lambda- = h_x^T lambda+, and mu waits for the scheduling event   (a scheduled one)
//   dJ/dp  += lambda+^T h_p - mu g_p / (g_x f- + g_t) + mu_scheduled d(delay)/dp,
// the transpose of forward sensitivities' s+ = h_x s- + h_p + w dtau/dp. h_x, g_x and the time
// derivative by central differences (the bundled vehicles' maps are affine, so exact to
// rounding); h_p, g_p and the delays' derivatives between the perturbed scenarios' maps.
void vehicle_jump(ReverseProducts& products, models::VehicleRunState& run,
                  const models::VehicleEvent& ev, const Segment& s, const Segment& before,
                  std::span<double> lambda, std::span<double> grad,
                  std::map<std::string, double>& pending) {
  const double t = s.t0;
  const std::size_t n = lambda.size();
  const std::size_t v0 = eom::kRigidBodyStates;
  const std::size_t nv = s.y0.size() >= v0 ? s.y0.size() - v0 : 0;
  std::vector<double> f_minus(n), f_plus(n);
  run.parameters = s.parameters_minus;
  products.f(t, s.y_minus, f_minus);
  run.parameters = s.parameters;
  products.f(t, s.y0, f_plus);
  const std::span<const double> xv(s.y_minus.data() + v0, nv);
  const std::span<const double> fv(f_minus.data() + v0, nv);
  MapDifferences map(ev, t, xv, s.parameters_minus);
  // w = h_x f- - f+: the rigid body does not jump.
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k) w[k] = f_minus[k] - f_plus[k];
  const std::vector<double> hx_f = map.hx_times(fv);
  for (std::size_t k = 0; k < nv; ++k) w[v0 + k] = hx_f[k] - f_plus[v0 + k];
  double mu = 0.0;
  for (std::size_t k = 0; k < n; ++k) mu += lambda[k] * w[k];
  const std::span<const double> lv(lambda.data() + v0, nv);
  const ReverseProducts::EventTerms terms =
      products.event_terms(t, s.event.index, xv, s.parameters_minus, before.dparam, lv);
  // The events this one scheduled move with it, by their delay's derivative besides.
  if (const auto it = ev.then.empty() ? pending.end() : pending.find(ev.then);
      it != pending.end()) {
    for (std::size_t j = 0; j < grad.size(); ++j) grad[j] += it->second * terms.d_delay[j];
    mu += it->second;
    pending.erase(it);
  }
  for (std::size_t j = 0; j < grad.size(); ++j) grad[j] += terms.lambda_hp[j];
  const std::vector<double> hx_t_lambda = map.hx_transpose_times(lv);
  if (!ev.g) {
    for (std::size_t m = 0; m < nv; ++m) lambda[v0 + m] = hx_t_lambda[m];
    pending[ev.name] += mu;
    return;
  }
  const double g_dot = event_function_rate(ev, t, xv, fv);
  std::vector<double> a(nv), b(nv);
  for (std::size_t m = 0; m < nv; ++m) {
    const double em = 1e-6 * std::max(std::abs(xv[m]), 1.0);
    std::copy(xv.begin(), xv.end(), a.begin());
    std::copy(xv.begin(), xv.end(), b.begin());
    a[m] += em;
    b[m] -= em;
    const double g_x = (ev.g(t, a) - ev.g(t, b)) / (2.0 * em);
    lambda[v0 + m] = hx_t_lambda[m] - mu * g_x / g_dot;
  }
  for (std::size_t j = 0; j < grad.size(); ++j) grad[j] -= mu * terms.g_p[j] / g_dot;
}

// The solver's linear multistep method: the adjoint is CVODES'.
int adjoint_lmm(const solvers::IntegratorOptions& o) {
  if (o.method != solvers::Method::cvode_bdf && o.method != solvers::Method::cvode_adams) {
    throw std::invalid_argument("--solver " + solvers::method_name(o.method) +
                                ": the adjoint is CVODES'; give cvode-bdf or cvode-adams");
  }
  return o.method == solvers::Method::cvode_adams ? CV_ADAMS : CV_BDF;
}

// The events before T that split the run into segments, in time order: the command events in
// the run loop's order (time, then name) and the vehicle events at the times the nominal run
// located them.
std::vector<Break> breaks_before(const simulator::Scenario& sc,
                                 const std::vector<VehicleEventAt>& vehicle_events, double T) {
  std::vector<std::size_t> order(sc.time_events.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& ea = sc.time_events[a];
    const auto& eb = sc.time_events[b];
    return ea.t_s != eb.t_s ? ea.t_s < eb.t_s : ea.name < eb.name;
  });
  std::vector<Break> out;
  for (const std::size_t i : order) {
    if (sc.time_events[i].t_s < T) out.push_back({sc.time_events[i].t_s, false, i});
  }
  for (const VehicleEventAt& e : vehicle_events) out.push_back({e.t, true, e.index});
  std::stable_sort(out.begin(), out.end(),
                   [](const Break& a, const Break& b) { return a.t < b.t; });
  return out;
}

// One adjoint pass; `integrate_all` off, only the parameters the forward pass read get a
// quadrature, and `missed` says whether the backward pass found another with a nonzero product
// (a point the forward steps never read but an interpolated state did).
class AdjointPass {
 public:
  AdjointPass(const GradientProblem& p, bool integrate_all)
      : p_(p),
        lmm_(adjoint_lmm(p.nominal.solver)),
        breaks_(breaks_before(p.nominal, check_events(p), p.objective.time_s)),
        products_(p),
        run_(products_.run()),
        vehicle_maps_(p.nominal.vehicle->vehicle_events(p.nominal.dml_perturbations)),
        integrate_all_(integrate_all) {
    user_.products = &products_;
  }

  GradientResult run(bool& missed) {
    const std::size_t n = products_.state_size();
    const std::size_t np = products_.num_params();
    std::vector<double> y = forward();
    gather_integrated();
    std::vector<double> integrals(user_.integrated.size(), 0.0);
    std::vector<double> lambda(n), grad(np, 0.0);
    result_.value = terminal(y, lambda, grad) * p_.objective.to_output;
    backward(lambda, integrals, grad);
    for (std::size_t k = 0; k < integrals.size(); ++k) grad[user_.integrated[k]] += integrals[k];
    missed = user_.missed;
    // lambda(0)^T dy0/dp.
    for (std::size_t j = 0; j < np; ++j) {
      if (p_.is_dml[j]) continue;
      const std::vector<double> s0 = products_.initial_sensitivity(j);
      for (std::size_t i = 0; i < n && i < s0.size(); ++i) grad[j] += lambda[i] * s0[i];
    }
    result_.gradient.resize(np);
    for (std::size_t j = 0; j < np; ++j) result_.gradient[j] = grad[j] * p_.objective.to_output;
    result_.segments = segments_.size();
    result_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    result_.integrated = user_.integrated.size();
    return result_;
  }

 private:
  // The forward pass segment by segment, storing checkpoints: the state at T.
  std::vector<double> forward() {
    const simulator::Scenario& sc = p_.nominal;
    std::vector<double> y = simulator::initial_state(sc);
    products_.difference_unreached(0.0, y);
    double t = 0.0;
    products_.note_reads(!integrate_all_);
    for (std::size_t k = 0; k <= breaks_.size(); ++k) {
      Segment s;
      if (k > 0) apply_break(breaks_[k - 1], t, y, s);
      s.t0 = t;
      s.t1 = k < breaks_.size() ? std::max(t, breaks_[k].t) : p_.objective.time_s;
      s.y0 = y;
      s.parameters = run_.parameters;
      s.dparam = products_.dparam();
      if (s.t1 > s.t0) {
        s.solver = std::make_unique<Cvodes>(ctx_.get(), lmm_, user_, s.t0, y, sc.solver);
        s.solver->forward(s.t1, y);
        result_.forward_steps += s.solver->forward_steps;
      }
      t = s.t1;
      segments_.push_back(std::move(s));
    }
    products_.note_reads(false);
    return y;
  }

  // lambda(T) and the explicit part of the gradient: c_x and c_p at T, and at a stop tau(p),
  // g(tau, x(tau)) = 0 with g the stop's column less its threshold, also the time's move,
  // dJ/dp = c_x s + c_p - (c_dot / g_dot) (g_x s + g_p) (as forward sensitivities shift the
  // last row). The objective's value, SI.
  double terminal(std::span<const double> y, std::span<double> lambda, std::span<double> grad) {
    const double T = p_.objective.time_s;
    const double value = products_.objective(T, y, lambda, grad);
    if (!p_.objective.at_stop) return value;
    const simulator::StopCondition& stop = p_.nominal.stops.at(p_.objective.stop);
    std::vector<double> g_x(lambda.size(), 0.0), g_p(grad.size(), 0.0);
    products_.column(T, y, stop.column, g_x, g_p);
    const double g_dot = products_.column_rate(T, y, stop.column);
    if (!(std::abs(g_dot) > 0.0)) {
      throw std::runtime_error("the stop (" + stop.reason + ") at t = " + std::to_string(T) +
                               " s: its column does not cross the threshold (zero rate)");
    }
    const double k = products_.column_rate(T, y, p_.objective.column) / g_dot;
    for (std::size_t i = 0; i < lambda.size(); ++i) {
      // What is left of a cancellation within rounding of its terms is zero (the stop's own
      // column, whose value at the stop is the threshold whatever p is).
      const double terms = std::abs(lambda[i]) + std::abs(k * g_x[i]);
      lambda[i] -= k * g_x[i];
      if (std::abs(lambda[i]) <= 8.0 * std::numeric_limits<double>::epsilon() * terms) {
        lambda[i] = 0.0;
      }
    }
    for (std::size_t j = 0; j < grad.size(); ++j) grad[j] -= k * g_p[j];
    return value;
  }

  // The event b at t, as the run loop applies it: a vehicle's map on its states and the run
  // parameters, or a command event's changes.
  void apply_break(const Break& b, double t, std::vector<double>& y, Segment& s) {
    s.event = b;
    if (b.vehicle) {
      const std::size_t v0 = eom::kRigidBodyStates;
      s.y_minus = y;
      s.parameters_minus = run_.parameters;
      const std::span<double> xv(y.data() + v0, p_.nominal.vehicle->num_vehicle_states());
      products_.event_dparam(t, b.index, xv, run_.parameters);
      vehicle_maps_[b.index].apply(t, xv, run_.parameters);
      return;
    }
    for (const auto& ch : p_.nominal.time_events[b.index].changes) {
      double& v = run_.parameters[ch.slot];
      v = ch.increment ? v + ch.value_si : ch.value_si;
    }
    products_.command_dparam(b.index);
  }

  void gather_integrated() {
    const std::size_t np = products_.num_params();
    if (integrate_all_) {
      user_.integrated.resize(np);
      for (std::size_t j = 0; j < np; ++j) user_.integrated[j] = j;
    } else {
      user_.integrated = products_.integrated_params();
    }
    user_.is_integrated.assign(np, 0);
    for (const std::size_t j : user_.integrated) user_.is_integrated[j] = 1;
    user_.full.assign(np, 0.0);
  }

  // From T back to 0 through the segments: lambda(0) into lambda, the quadratures into
  // integrals, the events' terms into grad.
  void backward(std::span<double> lambda, std::span<double> integrals, std::span<double> grad) {
    // lambda^T (h_x f- - f+) of scheduled events, waiting for the event that scheduled them.
    std::map<std::string, double> pending;
    for (std::size_t k = segments_.size(); k-- > 0;) {
      Segment& s = segments_[k];
      run_.parameters = s.parameters;
      products_.dparam() = s.dparam;
      // What was taken at (t, y) belongs to the segment after: its run parameters and
      // d(run parameters)/dp, which a command event changes with the state unchanged.
      user_.jac_t = std::numeric_limits<double>::quiet_NaN();
      products_.new_segment();
      if (s.solver) {
        s.solver->backward(ctx_.get(), lmm_, s.t1, s.t0, lambda, integrals, p_.nominal.solver);
        result_.backward_steps += s.solver->backward_steps;
        s.solver.reset();
      }
      if (k == 0) break;
      if (s.event.vehicle) {
        vehicle_jump(products_, run_, vehicle_maps_[s.event.index], s, segments_[k - 1], lambda,
                     grad, pending);
      } else {
        command_jump(s, segments_[k - 1], lambda, grad);
      }
    }
  }

  // The command event at s.t0: a parameter that moves its time adds lambda^T (f- - f+) dtau/dp.
  void command_jump(const Segment& s, const Segment& before, std::span<const double> lambda,
                    std::span<double> grad) {
    const std::vector<double> dtau = products_.event_time_derivatives(s.event.index);
    if (std::none_of(dtau.begin(), dtau.end(), [](double d) { return d != 0.0; })) return;
    const std::size_t n = lambda.size();
    std::vector<double> f_minus(n), f_plus(n);
    run_.parameters = before.parameters;
    products_.f(s.t0, s.y0, f_minus);
    run_.parameters = s.parameters;
    products_.f(s.t0, s.y0, f_plus);
    double jump = 0.0;
    for (std::size_t i = 0; i < n; ++i) jump += lambda[i] * (f_minus[i] - f_plus[i]);
    for (std::size_t j = 0; j < grad.size(); ++j) grad[j] += jump * dtau[j];
  }

  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  const GradientProblem& p_;
  int lmm_;
  std::vector<Break> breaks_;
  ReverseProducts products_;
  models::VehicleRunState& run_;
  std::vector<models::VehicleEvent> vehicle_maps_;
  bool integrate_all_;
  User user_;
  solvers::sundials::Context ctx_;
  std::vector<Segment> segments_;  // after ctx_: their solvers go first
  GradientResult result_;
};

GradientResult attempt(const GradientProblem& p, bool integrate_all, bool& missed) {
  AdjointPass pass(p, integrate_all);
  return pass.run(missed);
}

}  // namespace

namespace {

// The gradient with the trim (if any) held.
GradientResult held_trim_gradient(const GradientProblem& p) {
  bool missed = false;
  GradientResult r = attempt(p, false, missed);
  if (!missed) return r;
  const double first_s = r.wall_time_s;
  r = attempt(p, true, missed);
  r.wall_time_s += first_s;
  return r;
}

}  // namespace

GradientResult gradient(const GradientProblem& p) {
  if (!p.retrim) return held_trim_gradient(p);
  // The trim's unknowns ride along as case parameters; their gradient dJ/dz gives the trim's
  // term (adjoint/trim.hpp).
  const auto start = std::chrono::steady_clock::now();
  const GradientProblem with_unknowns = with_trim_unknowns(p);
  GradientResult r = held_trim_gradient(with_unknowns);
  const std::size_t np = p.names.size();
  const std::vector<double> dj_dz(r.gradient.begin() + static_cast<std::ptrdiff_t>(np),
                                  r.gradient.end());
  r.gradient.resize(np);
  r.integrated -= std::min(r.integrated, dj_dz.size());
  add_trim_term(p, dj_dz, r.gradient);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace gnomon::adjoint
