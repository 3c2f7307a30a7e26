#pragma once
// One sensitivity run's tangent model: the sensitivity right-hand side, the jumps of the
// sensitivities at every event and the derivatives of the output rows. Made per run (it holds
// the buffers the right-hand side reuses, so that allocates nothing), beside the run's own
// VehicleRunState, which the run loop's event handlers change and this reads.
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/scalar.hpp"
#include "models/eom/rigid_body.hpp"
#include "sensitivity/parameters.hpp"
#include "simulator/run.hpp"

namespace gnomon::sensitivity {

class Tangent {
 public:
  // `run` is the nominal run's state, which must outlive this.
  Tangent(const Problem& problem, const models::VehicleRunState& run);
  Tangent(const Tangent&) = delete;
  Tangent& operator=(const Tangent&) = delete;

  std::size_t num_params() const { return params_.size(); }
  std::size_t state_size() const { return n_; }

  // The system and hooks for simulator::run_states; they point into this.
  simulator::SensitivityRun make_run(std::span<const double> y0);

  // d(row)/dp_j (SI per the parameter's unit) into drow[j * columns + c], for the row at (t, y)
  // with the sensitivities the loop last handed over (observe). Allocates nothing.
  void row_derivatives(double t, std::span<const double> y, std::span<double> drow);

  // The run's parameter tangents, which the run state of the nominal run must point to
  // (VehicleRunState::parameter_tangents): set during this class's own AD passes only.
  const models::ParameterTangents& parameter_tangents() const { return ptan_; }
  // Points the nominal run's state at this class's parameter tangents and at perturbations
  // holding its DAVE-ML offsets' forward seeds (dml::ForwardSeeds; the same models and offsets,
  // so its double evaluations are unchanged). Call once, before the run.
  void attach(models::VehicleRunState& run) const;

  // The event times' derivatives so far, d(tau)/dp_j, by event name (last firing).
  const std::map<std::string, std::vector<double>>& event_time_derivatives() const {
    return event_dtau_;
  }

 private:
  // Sets the AD state to y with `width` derivative directions, direction jj of component k
  // being direction(jj, k).
  // The run parameters are seeded too: direction jj is parameter first + jj, whose dparam
  // enters f through the vehicle's parameters when it is differentiated by AD (Param::by_ad).
  template <class Direction>
  void seed_state(std::span<const double> y, std::size_t first, std::size_t width,
                  Direction direction) {
    const std::size_t slots = run_.parameters.size();
    for (std::size_t k = 0; k < slots; ++k) {
      for (std::size_t jj = 0; jj < width; ++jj) {
        const Param& p = params_[first + jj];
        ptan_.d[k * width + jj] = p.by_ad || p.seeded ? p.dparam[k] : 0.0;
      }
    }
    ptan_.width = width;
    for (std::size_t k = 0; k < n_; ++k) {
      ya_[k].value() = y[k];
      auto& d = ya_[k].derivatives();
      d.resize(static_cast<Eigen::Index>(width));
      for (std::size_t jj = 0; jj < width; ++jj)
        d[static_cast<Eigen::Index>(jj)] = direction(jj, k);
    }
  }
  // One of a parameter's perturbed scenarios with a run state of its own, whose parameters
  // follow the nominal run's plus or minus step * dparam.
  struct Side {
    const simulator::Scenario* scenario = nullptr;
    models::VehicleRunState run;
    std::vector<models::VehicleEvent> events;
  };
  struct Param {
    double h = 0.0;
    double scale = 1.0;  // Parameter::scale
    bool rhs_dependent = false;
    // Reaches f only through the initial state and the vehicle's parameters (an [initial] or
    // [event] key): df/dp is the AD pass's, seeded with dparam. Otherwise (the vehicle or the
    // environment rebuilt, a DAVE-ML offset) it is a difference between the perturbed scenarios.
    bool by_ad = false;
    // A DAVE-ML offset of a model the right-hand side evaluates: df/dp by AD, through its
    // forward seed (dml::ForwardSeeds), the vehicle's own columns by differences.
    bool seeded = false;
    bool rhs_by_differences() const { return rhs_dependent && !by_ad && !seeded; }
    Side plus, minus;
    std::vector<double> dparam;  // d(run parameters)/dp
    double dtau_row = 0.0;       // d(t)/dp of the last row (nonzero at a stop)
  };

  int rhs(double t, std::span<const double> y, std::span<const double* const> s,
          std::span<double* const> sdot);
  void before_event(double t, std::span<const double> y);
  void after_event(double t, const std::string& name, int state_index, std::span<const double> y,
                   std::span<double> s);
  // Sets a side's run parameters for the nominal run's current ones.
  void follow(Param& p, Side& side, double sign) const;
  void f_nominal(double t, std::span<const double> y, std::span<double> f);
  void f_side(Param& p, Side& side, double sign, double t, std::span<const double> y,
              std::span<double> f);
  void row_side(Param& p, Side& side, double sign, double t, std::span<const double> y,
                std::span<double> row);

  // d(row)/dp_j at (t, y) along the sensitivities S (s[j * n + k]): every column by AD (the
  // NASA columns and the vehicle's own, with the parameters' tangents and the offsets' seeds),
  // and the explicit dependence on the parameters AD does not reach by differences between
  // the perturbed scenarios at the same state.
  void row_tangent(double t, std::span<const double> y, std::span<const double> s,
                   std::span<double> drow);
  // The largest step e such that e |s_j| stays 1e-7 of every component's own size.
  double direction_step(std::span<const double> y, std::span<const double> v) const;

  std::vector<double> state_event_dtau(double t, std::size_t event, std::span<const double> s);
  std::vector<double> vehicle_event_jump(double t, std::size_t event, std::span<double> s);
  void command_jump(double t, const std::string& name, std::span<double> s);
  void stop_jump(double t, std::size_t stop, std::span<double> s);
  void turbulence_jump(std::span<double> s) const;
  // s_j += (h_x f- - f+) dtau_j for every j, with hf = h_x f- (f- itself for no state jump).
  void add_time_shift(std::span<const double> hf, std::span<const double> dtau,
                      std::span<double> s) const;

  const simulator::Scenario& sc_;
  const models::VehicleRunState& run_;
  bool error_control_ = true;
  double tolerance_factor_ = 1.0;
  std::size_t n_ = 0;
  std::size_t nv_ = 0;  // vehicle states
  std::size_t columns_ = 0;
  std::vector<Param> params_;
  std::vector<models::VehicleEvent> events_;
  std::size_t num_vehicle_state_events_ = 0;
  std::map<std::string, std::vector<double>> pending_dtau_;  // scheduled events' dtau/dp
  std::map<std::string, std::vector<double>> event_dtau_;

  // Work space, sized once.
  std::vector<AD> ya_, yd_, cols_ad_, extras_ad_;
  models::ParameterTangents ptan_;
  // By model slot; the perturbations the nominal run's state is given (attach) point into it,
  // so its size is fixed in the constructor.
  std::vector<dml::ForwardSeeds> forward_;
  models::Perturbations seeded_perturbations_;
  void seed_dml_offsets(const Problem& problem);
  // The forward seeds on for an AD pass over parameters [first, first + width), off after.
  void forward_seeds(std::size_t first, std::size_t width, bool active);
  eom::Snapshot<AD> snap_ad_;
  eom::Snapshot<double> snap_;
  std::vector<double> fa_, fb_, ya_plus_, ya_minus_, row_a_, row_b_, ydot_row_;
  std::vector<double> s_last_, s_row_;  // the sensitivities the loop last handed over
  std::vector<double> y_minus_, f_minus_, params_minus_;
};

}  // namespace gnomon::sensitivity
