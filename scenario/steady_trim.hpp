#pragma once
// A case's [trim] for a vehicle-file vehicle (docs/trim-general.md): what to trim for, read
// from the case file, and the trim run against the scenario the case builds.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "models/trim/steady_flight.hpp"
#include "scenario/case_file.hpp"
#include "simulator/scenario.hpp"

namespace gnomon::runner {

struct SteadyTrimRequest {
  std::optional<double> flight_path_angle_rad, airspeed_m_s;  // default: [initial] velocity's
  double turn_rate_rad_s = 0.0;
  struct Hold {
    std::string name;
    int line = 0;
  };
  std::vector<Hold> hold;
  bool free_airspeed = false, free_flight_path_angle = false;
  trim::SteadyFlightOptions options;
  int line = 0;  // of [trim]
  bool operator==(const SteadyTrimRequest&) const = default;
};

SteadyTrimRequest read_steady_trim(const CaseFile& cf);

// The trim the request asks for, from the scenario's initial point, course and attitude (first
// guesses) with the vehicle's declared controls and free quantities. Throws CaseError for a
// hold that is not a control (naming its line) and trim::TrimError, naming the case file and
// its [trim] line, when no trim exists.
trim::SteadyFlightTrim trim_steady(const simulator::Scenario& sc, const SteadyTrimRequest& request);

// The scenario starts from the trim: its state and its controls.
void apply_steady_trim(const trim::SteadyFlightTrim& t, simulator::Scenario& sc);

// For a scenario a steady trim built (Scenario::steady_trim): its unknowns at the solution; the
// trim's residual there with `perturbations` (trim::evaluate_steady_flight), and its Jacobian
// with the scenario's own; and the state and run parameters the trim gives at other unknowns
// x, not solved again, set in `sc` (the derivatives of the trim, forward and adjoint).
Eigen::VectorXd steady_unknowns(const simulator::Scenario& sc);
Eigen::VectorXd steady_residual(const simulator::Scenario& sc,
                                const models::Perturbations& perturbations);
Eigen::MatrixXd steady_jacobian(const simulator::Scenario& sc);
void set_steady_unknowns(simulator::Scenario& sc, const Eigen::VectorXd& x);

}  // namespace gnomon::runner
