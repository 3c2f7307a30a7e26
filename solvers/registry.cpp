#include "solvers/registry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "solvers/adapters.hpp"

namespace gnomon::solvers {

namespace {

constexpr std::array<LinearSolver, 2> kDirectSolvers = {LinearSolver::dense, LinearSolver::klu};
constexpr std::array<JacobianKind, 2> kJacobians = {JacobianKind::ad, JacobianKind::fd};
constexpr std::span<const LinearSolver> kNoLinearSolver{};
constexpr std::span<const JacobianKind> kNoJacobian{};

// One entry per method, in the order of Method (method_info indexes by it).
const std::array<MethodInfo, 7> kRegistry = {{
    {Method::cvode_bdf, "cvode-bdf", "CVODE BDF, orders 1-5, variable step (stiff)", Family::cvode,
     false, false, true, true, DenseOutput::step_order, kDirectSolvers, kJacobians,
     make_cvode_integrator},
    {Method::cvode_adams, "cvode-adams",
     "CVODE Adams-Moulton, orders 1-12, variable step, Newton iteration", Family::cvode, false,
     false, true, true, DenseOutput::step_order, kDirectSolvers, kJacobians, make_cvode_integrator},
    {Method::arkode_erk, "arkode-erk",
     "ARKODE explicit Runge-Kutta (default Dormand-Prince 5(4)), adaptive or fixed step",
     Family::arkode, true, false, true, false, DenseOutput::step_order, kNoLinearSolver,
     kNoJacobian, make_arkode_integrator},
    {Method::arkode_esdirk, "arkode-esdirk",
     "ARKODE ESDIRK (default ESDIRK5(4) L-stable), adaptive or fixed step", Family::arkode, true,
     false, true, false, DenseOutput::step_order, kDirectSolvers, kJacobians,
     make_arkode_integrator},
    {Method::ida, "ida", "IDA BDF on the index-1 DAE with the unit quaternion as constraint",
     Family::ida, false, true, true, true, DenseOutput::step_order, kDirectSolvers, kJacobians,
     make_ida_integrator},
    {Method::radau5, "radau5", "Radau IIA, 3 stages, order 5 (L-stable), adaptive or fixed step",
     Family::radau5, true, false, true, false, DenseOutput::below_step_order, kDirectSolvers,
     kJacobians, make_radau5_integrator},
    {Method::erk_compensated, "erk-compensated",
     "Explicit Runge-Kutta on an ARKODE ERK table (default Dormand-Prince 5(4)) with compensated "
     "summation of the state, adaptive or fixed step (Gnomon's own)",
     Family::erk, true, false, true, false, DenseOutput::below_step_order, kNoLinearSolver,
     kNoJacobian, make_erk_compensated_integrator},
}};

std::string format_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

bool MethodInfo::supports(LinearSolver ls) const {
  return std::find(linear_solvers.begin(), linear_solvers.end(), ls) != linear_solvers.end();
}

bool MethodInfo::supports(JacobianKind jk) const {
  return std::find(jacobians.begin(), jacobians.end(), jk) != jacobians.end();
}

std::span<const MethodInfo> registered_methods() {
  return kRegistry;
}

const MethodInfo& method_info(Method m) {
  const auto i = static_cast<std::size_t>(m);
  if (i >= kRegistry.size() || kRegistry[i].method != m) {
    throw std::logic_error("solver registry: method " + std::to_string(i) + " has no entry");
  }
  return kRegistry[i];
}

const MethodInfo* find_method(std::string_view name) {
  for (const auto& entry : kRegistry) {
    if (name == entry.name) return &entry;
  }
  return nullptr;
}

std::string method_names(std::string_view separator, bool (*filter)(const MethodInfo&)) {
  std::string out;
  for (const auto& entry : kRegistry) {
    if (filter && !filter(entry)) continue;
    if (!out.empty()) out += separator;
    out += entry.name;
  }
  return out;
}

Method parse_method(const std::string& name) {
  if (const MethodInfo* entry = find_method(name)) return entry->method;
  throw std::invalid_argument("unknown method '" + name + "' (valid: " + method_names(", ") + ")");
}

std::string method_name(Method m) {
  return method_info(m).name;
}

IntegratorOptions with_output_policy(IntegratorOptions options) {
  if (method_info(options.method).dense_output == DenseOutput::below_step_order &&
      options.max_step_s == 0.0 && options.fixed_step_s == 0.0) {
    options.max_step_s = kLowOrderDenseMaxStep_s;
  }
  return options;
}

std::unique_ptr<Integrator> make_integrator(const IntegratorOptions& options,
                                            const OdeSystem& system) {
  const MethodInfo& entry = method_info(options.method);
  if (!(options.fixed_step_s >= 0.0) || std::isinf(options.fixed_step_s)) {
    throw SolverError(std::string(entry.name) +
                      ": fixed step size (IntegratorOptions::fixed_step_s) must be > 0 (got " +
                      format_number(options.fixed_step_s) + ")");
  }
  if (options.fixed_step_s > 0.0 && !entry.fixed_step) {
    throw SolverError(std::string(entry.name) +
                      ": fixed step size (IntegratorOptions::fixed_step_s) is not supported, the "
                      "method chooses its own steps; methods that take one: " +
                      method_names(", ", [](const MethodInfo& m) { return m.fixed_step; }));
  }
  if (system.sensitivity.num_params > 0 && !entry.sensitivities) {
    throw SolverError(std::string(entry.name) +
                      ": no forward sensitivities; methods that have them: " +
                      method_names(", ", [](const MethodInfo& m) { return m.sensitivities; }));
  }
  return entry.make(options, system);
}

void Integrator::sensitivities(std::span<double>) {
  throw SolverError(name() + ": no forward sensitivities");
}

void Integrator::dense_sensitivities(double, std::span<double>) {
  throw SolverError(name() + ": no forward sensitivities");
}

void Integrator::reinitialize_sensitivities(std::span<const double>) {
  throw SolverError(name() + ": no forward sensitivities");
}

}  // namespace gnomon::solvers
