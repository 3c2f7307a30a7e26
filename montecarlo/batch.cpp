#include "montecarlo/batch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "montecarlo/random.hpp"
#include "montecarlo/run_pool.hpp"
#include "scenario/case_file.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::montecarlo {

BatchLayout make_layout(const simulator::Scenario& nominal, const DispersionSpec& spec) {
  BatchLayout layout;
  for (const auto& d : spec.parameters) layout.input_names.push_back(d.parameter);
  layout.output_names =
      runner::column_names(runner::UnitSystem::nasa, nominal.vehicle->extra_column_names());
  std::vector<std::string> events;
  const auto add = [&](const std::string& name) {
    if (std::find(events.begin(), events.end(), name) == events.end()) events.push_back(name);
  };
  for (const auto& e : nominal.time_events) add(e.name);
  for (const auto& e : nominal.vehicle->vehicle_events()) add(e.name);
  if (!nominal.stops.empty()) add("stop");
  for (const auto& e : events) layout.event_names.push_back("event." + e + ".fired_at_s");
  return layout;
}

bool BatchSettings::keeps_trajectory(std::uint64_t run) const {
  return keep_trajectories &&
         (trajectory_runs.empty() ||
          std::binary_search(trajectory_runs.begin(), trajectory_runs.end(), run));
}

RunRecord run_one(const DispersionSpec& spec, const BatchLayout& layout,
                  const ScenarioFactory& factory, const BatchSettings& settings, std::uint64_t k) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RunRecord r;
  r.run = k;
  r.seed = run_seed(settings.seed, k);
  r.inputs = sample(spec, r.seed, k);
  r.outputs.assign(layout.output_names.size(), kNaN);
  r.event_times.assign(layout.event_names.size(), kNaN);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t width = layout.output_names.size();
  std::vector<double> last(width, kNaN);
  bool built = false;
  const bool keep = settings.keeps_trajectory(k);
  try {
    simulator::Scenario sc =
        factory(k == 0 ? std::vector<runner::Override>{} : as_overrides(spec, r.inputs));
    built = true;
    // A run whose rows are not kept needs only its last one. The rows a run writes do not
    // change its integration (tests/runner/output_grid_test.cpp), so rows at 0 and the end
    // give the same final row at a tenth of the output cost. Not with a [stop]: the run ends
    // between rows there, and its last row is the last one of the case's own grid.
    if (!keep && sc.stops.empty()) sc.output_interval_s = sc.end_time_s;
    if (simulator::num_output_columns(*sc.vehicle) != width) {
      throw std::runtime_error("the dispersed scenario has other output columns than the nominal");
    }
    // No rows are kept unless asked for: a batch run's cost is the integration alone.
    const simulator::RunSummary s = simulator::run(sc, [&](std::span<const double> row) {
      for (std::size_t i = 0; i < width; ++i) {
        last[i] = row[i] * runner::to_output_units(i, runner::UnitSystem::nasa);
      }
      if (keep) r.trajectory.insert(r.trajectory.end(), last.begin(), last.end());
    });
    r.status = "ok";
    r.outputs = last;
    r.steps = s.result.stats.steps;
    r.rhs_evals = s.result.stats.rhs_evals;
    for (const auto& entry : s.result.log) {
      const std::string field = "event." + entry.name + ".fired_at_s";
      for (std::size_t i = 0; i < layout.event_names.size(); ++i) {
        if (layout.event_names[i] == field && std::isnan(r.event_times[i])) {
          r.event_times[i] = entry.t;
        }
      }
    }
  } catch (const runner::CaseError& e) {
    const std::string m = e.what();
    r.status = m.find(": [trim]: ") != std::string::npos ? "trim_failed" : "input_rejected";
    r.message = m;
  } catch (const solvers::SolverError& e) {
    r.status = "solver_failed";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = built ? "failed" : "input_rejected";
    r.message = e.what();
  }
  if (!ok(r)) r.trajectory.clear();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
constexpr std::chrono::milliseconds kGroupCommitWindow{20};
}  // namespace

void run_batch(const DispersionSpec& spec, const BatchLayout& layout,
               const ScenarioFactory& factory, const BatchSettings& settings,
               const std::vector<std::uint64_t>& todo, unsigned threads,
               const std::function<void(std::vector<RunRecord>&&)>& consume) {
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(todo.size())));
  RunPool pool(spec, layout, factory, settings, todo, threads);
  std::size_t consumed = 0;
  while (consumed < todo.size()) {
    std::vector<RunRecord> batch = pool.wait();
    if (batch.empty()) break;  // a thread failed: finish() rethrows its error
    if (consumed + batch.size() < todo.size()) {
      // Group commit: the records finished in the next few milliseconds join this batch, so the
      // journal is synced tens of times a second rather than after every run (each fdatasync
      // costs kernel time on the cores the runs need: 7 % of a 2-thread batch's wall time on
      // this machine). A kill loses at most the runs of one window, which --resume computes.
      std::this_thread::sleep_for(kGroupCommitWindow);
      for (RunRecord& r : pool.collect(std::chrono::microseconds(0))) batch.push_back(std::move(r));
    }
    consumed += batch.size();
    try {
      consume(std::move(batch));
    } catch (...) {
      pool.stop();  // the threads finish their current run; the pool joins them
      throw;
    }
  }
  pool.finish();
}

}  // namespace gnomon::montecarlo
