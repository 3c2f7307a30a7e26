#pragma once
// A, B, C, D of x' = A dx + B du, z = C dx + D du about an operating point, in named states,
// inputs and outputs with units (docs/linearize.md).
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "linearize/flight_model.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::linearize {

// Which states, inputs and outputs to keep; empty lists mean all states, all inputs and the
// states as outputs. States left out are held at the operating point (their rows and columns are
// dropped). Outputs are state names or output column names (NASA or SI, as the CSV names them).
struct Selection {
  std::vector<std::string> states, inputs, outputs;
};

struct LinearModel {
  double t_s = 0.0;
  bool at_trim = false;
  std::vector<NamedQuantity> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;
  Eigen::VectorXd x0, u0, z0;  // the operating point in the units above
  // F(x0, u0): zero at an equilibrium; at a trim that fixes only some rates, the others.
  Eigen::VectorXd xdot0;
};

// The operating point of a scenario: its trim or initial state at t = 0, or the state at t_s on
// its trajectory, with the run's parameters there. Throws std::invalid_argument naming --at for
// a time outside [0, end time] or one the run does not reach.
struct OperatingPoint {
  double t_s = 0.0;
  bool at_trim = false;
  std::vector<double> y;  // rigid body and vehicle states (no turbulence)
  std::vector<double> parameters;
};
OperatingPoint operating_point(const simulator::Scenario& scenario, double t_s);

// Throws std::invalid_argument naming the option (--states, --inputs, --outputs) and the unknown
// name.
LinearModel linearize(const FlightModel& model, const OperatingPoint& point,
                      const Selection& selection);

// x at the operating point.
std::vector<double> flight_states_at(const FlightModel& model, const OperatingPoint& point);

}  // namespace gnomon::linearize
