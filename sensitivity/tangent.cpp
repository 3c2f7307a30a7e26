#include "sensitivity/tangent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/eom/system.hpp"
#include "scenario/dml_parameters.hpp"
#include "sensitivity/initial_tangent.hpp"
#include "simulator/output_columns.hpp"

namespace gnomon::sensitivity {

Tangent::Tangent(const Problem& problem, const models::VehicleRunState& run)
    : sc_(problem.nominal),
      run_(run),
      error_control_(problem.error_control),
      tolerance_factor_(problem.tolerance_factor) {
  const models::Vehicle& vehicle = *sc_.vehicle;
  n_ = eom::state_size(sc_.environment, vehicle);
  nv_ = vehicle.num_vehicle_states();
  columns_ = simulator::num_output_columns(vehicle);
  events_ = vehicle.vehicle_events(sc_.dml_perturbations);
  num_vehicle_state_events_ = static_cast<std::size_t>(
      std::count_if(events_.begin(), events_.end(), [](const auto& e) { return bool(e.g); }));
  const std::size_t slots = sc_.vehicle_parameters.size();
  params_.resize(problem.parameters.size());
  for (std::size_t j = 0; j < params_.size(); ++j) {
    Param& p = params_[j];
    const PerturbedScenarios& ps = problem.perturbed[j];
    p.h = problem.parameters[j].step;
    p.scale = problem.parameters[j].scale;
    const auto side = [](Side& s, const simulator::Scenario& sc) {
      s.scenario = &sc;
      s.run = sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
      s.events = sc.vehicle->vehicle_events(sc.dml_perturbations);
    };
    side(p.plus, ps.plus);
    side(p.minus, ps.minus);
    if (ps.plus.vehicle_parameters.size() != slots || ps.minus.vehicle_parameters.size() != slots ||
        p.plus.events.size() != events_.size() || p.minus.events.size() != events_.size() ||
        eom::state_size(ps.plus.environment, *ps.plus.vehicle) != n_ ||
        eom::state_size(ps.minus.environment, *ps.minus.vehicle) != n_) {
      throw std::invalid_argument("--param " + problem.parameters[j].name +
                                  ": changes the vehicle's parameters, events or states");
    }
    p.dparam.resize(slots);
    bool any = false;
    for (std::size_t k = 0; k < slots; ++k) {
      p.dparam[k] = (ps.plus.vehicle_parameters[k] - ps.minus.vehicle_parameters[k]) / (2.0 * p.h);
      any = any || p.dparam[k] != 0.0;
    }
    p.rhs_dependent = !problem.parameters[j].initial_only || any;
    p.by_ad = problem.parameters[j].through_parameters;
  }
  seed_dml_offsets(problem);
  ptan_.d.assign(slots * static_cast<std::size_t>(kMaxDerivatives), 0.0);
  ya_.resize(n_);
  yd_.resize(n_);
  fa_.resize(n_);
  fb_.resize(n_);
  ya_plus_.resize(n_);
  ya_minus_.resize(n_);
  row_a_.resize(columns_);
  row_b_.resize(columns_);
  ydot_row_.resize(n_);
  cols_ad_.resize(runner::nasa_columns().size());
  extras_ad_.resize(columns_ - cols_ad_.size());
  s_last_.resize(n_ * params_.size());
  s_row_.resize(n_ * params_.size());
}

void Tangent::seed_dml_offsets(const Problem& problem) {
  const auto refs = sc_.vehicle->dml_models();
  forward_.resize(refs.size());
  for (std::size_t j = 0; j < params_.size(); ++j) {
    const std::string& name = problem.parameters[j].name;
    if (!runner::is_dml_parameter(name) || params_[j].by_ad) continue;
    const runner::DmlTarget target = runner::find_dml_parameter(*sc_.vehicle, name);
    if (target.kind == runner::DmlTarget::Kind::uncertain || refs[target.slot].evaluated_once) {
      continue;
    }
    const dml::Model& m = *refs[target.slot].model;
    dml::ForwardSeeds& f = forward_[target.slot];
    f.seeded.resize(m.variables().size(), 0);
    dml::ForwardSeeds::Seed seed;
    seed.direction = static_cast<std::uint32_t>(j);
    if (target.kind == runner::DmlTarget::Kind::table_point) {
      seed.table = static_cast<std::uint32_t>(target.index);
      seed.flat = static_cast<std::uint32_t>(target.flat);
      seed.var = static_cast<std::uint32_t>(m.index(m.tables()[target.index].output));
    } else {
      seed.var = static_cast<std::uint32_t>(target.index);
    }
    f.seeded[seed.var] = 1;
    f.seeds.push_back(seed);
    params_[j].seeded = true;
  }
  seeded_perturbations_ = sc_.dml_perturbations;
  seeded_perturbations_.resize(refs.size());
  for (std::size_t slot = 0; slot < refs.size(); ++slot) {
    if (forward_[slot].seeds.empty()) continue;
    const auto& p = seeded_perturbations_[slot];
    auto copy = p ? std::make_shared<dml::Perturbation>(*p)
                  : std::make_shared<dml::Perturbation>(*refs[slot].model);
    copy->set_forward_seeds(&forward_[slot]);
    seeded_perturbations_[slot] = std::move(copy);
  }
}

void Tangent::attach(models::VehicleRunState& run) const {
  run.parameter_tangents = &ptan_;
  const bool any = std::any_of(forward_.begin(), forward_.end(),
                               [](const dml::ForwardSeeds& f) { return !f.seeds.empty(); });
  if (any) run.perturbations = seeded_perturbations_;
}

void Tangent::forward_seeds(std::size_t first, std::size_t width, bool active) {
  for (dml::ForwardSeeds& f : forward_) {
    f.first = static_cast<std::uint32_t>(first);
    f.width = static_cast<std::uint32_t>(width);
    f.active = active && !f.seeds.empty();
  }
}

simulator::SensitivityRun Tangent::make_run(std::span<const double> y0) {
  simulator::SensitivityRun r;
  solvers::SensitivitySystem& ss = r.system;
  ss.num_params = params_.size();
  ss.error_control = error_control_;
  ss.tolerance_factor = tolerance_factor_;
  ss.s0.resize(n_ * params_.size());
  ss.scale.resize(params_.size());
  for (std::size_t j = 0; j < params_.size(); ++j) {
    const Param& p = params_[j];
    const std::vector<double> s0 =
        initial_sensitivity(sc_, *p.plus.scenario, *p.minus.scenario, p.h);
    if (s0.size() != n_ || y0.size() != n_) {
      throw std::logic_error("sensitivity: the initial states differ in size");
    }
    std::copy(s0.begin(), s0.end(), ss.s0.begin() + static_cast<std::ptrdiff_t>(j * n_));
    ss.scale[j] = p.scale;
  }
  s_last_ = ss.s0;
  ss.rhs = [this](double t, std::span<const double> y, std::span<const double>,
                  std::span<const double* const> s,
                  std::span<double* const> sdot) { return rhs(t, y, s, sdot); };
  r.hooks.before_event = [this](double t, const std::string&, int, std::span<const double> y) {
    before_event(t, y);
  };
  r.hooks.after_event = [this](double t, const std::string& name, int index,
                               std::span<const double> y,
                               std::span<double> s) { after_event(t, name, index, y, s); };
  r.hooks.observe = [this](double, std::span<const double> s) {
    std::copy(s.begin(), s.end(), s_last_.begin());
  };
  return r;
}

int Tangent::rhs(double t, std::span<const double> y, std::span<const double* const> s,
                 std::span<double* const> sdot) {
  const std::size_t np = params_.size();
  // J s_j for every j in one AD pass per slice: the state seeded with the sensitivities as
  // its derivative directions.
  for (std::size_t first = 0; first < np; first += kMaxDerivatives) {
    const std::size_t width = std::min<std::size_t>(kMaxDerivatives, np - first);
    seed_state(y, first, width, [&](std::size_t jj, std::size_t k) { return s[first + jj][k]; });
    forward_seeds(first, width, true);
    eom::derivatives<AD>(sc_.environment, *sc_.vehicle, run_, t, ya_, yd_, snap_ad_);
    forward_seeds(first, width, false);
    ptan_.width = 0;
    for (std::size_t k = 0; k < n_; ++k) {
      const auto& d = yd_[k].derivatives();
      for (std::size_t jj = 0; jj < width; ++jj) {
        sdot[first + jj][k] = d.size() == 0 ? 0.0 : d[static_cast<Eigen::Index>(jj)];
      }
    }
  }
  // df/dp_j of the parameters AD does not reach: central differences of the right-hand side
  // between the perturbed scenarios.
  for (std::size_t j = 0; j < np; ++j) {
    Param& p = params_[j];
    if (!p.rhs_by_differences()) continue;
    f_side(p, p.plus, +1.0, t, y, fa_);
    f_side(p, p.minus, -1.0, t, y, fb_);
    for (std::size_t k = 0; k < n_; ++k) sdot[j][k] += (fa_[k] - fb_[k]) / (2.0 * p.h);
  }
  return 0;
}

void Tangent::follow(Param& p, Side& side, double sign) const {
  for (std::size_t k = 0; k < p.dparam.size(); ++k) {
    side.run.parameters[k] = run_.parameters[k] + sign * p.h * p.dparam[k];
  }
}

void Tangent::f_nominal(double t, std::span<const double> y, std::span<double> f) {
  eom::derivatives<double>(sc_.environment, *sc_.vehicle, run_, t, y, f, snap_);
}

void Tangent::f_side(Param& p, Side& side, double sign, double t, std::span<const double> y,
                     std::span<double> f) {
  follow(p, side, sign);
  eom::derivatives<double>(side.scenario->environment, *side.scenario->vehicle, side.run, t, y, f,
                           snap_);
}

void Tangent::row_side(Param& p, Side& side, double sign, double t, std::span<const double> y,
                       std::span<double> row) {
  follow(p, side, sign);
  simulator::output_row(side.scenario->environment, *side.scenario->vehicle, side.run, t, y, row,
                        ydot_row_);
}

// A component's size is its magnitude (at least 1), except a position's when y is the full
// state: the position in ECEF is some 6.4e6 m, and 1e-7 of that (0.6 m) is no longer a small
// step for an altitude-hold autopilot; 1e-7 of 1e4 m (1 mm) is, and stays well above the
// position's rounding (1e-9 m).
double Tangent::direction_step(std::span<const double> y, std::span<const double> v) const {
  double ratio = 0.0;
  const bool full_state = y.size() == n_;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double size = full_state && k < 3 ? 1e4 : std::max(std::abs(y[k]), 1.0);
    ratio = std::max(ratio, std::abs(v[k]) / size);
  }
  return ratio > 0.0 ? 1e-7 / ratio : 0.0;
}

void Tangent::row_tangent(double t, std::span<const double> y, std::span<const double> s,
                          std::span<double> drow) {
  const std::size_t np = params_.size();
  const std::size_t nasa = cols_ad_.size();
  for (std::size_t first = 0; first < np; first += kMaxDerivatives) {
    const std::size_t width = std::min<std::size_t>(kMaxDerivatives, np - first);
    seed_state(y, first, width,
               [&](std::size_t jj, std::size_t k) { return s[(first + jj) * n_ + k]; });
    forward_seeds(first, width, true);
    eom::derivatives<AD>(sc_.environment, *sc_.vehicle, run_, t, ya_, yd_, snap_ad_);
    runner::fill_nasa_columns<AD>(t, snap_ad_, cols_ad_);
    // The vehicle's own columns, from the same pass.
    sc_.vehicle->extra_columns_of_pass(snap_ad_.condition, std::span<AD>(extras_ad_));
    forward_seeds(first, width, false);
    ptan_.width = 0;
    for (std::size_t c = 0; c < columns_; ++c) {
      const auto& d = c < nasa ? cols_ad_[c].derivatives() : extras_ad_[c - nasa].derivatives();
      for (std::size_t jj = 0; jj < width; ++jj) {
        drow[(first + jj) * columns_ + c] = d.size() == 0 ? 0.0 : d[static_cast<Eigen::Index>(jj)];
      }
    }
  }
  for (std::size_t j = 0; j < np; ++j) {
    Param& p = params_[j];
    if (!p.rhs_by_differences()) continue;
    row_side(p, p.plus, +1.0, t, y, row_a_);
    row_side(p, p.minus, -1.0, t, y, row_b_);
    for (std::size_t c = 0; c < columns_; ++c) {
      drow[j * columns_ + c] += (row_a_[c] - row_b_[c]) / (2.0 * p.h);
    }
  }
}

void Tangent::row_derivatives(double t, std::span<const double> y, std::span<double> drow) {
  row_tangent(t, y, s_last_, drow);
  // The last row of a run a stop condition ended: its time moves with p as well.
  bool shifted = false;
  for (const Param& p : params_) shifted = shifted || p.dtau_row != 0.0;
  if (!shifted) return;
  const double e = trajectory_step(t);
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t + e, y, row_a_, ydot_row_);
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t - e, y, row_b_, ydot_row_);
  for (std::size_t j = 0; j < params_.size(); ++j) {
    for (std::size_t c = 0; c < columns_; ++c) {
      drow[j * columns_ + c] += (row_a_[c] - row_b_[c]) / (2.0 * e) * params_[j].dtau_row;
    }
  }
}

void Tangent::before_event(double t, std::span<const double> y) {
  y_minus_.assign(y.begin(), y.end());
  f_minus_.resize(n_);
  f_nominal(t, y, f_minus_);
  params_minus_ = run_.parameters;
}

void Tangent::after_event(double t, const std::string& name, int state_index,
                          std::span<const double> y, std::span<double> s) {
  f_nominal(t, y, fb_);  // f+ with the parameters the event left
  if (name == "stop" && state_index >= static_cast<int>(num_vehicle_state_events_)) {
    stop_jump(t, static_cast<std::size_t>(state_index) - num_vehicle_state_events_, s);
    return;
  }
  if (name == "turbulence_sample" && state_index < 0) {
    turbulence_jump(s);
    return;
  }
  for (std::size_t i = 0; i < events_.size(); ++i) {
    if (events_[i].name == name) {
      event_dtau_[name] = vehicle_event_jump(t, i, s);
      return;
    }
  }
  for (const auto& ev : sc_.time_events) {
    if (ev.name == name) {
      command_jump(t, name, s);
      return;
    }
  }
  throw std::logic_error("sensitivity: no jump rule for the event " + name);
}

void Tangent::add_time_shift(std::span<const double> hf, std::span<const double> dtau,
                             std::span<double> s) const {
  for (std::size_t j = 0; j < params_.size(); ++j) {
    if (dtau[j] == 0.0) continue;
    for (std::size_t k = 0; k < n_; ++k) s[j * n_ + k] += (hf[k] - fb_[k]) * dtau[j];
  }
}

// dtau/dp_j = -(g_x s_j + g_p) / (g_x f- + g_t) for the vehicle's state event i.
std::vector<double> Tangent::state_event_dtau(double t, std::size_t i, std::span<const double> s) {
  const std::size_t v0 = eom::kRigidBodyStates;
  const models::VehicleEvent& ev = events_[i];
  const std::span<const double> xv(y_minus_.data() + v0, nv_);
  std::vector<double> a(nv_), b(nv_), dtau(params_.size(), 0.0);
  const auto along = [&](std::span<const double> v, double e) {
    for (std::size_t k = 0; k < nv_; ++k) {
      a[k] = xv[k] + e * v[k];
      b[k] = xv[k] - e * v[k];
    }
  };
  const double e = trajectory_step(t);
  along(std::span<const double>(f_minus_.data() + v0, nv_), e);
  const double gdot = (ev.g(t + e, a) - ev.g(t - e, b)) / (2.0 * e);
  for (std::size_t j = 0; j < params_.size(); ++j) {
    const Param& p = params_[j];
    const std::span<const double> sv = s.subspan(j * n_ + v0, nv_);
    const double es = direction_step(xv, sv);
    double dg = 0.0;
    if (es > 0.0) {
      along(sv, es);
      dg = (ev.g(t, a) - ev.g(t, b)) / (2.0 * es);
    }
    dg += (p.plus.events[i].g(t, xv) - p.minus.events[i].g(t, xv)) / (2.0 * p.h);
    dtau[j] = -dg / gdot;
  }
  return dtau;
}

// x+ = h(x-, p) at tau(p): s+ = h_x s- + h_p + (h_x f- - f+) dtau/dp, with
// dtau/dp = -(g_x s- + g_p) / (g_x f- + g_t) for a state event g = 0 and, for the event it
// schedules, the same plus the delay's derivative. The vehicle's jump maps and event functions
// act on its own states and parameters; h_x and g_x times a vector are central differences along
// it (affine maps, as every bundled vehicle's, are exact to rounding), h_p and g_p differences
// between the perturbed scenarios' maps at the same state.
std::vector<double> Tangent::vehicle_event_jump(double t, std::size_t i, std::span<double> s) {
  const std::size_t np = params_.size();
  const std::size_t v0 = eom::kRigidBodyStates;
  const models::VehicleEvent& ev = events_[i];
  const std::span<const double> xv(y_minus_.data() + v0, nv_);
  std::vector<double> a(nv_), b(nv_), pa, pb;
  // Along a vehicle-state direction v with step e, through the nominal map.
  const auto along = [&](std::span<const double> v, double e) {
    for (std::size_t k = 0; k < nv_; ++k) {
      a[k] = xv[k] + e * v[k];
      b[k] = xv[k] - e * v[k];
    }
  };
  std::vector<double> dtau(np, 0.0);
  if (ev.g) {
    dtau = state_event_dtau(t, i, s);
  } else if (auto it = pending_dtau_.find(ev.name); it != pending_dtau_.end()) {
    dtau = it->second;
  }
  // h_x f-: the rigid body and turbulence states do not jump.
  std::vector<double> hf = f_minus_;
  {
    const std::span<const double> fv(f_minus_.data() + v0, nv_);
    const double e = direction_step(xv, fv);
    for (std::size_t k = 0; k < nv_; ++k) hf[v0 + k] = 0.0;
    if (e > 0.0) {
      along(fv, e);
      pa = params_minus_;
      pb = params_minus_;
      ev.apply(t, a, pa);
      ev.apply(t, b, pb);
      for (std::size_t k = 0; k < nv_; ++k) hf[v0 + k] = (a[k] - b[k]) / (2.0 * e);
    }
  }
  std::vector<double> jumped(nv_), dparam;
  for (std::size_t j = 0; j < np; ++j) {
    Param& p = params_[j];
    const std::span<double> sv = s.subspan(j * n_ + v0, nv_);
    // h_x s- (the parameters as they were, so that h_x acts on the state alone) ...
    std::fill(jumped.begin(), jumped.end(), 0.0);
    const double es = direction_step(xv, sv);
    if (es > 0.0) {
      along(sv, es);
      pa = params_minus_;
      pb = params_minus_;
      ev.apply(t, a, pa);
      ev.apply(t, b, pb);
      for (std::size_t k = 0; k < nv_; ++k) jumped[k] = (a[k] - b[k]) / (2.0 * es);
    }
    // ... plus h_p, and the run parameters' derivatives after the jump.
    pa = params_minus_;
    pb = params_minus_;
    for (std::size_t k = 0; k < pa.size(); ++k) {
      pa[k] += p.h * p.dparam[k];
      pb[k] -= p.h * p.dparam[k];
    }
    std::copy(xv.begin(), xv.end(), a.begin());
    std::copy(xv.begin(), xv.end(), b.begin());
    p.plus.events[i].apply(t, a, pa);
    p.minus.events[i].apply(t, b, pb);
    for (std::size_t k = 0; k < nv_; ++k) sv[k] = jumped[k] + (a[k] - b[k]) / (2.0 * p.h);
    for (std::size_t k = 0; k < pa.size(); ++k) p.dparam[k] = (pa[k] - pb[k]) / (2.0 * p.h);
  }
  add_time_shift(hf, dtau, s);
  if (!ev.then.empty()) {
    std::vector<double> next = dtau;
    for (std::size_t j = 0; j < np; ++j) {
      const Param& p = params_[j];
      next[j] += (p.plus.events[i].then_delay_s - p.minus.events[i].then_delay_s) / (2.0 * p.h);
    }
    pending_dtau_[ev.then] = std::move(next);
  }
  return dtau;
}

// A command event changes parameters only: the state is continuous (h_x = I), and its time
// may be a parameter (event.NAME.time_s).
void Tangent::command_jump(double, const std::string& name, std::span<double> s) {
  const auto index =
      static_cast<std::size_t>(std::find_if(sc_.time_events.begin(), sc_.time_events.end(),
                                            [&](const auto& e) { return e.name == name; }) -
                               sc_.time_events.begin());
  std::vector<double> dtau(params_.size(), 0.0);
  for (std::size_t j = 0; j < params_.size(); ++j) {
    Param& p = params_[j];
    const simulator::CommandEvent& plus = p.plus.scenario->time_events[index];
    const simulator::CommandEvent& minus = p.minus.scenario->time_events[index];
    dtau[j] = (plus.t_s - minus.t_s) / (2.0 * p.h);
    for (std::size_t c = 0; c < plus.changes.size() && c < minus.changes.size(); ++c) {
      const double dv = (plus.changes[c].value_si - minus.changes[c].value_si) / (2.0 * p.h);
      double& dp = p.dparam[plus.changes[c].slot];
      dp = plus.changes[c].increment ? dp + dv : dv;
    }
  }
  add_time_shift(f_minus_, dtau, s);
  event_dtau_[name] = dtau;
}

// The run ends at tau(p) where g = column - threshold crosses zero: the last row's state has
// the total derivative s + f dtau/dp, and its time dtau/dp.
void Tangent::stop_jump(double t, std::size_t stop, std::span<double> s) {
  const simulator::StopCondition& sc = sc_.stops.at(stop);
  const double e = trajectory_step(t);
  for (std::size_t k = 0; k < n_; ++k) {
    ya_plus_[k] = y_minus_[k] + e * f_minus_[k];
    ya_minus_[k] = y_minus_[k] - e * f_minus_[k];
  }
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t + e, ya_plus_, row_a_, ydot_row_);
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t - e, ya_minus_, row_b_, ydot_row_);
  const double gdot = (row_a_[sc.column] - row_b_[sc.column]) / (2.0 * e);
  std::vector<double> drow(columns_ * params_.size());
  row_tangent(t, y_minus_, s, drow);
  std::vector<double> dtau(params_.size(), 0.0);
  for (std::size_t j = 0; j < params_.size(); ++j) {
    dtau[j] = -drow[j * columns_ + sc.column] / gdot;
    for (std::size_t k = 0; k < n_; ++k) s[j * n_ + k] += f_minus_[k] * dtau[j];
    params_[j].dtau_row = dtau[j];
  }
  event_dtau_["stop"] = dtau;
}

// The held noise takes a new sample that depends on neither the state nor the parameters.
void Tangent::turbulence_jump(std::span<double> s) const {
  const std::size_t noise = eom::kRigidBodyStates + nv_ + environment::kGustNoise;
  for (std::size_t j = 0; j < params_.size(); ++j) {
    for (std::size_t k = noise; k < noise + 3 && k < n_; ++k) s[j * n_ + k] = 0.0;
  }
}

}  // namespace gnomon::sensitivity
