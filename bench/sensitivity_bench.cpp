// Forward sensitivities for 10 parameters of case 13.1 against the plain run of the same case
// (docs/sensitivity.md quotes both through bench/bench_table.py). The problem (the perturbed
// scenarios and their trims) is built once, outside the timed loop, and so is the scenario of
// the plain run.
#include <benchmark/benchmark.h>

#include "scenario/case_spec.hpp"
#include "scenario/scenario_builder.hpp"
#include "sensitivity/run.hpp"

namespace {

// The solver's work beside the time: the cost of a sensitivity run is steps x cost per step.
void count(benchmark::State& state, const gnomon::solvers::IntegratorStats& s) {
  state.counters["steps"] = static_cast<double>(s.steps);
  state.counters["rhs"] = static_cast<double>(s.rhs_evals);
  state.counters["newton"] = static_cast<double>(s.newton_iters);
}

void time_sensitivities(benchmark::State& state, const gnomon::sensitivity::Problem& p) {
  for (auto _ : state) {
    std::size_t rows = 0;
    const auto r = gnomon::sensitivity::run(
        p, [&](std::span<const double>, std::span<const double>) { ++rows; });
    benchmark::DoNotOptimize(rows);
    count(state, r.run.result.stats);
  }
}

const std::vector<std::string>& ten_parameters() {
  static const std::vector<std::string> p = {
      "initial.altitude_ft",          "initial.velocity_ned_ft_s[0]",
      "initial.velocity_ned_ft_s[1]", "initial.euler_deg[0]",
      "initial.euler_deg[2]",         "initial.body_rate_deg_s[0]",
      "F16_inertia:vrsPositionOfCM",  "event.altitude_step.altitude_command_ft",
      "event.altitude_step.time_s",   "F16_aero:cm"};
  return p;
}

void PlainRun(benchmark::State& state) {
  const gnomon::simulator::Scenario sc = gnomon::runner::load_case("atmos_13p1");
  for (auto _ : state) {
    std::size_t rows = 0;
    const auto r = gnomon::simulator::run(sc, [&](std::span<const double>) { ++rows; });
    benchmark::DoNotOptimize(rows);
    count(state, r.result.stats);
  }
}
BENCHMARK(PlainRun)->Unit(benchmark::kMillisecond);

void Sensitivities10(benchmark::State& state) {
  const gnomon::sensitivity::Problem p = gnomon::sensitivity::make_problem(
      gnomon::runner::resolve_case_path("atmos_13p1"), {}, ten_parameters());
  time_sensitivities(state, p);
}
BENCHMARK(Sensitivities10)->Unit(benchmark::kMillisecond);

// Ten parameters that all reach f through the initial state and the vehicle's parameters
// (docs/sensitivity.md): their df/dp is the AD pass's, no parameter needs the perturbed
// scenarios' right-hand sides.
const std::vector<std::string>& ten_ad_parameters() {
  static const std::vector<std::string> p = {"initial.altitude_ft",
                                             "initial.velocity_ned_ft_s[0]",
                                             "initial.velocity_ned_ft_s[1]",
                                             "initial.euler_deg[0]",
                                             "initial.euler_deg[1]",
                                             "initial.euler_deg[2]",
                                             "initial.body_rate_deg_s[0]",
                                             "initial.body_rate_deg_s[1]",
                                             "event.altitude_step.altitude_command_ft",
                                             "event.altitude_step.time_s"};
  return p;
}

void Sensitivities10ByAD(benchmark::State& state) {
  const gnomon::sensitivity::Problem p = gnomon::sensitivity::make_problem(
      gnomon::runner::resolve_case_path("atmos_13p1"), {}, ten_ad_parameters());
  time_sensitivities(state, p);
}
BENCHMARK(Sensitivities10ByAD)->Unit(benchmark::kMillisecond);

// What a user waits for besides the run: the case read and trimmed 21 times.
void Sensitivities10Setup(benchmark::State& state) {
  const std::string path = gnomon::runner::resolve_case_path("atmos_13p1");
  for (auto _ : state) {
    const auto p = gnomon::sensitivity::make_problem(path, {}, ten_parameters());
    benchmark::DoNotOptimize(p.parameters.data());
  }
}
BENCHMARK(Sensitivities10Setup)->Unit(benchmark::kMillisecond);

// Case 17 with 10 initial conditions: no trim, so no parameter reaches the right-hand side and
// the sensitivity right-hand side is the AD pass alone.
const std::vector<std::string>& ten_initial_conditions() {
  static const std::vector<std::string> p = {
      "initial.latitude_deg",         "initial.longitude_deg",
      "initial.altitude_m",           "initial.velocity_ned_ft_s[0]",
      "initial.velocity_ned_ft_s[1]", "initial.velocity_ned_ft_s[2]",
      "initial.euler_deg[0]",         "initial.euler_deg[1]",
      "initial.euler_deg[2]",         "initial.body_rate_deg_s[1]"};
  return p;
}

void PlainRun17(benchmark::State& state) {
  const gnomon::simulator::Scenario sc = gnomon::runner::load_case("atmos_17");
  for (auto _ : state) {
    std::size_t rows = 0;
    const auto r = gnomon::simulator::run(sc, [&](std::span<const double>) { ++rows; });
    benchmark::DoNotOptimize(rows);
    count(state, r.result.stats);
  }
}
BENCHMARK(PlainRun17)->Unit(benchmark::kMillisecond);

void Sensitivities10Initial17(benchmark::State& state) {
  const gnomon::sensitivity::Problem p = gnomon::sensitivity::make_problem(
      gnomon::runner::resolve_case_path("atmos_17"), {}, ten_initial_conditions());
  time_sensitivities(state, p);
}
BENCHMARK(Sensitivities10Initial17)->Unit(benchmark::kMillisecond);

}  // namespace
