#pragma once
// The products of the adjoint with the run's derivatives, per run (it holds the run state and
// every buffer, so the products allocate nothing once warm):
//   - lambda^T df/dy, from the exact Jacobian (one forward AD pass with n directions);
//   - lambda^T df/dp for every parameter: DAVE-ML variables and table points by the tap
//     (dml::AdjointTap): one AD pass seeded on the tabulated outputs and the variables the
//     parameters offset, giving d(f)/d(output), then scattered onto the points each lookup read
//     with their interpolation weights, so the cost is that of the touched points, not of the
//     parameters; case parameters by central differences of f between their perturbed
//     scenarios (as forward sensitivities take them);
//   - the objective column's derivatives by the state and the parameters at its time.
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "adjoint/problem.hpp"
#include "core/scalar.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/eom/system.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::adjoint {

// The tap's seeds of problem's DAVE-ML parameters, by slot: one flag per variable (a table
// point seeds its table's output), empty for a model no parameter names.
std::vector<std::vector<std::uint8_t>> tap_seeds(const GradientProblem& problem);
// The scenario's perturbations with every seeded slot's a copy tapped into `tap` (`seeded`
// and `tap` must outlive them).
models::Perturbations tapped_perturbations(const simulator::Scenario& sc,
                                           const std::vector<std::vector<std::uint8_t>>& seeded,
                                           dml::AdjointTap& tap);

class ReverseProducts {
 public:
  explicit ReverseProducts(const GradientProblem& problem);
  ReverseProducts(const ReverseProducts&) = delete;
  ReverseProducts& operator=(const ReverseProducts&) = delete;

  std::size_t state_size() const { return n_; }
  std::size_t num_params() const { return problem_.names.size(); }
  // The run state the integration uses (its parameters change at command events).
  models::VehicleRunState& run() { return run_; }
  // Per case parameter: d(run parameters)/dp, which command events change.
  std::vector<std::vector<double>>& dparam() { return dparam_; }
  // The run parameters or dparam changed: nothing taken at an earlier (t, y) is reused.
  void new_segment() { chain_valid_ = false; }

  void f(double t, std::span<const double> y, std::span<double> ydot);
  // While on, f() and jacobian() note which table points the run reads (the tap records double
  // evaluations too): the points never read have no parameter integral.
  void note_reads(bool on) { noting_reads_ = on; }
  // Parameters whose integral may be nonzero: the points noted, every other parameter.
  std::vector<std::size_t> integrated_params() const;
  void jacobian(double t, std::span<const double> y, Eigen::MatrixXd& jac);
  // The backward pass's Jacobian: with DAVE-ML parameters, the same AD pass also gives
  // lambda-free d(f)/d(seed) for add_lambda_fp at the same (t, y), by the tap's chain mode
  // (dml::AdjointTap): 17 state directions plus one per tapped model output, the seeds' own
  // directions inside the model only. Checked once against a separate tap pass; where it does
  // not fit in one AD value or disagrees, the two separate passes.
  void backward_jacobian(double t, std::span<const double> y, Eigen::MatrixXd& jac);
  // out[j] += scale * lambda^T df/dp_j at (t, y) for every parameter j.
  void add_lambda_fp(double t, std::span<const double> y, std::span<const double> lambda,
                     double scale, std::span<double> out);
  // The objective column at (t, y): its value (SI), dc/dy into dc_dy and += its explicit
  // derivative by each parameter into out.
  double objective(double t, std::span<const double> y, std::span<double> dc_dy,
                   std::span<double> out) {
    return column(t, y, problem_.objective.column, dc_dy, out);
  }
  // The same for any column of gnomon run (the time column: t, no derivatives), the vehicle's
  // own columns by AD as NASA's.
  double column(double t, std::span<const double> y, std::size_t c, std::span<double> dc_dy,
                std::span<double> out);
  // d(column c)/dt along the trajectory at (t, y): central differences over t +- e, y +- e f.
  double column_rate(double t, std::span<const double> y, std::size_t c);
  // d(initial state)/dp_j of case parameter j (name index), from the perturbed scenarios.
  std::vector<double> initial_sensitivity(std::size_t name) const;
  // d(event time)/dp for the command event `index` of the scenario, by name (0 for DAVE-ML).
  std::vector<double> event_time_derivatives(std::size_t index) const;
  // A command event's effect on the case parameters' d(run parameters)/dp.
  void command_dparam(std::size_t index);
  // The case parameters' side of a vehicle event i at time t, from the state's vehicle part
  // xv and the run parameters just before it, through the perturbed scenarios' own event maps
  // (as forward sensitivities take them). event_dparam: d(run parameters)/dp after the event
  // (call it in the forward pass, before the nominal map applies). event_terms, by name: with
  // lv the adjoint's vehicle part just after the event, lambda_hp = lv^T dh/dp, g_p = dg/dp at
  // fixed state (0 for a scheduled event) and d(delay)/dp of the event it schedules, from
  // dparam as it was before the event.
  struct EventTerms {
    std::vector<double> lambda_hp, g_p, d_delay;
  };
  void event_dparam(double t, std::size_t i, std::span<const double> xv,
                    std::span<const double> params);
  EventTerms event_terms(double t, std::size_t i, std::span<const double> xv,
                         std::span<const double> params,
                         const std::vector<std::vector<double>>& dparam_before,
                         std::span<const double> lv) const;
  // DAVE-ML parameters whose variable or table the right-hand side's AD evaluation does not
  // reach at (t, y) — a model a vehicle evaluates once per run, in double (a vehicle file's
  // static models, mass properties) — are differenced instead, between scenarios with the
  // offset +-h (h = sensitivity::kRelativeStep), as forward sensitivities take them.
  void difference_unreached(double t, std::span<const double> y);

 private:
  struct Side {
    const simulator::Scenario* scenario = nullptr;
    models::VehicleRunState run;
    std::vector<models::VehicleEvent> events;
  };
  // The perturbed maps at (xv, params +- h dparam) of case parameter j: the vehicle states and
  // run parameters after the event on either side.
  void event_sides(double t, std::size_t i, std::size_t j, std::span<const double> xv,
                   std::span<const double> params, const std::vector<double>& dparam,
                   std::vector<double>& xa, std::vector<double>& xb, std::vector<double>& pa,
                   std::vector<double>& pb) const;
  // A DAVE-ML parameter the tap reaches whose offset also moves a vehicle event's threshold,
  // delay or set state value (a fuel capacity): its event terms, between the events built
  // with the offset +-h.
  struct EventParam {
    std::size_t name = 0;
    double h = 0.0;
    std::vector<models::VehicleEvent> plus, minus;
  };
  void find_event_params();
  struct CaseParam {
    std::size_t name = 0;
    double h = 0.0;
    bool rhs_dependent = false;
    // It reaches f only through the run parameters (an [initial] or [event] key, the trim's
    // unknowns): in the chained pass, their derivatives d(run parameters)/dp ride as directions
    // of their own after the state's (ParameterTangents), where they are not differenced.
    bool tangent = false;
    bool dml = false;  // a DAVE-ML parameter differenced (its initial state does not move)
    Side plus, minus;
  };
  // One AD pass through f (and, with `column`, the objective column) with the tap's window
  // [w0, w0 + width): the state carries width zero directions.
  void tap_pass(double t, std::span<const double> y, std::uint32_t w0, bool column);
  // The chained pass: jac, and d(f)/d(output) into fo_; false when it did not fit.
  bool chain_pass(double t, std::span<const double> y, Eigen::MatrixXd& jac);
  // Whether the chain agrees with a separate tap pass at (t, y) (one call, the first).
  bool chain_agrees(double t, std::span<const double> y, Eigen::MatrixXd& jac);
  void chain_products(std::span<const double> lambda, double scale, std::span<double> out);
  // g = d(result)/d(seed k) scattered onto the parameters it stands for.
  void scatter(std::size_t seed, double g, std::span<double> out) const;
  void follow(const CaseParam& c, Side& side, double sign, std::size_t j) const;
  // += column c's explicit derivative by every parameter at (t, y): the tap's seeds (its passes
  // fill cols_ with the seeds' directions) and the differenced case parameters.
  void add_column_parameter_terms(double t, std::span<const double> y, std::size_t c,
                                  std::span<double> out);
  // += column c's derivative by the differenced case parameters (with_dml: the differenced
  // DAVE-ML ones too), between their perturbed run states.
  void add_case_column_terms(double t, std::span<const double> y, std::size_t c, bool with_dml,
                             std::span<double> out);
  // The columns of the AD pass just made (snap_ad_): NASA's into cols_, the vehicle's own into
  // extras_ (Vehicle::extra_columns_of_pass); column c of them.
  void fill_columns(double t);
  const AD& column_of_pass(std::size_t c) const {
    return c < cols_.size() ? cols_[c] : extras_[c - cols_.size()];
  }
  void begin_noting();
  void end_noting();

  const GradientProblem& problem_;
  const simulator::Scenario& sc_;
  std::size_t n_ = 0;
  dml::AdjointTap tap_;
  std::uint32_t width_ = static_cast<std::uint32_t>(kMaxDerivatives);  // of a tap pass
  bool noting_reads_ = false;
  std::vector<std::uint8_t> read_;                    // by name: a point noted
  std::vector<std::vector<std::uint8_t>> seeded_;     // by slot, per variable
  std::vector<std::vector<std::int32_t>> var_param_;  // by slot, per variable: name or -1
  std::vector<std::vector<std::vector<std::int32_t>>> point_param_;  // by slot, table, point
  models::VehicleRunState run_;
  std::vector<CaseParam> case_;
  std::vector<EventParam> event_dml_;
  std::deque<simulator::Scenario> offset_scenarios_;  // of the differenced DAVE-ML parameters
  std::vector<std::vector<double>> dparam_;           // by case parameter

  // The chained pass: 0 untried, 1 in use, -1 off; its width; the (t, y) its products are for.
  int chain_state_ = 0;
  Eigen::Index chain_width_ = kMaxDerivatives;
  bool chain_valid_ = false;
  double chain_t_ = 0.0;
  std::vector<double> chain_y_;
  std::size_t outputs_ = 0;
  std::vector<double> fo_, go_;        // d(f_i)/d(output j) at [i * outputs_ + j]; lambda^T of it
  std::vector<std::size_t> tangents_;  // the case_ entries with `tangent`
  std::vector<double> fk_;             // d(f_i)/d(tangents_[k]) at [i * tangents_.size() + k]
  models::ParameterTangents ptan_;
  // The run state's parameter tangents for a chained pass of this width (none without
  // tangents); the pass resets the run state's pointer after it.
  void seed_tangents(std::size_t width);
  eom::JacobianScratch jac_scratch_;

  std::vector<AD> ya_, yd_, cols_, extras_;
  eom::Snapshot<AD> snap_ad_;
  eom::Snapshot<double> snap_;
  std::vector<double> fa_, fb_, row_a_, row_b_, ydot_row_;
};

}  // namespace gnomon::adjoint
