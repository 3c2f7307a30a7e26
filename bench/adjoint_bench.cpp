// The adjoint gradient of case 13.1's altitude at 20 s by every point of F16_aero's tables
// against the plain run of the same case, in one bench run (docs/adjoint.md quotes both through
// bench/bench_table.py). The problem is built once, outside the timed loop, as is the plain
// run's scenario.
#include <benchmark/benchmark.h>

#include "adjoint/gradient.hpp"
#include "scenario/case_spec.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace {

void PlainRun(benchmark::State& state) {
  const gnomon::simulator::Scenario sc = gnomon::runner::load_case("atmos_13p1");
  for (auto _ : state) {
    std::size_t rows = 0;
    gnomon::simulator::run(sc, [&](std::span<const double>) { ++rows; });
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(PlainRun)->Unit(benchmark::kMillisecond);

void gradient_f16_aero(benchmark::State& state, bool hold_trim) {
  const gnomon::adjoint::GradientProblem p = gnomon::adjoint::make_problem(
      gnomon::runner::resolve_case_path("atmos_13p1"), {}, "altitudeMsl_ft@20", {"F16_aero:*"},
      gnomon::runner::UnitSystem::nasa, hold_trim);
  for (auto _ : state) {
    const gnomon::adjoint::GradientResult g = gnomon::adjoint::gradient(p);
    benchmark::DoNotOptimize(g.gradient.data());
  }
}

// `gnomon gradient atmos_13p1 --objective altitudeMsl_ft@20 --params 'F16_aero:*'` as a user
// runs it: the trim re-solved by every point (docs/adjoint.md, "Trimmed cases").
void GradientF16Aero(benchmark::State& state) {
  gradient_f16_aero(state, false);
}
BENCHMARK(GradientF16Aero)->Unit(benchmark::kMillisecond);

// The same with --hold-trim: the run from its trimmed start.
void GradientF16AeroHeldTrim(benchmark::State& state) {
  gradient_f16_aero(state, true);
}
BENCHMARK(GradientF16AeroHeldTrim)->Unit(benchmark::kMillisecond);

}  // namespace
