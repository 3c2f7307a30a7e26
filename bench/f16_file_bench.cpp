// The F-16 defined by vehicles/f16.vehicle: its right-hand side and AD Jacobian in case 11
// (open loop) and case 13.1 (SAS and autopilot on), from the state after one second of each.
// Issue 16's bar was at most 1.3 times the compiled F-16 it replaced; that was measured in one
// run of this bench beside the compiled F-16 before its removal, and the README keeps the
// figure as history (the compiled side cannot be measured again).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "bench/case_state.hpp"
#include "bench/rhs_timing.hpp"

namespace {

void Rhs(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = gnomon::bench::fly_one_second(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  gnomon::bench::time_rhs(state, *s);
}
BENCHMARK_CAPTURE(Rhs, file_atmos_11, "atmos_11");
BENCHMARK_CAPTURE(Rhs, file_atmos_13p1, "atmos_13p1");

void JacobianAD(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = gnomon::bench::fly_one_second(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  Eigen::MatrixXd jac;
  for (auto _ : state) {
    s->system.jacobian(s->t, s->y, jac);
    benchmark::DoNotOptimize(jac.data());
  }
}
BENCHMARK_CAPTURE(JacobianAD, file_atmos_13p1, "atmos_13p1");

}  // namespace
