#include "simulator/run.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "models/eom/system.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/piecewise_noise.hpp"
#include "solvers/registry.hpp"

namespace gnomon::simulator {

solvers::OdeSystem make_system(const eom::Environment& env,
                               std::shared_ptr<const models::Vehicle> vehicle,
                               const models::VehicleRunState& run) {
  solvers::OdeSystem sys;
  sys.size = eom::state_size(env, *vehicle);
  sys.quaternion_offset = static_cast<int>(eom::kQuaternion);
  const models::VehicleRunState* state = &run;
  sys.rhs = [env, vehicle, state](double t, std::span<const double> y, std::span<double> ydot) {
    eom::Snapshot<double> s;
    eom::derivatives(env, *vehicle, *state, t, y, ydot, s);
    return 0;
  };
  // Each copy of the function owns its scratch, so copies of a system never share one.
  sys.jacobian = [env, vehicle, state, scratch = eom::JacobianScratch{}](
                     double t, std::span<const double> y, Eigen::MatrixXd& jac) mutable {
    eom::jacobian(env, *vehicle, *state, t, y, jac, scratch);
    return 0;
  };
  sys.sparsity = eom::sparsity_pattern(env, *vehicle);
  return sys;
}

std::size_t num_output_columns(const models::Vehicle& vehicle) {
  return runner::nasa_columns().size() + vehicle.extra_column_names().size();
}

void output_row(const eom::Environment& env, const models::Vehicle& vehicle,
                const models::VehicleRunState& run, double t, std::span<const double> y,
                std::span<double> row_si, std::vector<double>& ydot) {
  ydot.resize(y.size());
  eom::Snapshot<double> s;
  eom::derivatives(env, vehicle, run, t, y, std::span<double>(ydot), s);
  runner::fill_nasa_columns(t, s, row_si);
  vehicle.extra_columns(s.condition, row_si.subspan(runner::nasa_columns().size()));
}

namespace {

// The vehicle's own events through the event layer: state events by root finding, and the
// events they schedule as exact time events. Each handler holds a copy of this (a loop pointer
// and the shared event list), so a handler can make the handler of the event it schedules
// without any object owning itself.
struct VehicleEventHandlers {
  events::RunLoop* loop;
  models::VehicleRunState* run;
  std::shared_ptr<const std::vector<models::VehicleEvent>> all;
  std::size_t nv;

  events::EventHandler make(std::size_t i) const {
    return [self = *this, i](events::EventContext& ctx) {
      const auto& ev = (*self.all)[i];
      ctx.note = ev.apply(ctx.t, ctx.y.subspan(eom::kRigidBodyStates, self.nv),
                          std::span<double>(self.run->parameters));
      if (ev.then.empty()) return;
      for (std::size_t j = 0; j < self.all->size(); ++j) {
        if ((*self.all)[j].name == ev.then) {
          self.loop->schedule_time_event(
              events::TimeEvent{ev.then, ctx.t + ev.then_delay_s, self.make(j)});
          return;
        }
      }
      throw std::logic_error("vehicle event " + ev.name + " schedules unknown event " + ev.then);
    };
  }
};

void add_vehicle_events(events::RunLoop& loop, const models::Vehicle& vehicle,
                        models::VehicleRunState& run) {
  const VehicleEventHandlers handlers{&loop, &run,
                                      std::make_shared<const std::vector<models::VehicleEvent>>(
                                          vehicle.vehicle_events(run.perturbations)),
                                      vehicle.num_vehicle_states()};
  const std::size_t nv = handlers.nv;
  for (std::size_t i = 0; i < handlers.all->size(); ++i) {
    const auto& ev = (*handlers.all)[i];
    if (!ev.g) continue;
    events::StateEvent se;
    se.name = ev.name;
    se.direction = ev.direction;
    se.once = true;
    se.g = [g = ev.g, nv](double t, std::span<const double> y) {
      return g(t, y.subspan(eom::kRigidBodyStates, nv));
    };
    se.apply = handlers.make(i);
    loop.add_state_event(std::move(se));
  }
}

// A command event changes this run's parameters by slot; names were resolved at build time.
events::TimeEvent command_event(const CommandEvent& ev, const models::Vehicle& vehicle,
                                models::VehicleRunState& run) {
  events::TimeEvent te;
  te.name = ev.name;
  te.t = ev.t_s;
  te.apply = [&ev, &vehicle, &run](events::EventContext& ctx) {
    for (const auto& ch : ev.changes) {
      double& p = run.parameters[ch.slot];
      const double before = p;
      const double after = ch.increment ? before + ch.value_si : ch.value_si;
      vehicle.check_parameter(ch.slot, after);
      p = after;
      if (!ctx.note.empty()) ctx.note += "; ";
      ctx.note += ch.name + " " + std::to_string(before) + " -> " + std::to_string(after) + " (SI)";
    }
  };
  return te;
}

// Each stop condition is a state event on its output column, found by root finding like every
// other; its handler ends the run. A condition that already holds at t = 0 stops the run there.
// The row buffer is this run's, shared by its conditions (the loop evaluates them in turn).
void add_stop_events(events::RunLoop& loop, const Scenario& sc,
                     const models::VehicleRunState& run) {
  if (sc.stops.empty()) return;
  struct Work {
    std::vector<double> row;
    std::vector<double> ydot;
  };
  auto work = std::make_shared<Work>();
  work->row.resize(num_output_columns(*sc.vehicle));
  for (const StopCondition& stop : sc.stops) {
    events::StateEvent se;
    se.name = "stop";
    se.direction = stop.direction;
    se.once = true;
    se.fire_if_past_at_start = true;
    se.g = [work, &sc, &run, stop](double t, std::span<const double> y) {
      output_row(sc.environment, *sc.vehicle, run, t, y, work->row, work->ydot);
      return work->row[stop.column] - stop.threshold_si;
    };
    se.apply = [reason = stop.reason](events::EventContext& ctx) {
      ctx.note = reason;
      ctx.stop = true;
    };
    loop.add_state_event(std::move(se));
  }
}

// Turbulence noise held over each sample interval, drawn at exact time events.
void add_turbulence_noise(events::RunLoop& loop, const environment::Turbulence& turbulence,
                          std::size_t turbulence_offset) {
  events::PiecewiseNoise noise;
  noise.name = "turbulence_sample";
  noise.interval_s = turbulence.sample_interval_s;
  noise.offset = turbulence_offset + environment::kGustNoise;
  noise.count = 3;
  noise.sample = [turbulence](std::uint64_t k, std::span<double> out) {
    environment::dryden_noise_sample(turbulence, k, out);
  };
  events::add_piecewise_noise(loop, std::move(noise));
}

}  // namespace

std::vector<double> initial_state(const Scenario& sc) {
  std::vector<double> y0 = eom::initial_state(sc.initial, *sc.vehicle, sc.environment);
  if (sc.environment.turbulence.active()) {
    const auto x0 = environment::dryden_initial_states(sc.environment.turbulence);
    y0.insert(y0.end(), x0.begin(), x0.end());
  }
  return y0;
}

events::RunResult run_states(const Scenario& sc, double t0, std::span<const double> y0,
                             models::VehicleRunState& state, const StateObserver& observer,
                             const SensitivityRun* sensitivity) {
  const models::Vehicle& vehicle = *sc.vehicle;
  const environment::Turbulence& turbulence = sc.environment.turbulence;
  // The method's default step limit (Radau IIA: 0.1 s, for its low-order dense output) is the
  // registry's, and does not depend on the rows kept.
  const solvers::IntegratorOptions options = solvers::with_output_policy(sc.solver);
  solvers::OdeSystem system = make_system(sc.environment, sc.vehicle, state);
  if (sensitivity) system.sensitivity = sensitivity->system;
  events::RunLoop loop(options, std::move(system));
  if (sensitivity) loop.set_sensitivity_hooks(sensitivity->hooks);
  for (const auto& ev : sc.time_events) {
    // Those before t0 are already in the run's parameters.
    if (ev.t_s >= t0) loop.add_time_event(command_event(ev, vehicle, state));
  }
  add_vehicle_events(loop, vehicle, state);
  add_stop_events(loop, sc, state);
  if (turbulence.active()) {
    add_turbulence_noise(loop, turbulence, eom::kRigidBodyStates + vehicle.num_vehicle_states());
  }
  events::RunOptions ro;
  ro.t0 = t0;
  ro.t_end = sc.end_time_s;
  ro.output_interval = sc.output_interval_s;
  return loop.run(ro, y0, [&](double t, std::span<const double> y, bool is_event) {
    if (!is_event) observer(t, y, state);
  });
}

StateAt state_at(const Scenario& sc, double t_s) {
  StateAt at;
  at.t_s = t_s;
  at.y = initial_state(sc);
  at.parameters = sc.vehicle_parameters;
  if (t_s == 0.0) return at;
  Scenario to_t = sc;
  to_t.end_time_s = t_s;
  models::VehicleRunState state =
      sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const events::RunResult r =
      run_states(to_t, 0.0, at.y, state,
                 [](double, std::span<const double>, const models::VehicleRunState&) {});
  if (r.stopped) {
    throw std::invalid_argument("the run stops at t = " + std::to_string(r.t_final) + " s (" +
                                r.stop_reason + "), before t = " + std::to_string(t_s) + " s");
  }
  at.y = r.y_final;
  at.parameters = state.parameters;
  return at;
}

RunSummary run(const Scenario& sc, const RowSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  const models::Vehicle& vehicle = *sc.vehicle;
  models::VehicleRunState state =
      vehicle.make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const std::vector<double> y0 = initial_state(sc);
  std::vector<double> row(num_output_columns(vehicle)), ydot;
  RunSummary summary;
  summary.result = run_states(
      sc, 0.0, y0, state,
      [&](double t, std::span<const double> y, const models::VehicleRunState& run_state) {
        output_row(sc.environment, vehicle, run_state, t, y, row, ydot);
        sink(row);
        ++summary.rows;
      });
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace gnomon::simulator
