#pragma once
// Trim of a vehicle file that declares it ([trim] equations = level, docs/trim-general.md) for
// straight, wings-level, unaccelerated flight at a case's initial point over the rotating
// WGS-84 Earth, as NASA's participants trim the F-16 before cases 11-16.
//
// Unknowns: pitch theta (= alpha, because the flight path is level and beta = phi = 0) and the
// two controls the vehicle declares (the F-16's longitudinal stick and throttle trims, with its
// SAS and autopilot held off). Residuals, from eom::derivatives at the state eom::initial_state
// builds:
//   u', w'  the Earth-relative acceleration as seen in the local NED frame, in body x and z.
//           Its NED components are the rates of V_N, V_E, V_D along the path, so with the body
//           x-z plane vertical these two are "speed constant" and "height rate constant"; they
//           do not depend on the body-rate convention of the initial condition (an inertial
//           body-axis u' would carry omega x v terms that differ between sim_04 and sim_05).
//   q'      the pitch angular acceleration (relative to inertial space).
// The F-16's throttle controls u', pitch controls w' (lift) and the stick controls q'. The lateral
// accelerations are not unknowns' business: a level great circle turns relative to NED.
// Solved by Newton with the exact AD Jacobian.
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::trim {

// One line naming the unknown that could not be trimmed and why.
class TrimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrimOptions {
  double tolerance = 1e-10;  // on max |residual|, SI (m/s^2, rad/s^2)
  int max_iterations = 50;
};

struct LevelFlightTrim {
  // The unknowns.
  double pitch_rad = 0.0;
  // What it means at the trim point.
  double alpha_rad = 0.0;
  double thrust_N = 0.0;
  double equivalent_airspeed_m_s = 0.0, true_airspeed_m_s = 0.0, mach = 0.0;
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();  // u', w' [m/s^2], q' [rad/s^2]
  int iterations = 0;
  // The two controls (parameters, SI) by name, and the run parameters the trim leaves
  // (controls trimmed, [trim] result parameters set).
  std::vector<std::string> control_names;
  std::vector<double> controls;
  std::vector<double> parameters;
};

// ic gives position, NED velocity, yaw, roll and the body-rate convention; its pitch is the
// first guess, and `parameters` (the run's before trim) hold the first guess of the two
// controls. The vehicle's "during" settings hold while trimming (the loop open), and the result
// has `parameters` to run from. A vehicle whose right-hand side honours
// VehicleRunState::parameter_tangents gets the exact Jacobian.
LevelFlightTrim trim_level_flight(const eom::Environment& env, const models::Vehicle& vehicle,
                                  std::span<const double> parameters,
                                  const eom::InitialCondition& ic, const TrimOptions& options = {},
                                  const models::Perturbations& perturbations = {});

// The residual and its Jacobian with respect to (pitch, the two controls) at one point.
struct TrimEvaluation {
  Eigen::Vector3d residual;
  Eigen::Matrix3d jacobian;
  double alpha_rad = 0.0, equivalent_airspeed_m_s = 0.0, true_airspeed_m_s = 0.0, mach = 0.0;
};
// The level trim's residual and Jacobian for a vehicle that declares it, at x = (pitch, its
// first control, its second control), the "during" settings held; exposed for tests.
TrimEvaluation evaluate_level_trim(const eom::Environment& env, const models::Vehicle& vehicle,
                                   std::span<const double> parameters,
                                   const eom::InitialCondition& ic, const Eigen::Vector3d& x,
                                   const models::Perturbations& perturbations = {});

// The run parameters the level trim leaves when its unknowns are x = (pitch, the two controls):
// `parameters` with the controls at x and the [trim] result parameters read at x's state (the
// adjoint differentiates the run by x through them, docs/adjoint.md "Trimmed cases").
std::vector<double> level_trim_parameters(const eom::Environment& env,
                                          const models::Vehicle& vehicle,
                                          std::span<const double> parameters,
                                          const eom::InitialCondition& ic, const Eigen::Vector3d& x,
                                          const models::Perturbations& perturbations = {});

}  // namespace gnomon::trim
