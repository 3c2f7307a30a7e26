#pragma once
// The solver registry: one entry per method with its name, what it can do and its factory.
// The runner, the harness, the CLI and the tests ask it; nothing else lists the methods.
// Adding an integrator: see solvers/README.md ("Adding an integrator").
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "solvers/integrator.hpp"

namespace gnomon::solvers {

enum class Family { cvode, arkode, ida, radau5, erk };

// How good the method's output between steps is.
enum class DenseOutput {
  // As accurate as the steps (CVODE/IDA's interpolating polynomials, ARKODE's Hermite of
  // degree 5): output times do not need to constrain the steps.
  step_order,
  // Below the order of the steps (Radau IIA's degree-3 collocation polynomial against order 5):
  // unless the caller chose a step limit, steps are kept within kLowOrderDenseMaxStep_s, the
  // check cases' output and reference grid, so their rows carry the method's full order
  // (with_output_policy). A fixed value, not the output interval: the rows kept must not change
  // the integration.
  below_step_order,
};

using Factory = std::unique_ptr<Integrator> (*)(const IntegratorOptions&, const OdeSystem&);

struct MethodInfo {
  Method method;
  const char* name;         // as on the command line and in case files: "cvode-bdf"
  const char* description;  // one line, for help texts
  Family family;
  bool fixed_step;     // takes IntegratorOptions::fixed_step_s > 0
  bool dae;            // poses the ODE as an index-1 DAE (quaternion norm as a constraint)
  bool root_finding;   // locates OdeSystem::roots
  bool sensitivities;  // integrates OdeSystem::sensitivity (CVODES, IDAS)
  DenseOutput dense_output;
  // Supported IntegratorOptions::linear_solver and ::jacobian values; empty for an explicit
  // method, which solves no linear systems and ignores both options.
  std::span<const LinearSolver> linear_solvers;
  std::span<const JacobianKind> jacobians;
  Factory make;  // options are already checked against the capabilities above

  bool supports(LinearSolver ls) const;
  bool supports(JacobianKind jk) const;
};

// Every registered method, in a fixed order (the order of Method).
std::span<const MethodInfo> registered_methods();

// The entry of m; every Method value has one.
const MethodInfo& method_info(Method m);

// The entry named `name`, or nullptr.
const MethodInfo* find_method(std::string_view name);

// "cvode-bdf | cvode-adams | ..." for help texts; with a filter, only the methods it accepts,
// separated by `separator`.
std::string method_names(std::string_view separator = " | ",
                         bool (*filter)(const MethodInfo&) = nullptr);

inline constexpr double kLowOrderDenseMaxStep_s = 0.1;

// The options a run integrates with: `options` with the entry's dense-output policy applied
// (see DenseOutput::below_step_order).
IntegratorOptions with_output_policy(IntegratorOptions options);

}  // namespace gnomon::solvers
