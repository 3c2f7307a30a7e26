#pragma once
// A perturbation of the flight states flown twice: in the nonlinear simulation (the perturbed
// run minus the unperturbed one, both from the operating point) and by the linear model
// (e^{A t} dx0). Their difference is second order in the perturbation's size.
#include <vector>

#include <Eigen/Dense>

#include "linearize/linear_model.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::linearize {

struct Response {
  std::vector<double> times_s;  // since the operating point
  Eigen::MatrixXd nonlinear;    // one row per time, one column per flight state
  Eigen::MatrixXd linear;
};

// `model` must be linearised over every flight state (an empty Selection's states). The runs
// use the scenario's solver, command events after the operating point and output interval;
// turbulence is left out. A run that stops early shortens both.
Response response(const simulator::Scenario& scenario, const OperatingPoint& point,
                  const LinearModel& model, const Eigen::VectorXd& dx0, double duration_s);

// The perturbation from NAME=VALUE items (state names, the model's units). Throws
// std::invalid_argument naming --response for an unknown name or a bad number.
Eigen::VectorXd perturbation(const LinearModel& model, const std::vector<std::string>& items);

}  // namespace gnomon::linearize
