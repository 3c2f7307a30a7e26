// The costs inside one solver step: a right-hand side per vehicle, and the Jacobian three ways
// (automatic differentiation, colored forward differences, plain forward differences). The
// state is taken after one second of the case's own flight, so the aerodynamics are active
// (several cases start at rest, where the airspeed-dependent terms vanish).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bench/case_state.hpp"
#include "bench/rhs_timing.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "solvers/fd_jacobian.hpp"

namespace {

using gnomon::simulator::Scenario;

using Setup = gnomon::bench::CaseState;

std::unique_ptr<Setup> make_setup(const std::string& id, std::string& error) {
  // "examples/NAME.case": a bundled example case, not a check case (cases/examples/).
  const std::string where =
      id.find('/') == std::string::npos ? id : gnomon::runner::data_dir() + "/cases/" + id;
  return gnomon::bench::fly_one_second(where, error);
}

void Rhs(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = make_setup(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  gnomon::bench::time_rhs(state, *s);
}
BENCHMARK_CAPTURE(Rhs, sphere_atmos_06, "atmos_06");
BENCHMARK_CAPTURE(Rhs, cannonball_atmos_09, "atmos_09");
BENCHMARK_CAPTURE(Rhs, brick_atmos_03, "atmos_03");
BENCHMARK_CAPTURE(Rhs, f16_atmos_11, "atmos_11");
// The cost of Dryden turbulence: the same F-16 (SAS and autopilot on) without and with it.
BENCHMARK_CAPTURE(Rhs, f16_atmos_13p1, "atmos_13p1");
BENCHMARK_CAPTURE(Rhs, f16_turbulence, "examples/f16_turbulence.case");
BENCHMARK_CAPTURE(Rhs, rocket_atmos_17, "atmos_17");

// The turbulence terms alone, as the right-hand side adds them (at 10 013 ft, medium/high
// altitude form; at 500 ft, the low-altitude form with its powers).
void DrydenTerms(benchmark::State& state, double altitude_m) {
  namespace env = gnomon::environment;
  env::Turbulence c;
  c.model = env::TurbulenceModel::dryden;
  c.wind_speed_20ft_m_s = 15.4;
  const auto x0 = env::dryden_initial_states(c);
  std::vector<double> x(x0.begin(), x0.end()), xdot(x.size());
  double h = altitude_m;
  for (auto _ : state) {
    const auto p = env::dryden_parameters(c, h);
    const auto g = env::dryden_gust_body<double>(p, x);
    env::dryden_derivatives<double>(p, 173.0 + g(0), x, xdot);
    h += 1e-9;
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(DrydenTerms, high_altitude, 3052.0);
BENCHMARK_CAPTURE(DrydenTerms, low_altitude, 152.0);

void JacobianAD(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = make_setup(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  Eigen::MatrixXd jac;
  for (auto _ : state) {
    s->system.jacobian(s->t, s->y, jac);
    benchmark::DoNotOptimize(jac.data());
  }
  state.counters["n"] = static_cast<double>(s->y.size());
}
BENCHMARK_CAPTURE(JacobianAD, brick_atmos_03, "atmos_03");
BENCHMARK_CAPTURE(JacobianAD, f16_atmos_11, "atmos_11");

// What the implicit solvers do with --jacobian fd: columns sharing no row perturbed together.
void JacobianColoredFD(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = make_setup(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  gnomon::solvers::ColoredFdJacobian fd(
      gnomon::solvers::make_csc_pattern(s->y.size(), s->system.sparsity), s->c.solver.atol);
  std::vector<double> f0(s->y.size()), values(fd.pattern().nnz());
  s->system.rhs(s->t, s->y, f0);
  for (auto _ : state) {
    fd.evaluate(s->system.rhs, s->t, s->y, f0, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["colors"] = fd.num_colors();
}
BENCHMARK_CAPTURE(JacobianColoredFD, brick_atmos_03, "atmos_03");
BENCHMARK_CAPTURE(JacobianColoredFD, f16_atmos_11, "atmos_11");

// One column per right-hand side, the baseline the coloring improves on.
void JacobianPlainFD(benchmark::State& state, const char* id) {
  std::string error;
  const auto s = make_setup(id, error);
  if (!s) return state.SkipWithError(error.c_str());
  const std::size_t n = s->y.size();
  std::vector<double> f0(n), f1(n), yp = s->y;
  Eigen::MatrixXd jac(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  s->system.rhs(s->t, s->y, f0);
  for (auto _ : state) {
    for (std::size_t j = 0; j < n; ++j) {
      const double h = std::sqrt(1e-16) * std::max(std::abs(s->y[j]), 1.0);
      yp[j] = s->y[j] + h;
      s->system.rhs(s->t, yp, f1);
      yp[j] = s->y[j];
      for (std::size_t i = 0; i < n; ++i) {
        jac(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (f1[i] - f0[i]) / h;
      }
    }
    benchmark::DoNotOptimize(jac.data());
  }
}
BENCHMARK_CAPTURE(JacobianPlainFD, brick_atmos_03, "atmos_03");
BENCHMARK_CAPTURE(JacobianPlainFD, f16_atmos_11, "atmos_11");

}  // namespace
