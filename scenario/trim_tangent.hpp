#pragma once
// A trimmed scenario's trim as its derivatives need it (forward sensitivities' perturbed
// scenarios, the adjoint's trim term): the trim solves R(z, p) = 0 for its unknowns z, the
// level trim's (pitch, its two controls) or the steady-flight trim's (attitude, controls, a
// freed airspeed or flight-path angle), with R_z of full column rank at the solution.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "models/vehicles/vehicle.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::runner {

struct TrimForm {
  std::vector<std::string> names;  // of the unknowns
  Eigen::VectorXd z;               // at the solution
  // The scenario the trim would have built had it stopped at x, with `perturbations` (not
  // solved again).
  std::function<simulator::Scenario(const Eigen::VectorXd& x,
                                    const models::Perturbations& perturbations)>
      scenario_at;
  // R(z, p) at the solution with a run's perturbations of the models, and R_z there.
  std::function<Eigen::VectorXd(const models::Perturbations&)> residual;
  std::function<Eigen::MatrixXd()> jacobian;
};

// The form of sc's trim (Scenario::trim or Scenario::steady_trim); sc must outlive it. Throws
// std::logic_error for a scenario that does not trim.
TrimForm trim_form(const simulator::Scenario& sc);

// dz/dp = -(R_z^T R_z)^-1 R_z^T R_p for a DAVE-ML offset whose perturbations at +-h are `plus`
// and `minus` (R_p their residuals' central difference, exact for a residual linear in them).
Eigen::VectorXd trim_tangent(const TrimForm& form, const models::Perturbations& plus,
                             const models::Perturbations& minus, double h);

}  // namespace gnomon::runner
