#pragma once
// Trim of any vehicle for steady flight: straight at a given flight-path angle, or a steady,
// coordinated turn at a given rate about the local vertical (docs/trim-general.md).
//
// Unknowns: the pitch angle, the yaw of the body off the course (sideslip in still air), the
// bank angle in a turn (wings level when straight), the controls the vehicle declares (vehicle
// parameters, bounded by their limits), and the airspeed and flight-path angle when the
// vehicle or the case frees them (a glider has no thrust to hold either).
// Equations: the path acceleration in body axes, a = C_body_ned (d/dt v_ned in the
// wander-azimuth frame - turn_rate z x v_ned), which is zero for straight flight along a great
// circle at constant speed and climb angle and for a steady turn (the body at rest, or turning
// at turn_rate about the vertical, in the wander-azimuth frame); the body angular
// acceleration (p', q', r'); in a turn also beta = 0 (coordinated).
// Solved by Gauss-Newton on a central-difference Jacobian (the unknowns enter the initial
// state and the run parameters, which carry no derivatives), so an overdetermined set that a
// symmetric vehicle satisfies exactly (a glider's lateral equations with no lateral controls)
// converges too; a residual that stays above the tolerance is a TrimError naming its equation.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "models/eom/initial_state.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/trim/level_flight.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::trim {

// A vehicle parameter the trim may move, by its slot in VehicleRunState::parameters; SI.
struct TrimControl {
  std::string name;
  std::size_t slot = 0;
  double min_si = -1e300, max_si = 1e300;
  std::string unit = "nd";  // for reports: the value in this unit is value_si / unit_factor
  double unit_factor = 1.0;
};

// The flight condition asked for; SI. The airspeed and flight-path angle are starting values
// when free. The trim flies the mean wind (no turbulence state); in still air the airspeed
// is the speed over the ground.
struct SteadyFlight {
  double latitude_rad = 0.0, longitude_rad = 0.0, altitude_m = 0.0;
  double airspeed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;  // + climbing
  double course_rad = 0.0;             // of the Earth-relative velocity, from north
  double turn_rate_rad_s = 0.0;        // about the local vertical, + to the right; 0: straight
  bool free_airspeed = false;
  bool free_flight_path_angle = false;
  // Starting values of the attitude unknowns (the bank only in a turn: straight flight is wings
  // level).
  double pitch_rad = 0.0, roll_rad = 0.0;
};

struct SteadyFlightOptions {
  double tolerance = 1e-10;  // on max |residual|, SI (m/s2, rad/s2, rad)
  int max_iterations = 50;
  bool operator==(const SteadyFlightOptions&) const = default;
};

// What a steady trim solved, enough to evaluate it again at other unknowns (the adjoint's
// derivative of the trim, docs/adjoint.md): the flight asked for, the controls it moved and
// the run parameters it started from.
struct SteadyFlightSetup {
  SteadyFlight flight;
  std::vector<TrimControl> controls;
  std::vector<double> parameters;
};

struct SteadyFlightTrim {
  SteadyFlightSetup setup;
  eom::InitialCondition initial;   // the trimmed state a run starts from
  std::vector<double> parameters;  // the run parameters with the trimmed controls
  // The unknowns and the equations, in the solver's order, with their SI values.
  std::vector<std::string> unknown_names, unknown_units;
  std::vector<double> unknowns;
  std::vector<std::string> equation_names, equation_units;
  std::vector<double> residuals;
  int iterations = 0;
  // The flight condition at the trim.
  double airspeed_m_s = 0.0, flight_path_angle_rad = 0.0, alpha_rad = 0.0, beta_rad = 0.0;
  double mach = 0.0, equivalent_airspeed_m_s = 0.0, dynamic_pressure_Pa = 0.0;
  double lift_over_drag = 0.0;  // |aero force across the velocity| / |along it|; 0 with no air
  Vec3<double> aero_force_body_N = Vec3<double>::Zero();
  Vec3<double> propulsive_force_body_N = Vec3<double>::Zero();
};

// The trim's equations at unknowns x (SteadyFlightTrim::unknowns' order) with `perturbations`,
// and the state and run parameters x gives; the Jacobian by x is the solver's own (central
// differences, steps 1e-6 max(|x_k|, 1)).
struct SteadyFlightPoint {
  eom::InitialCondition initial;
  std::vector<double> parameters;
  Eigen::VectorXd residual;
};
SteadyFlightPoint evaluate_steady_flight(const eom::Environment& env,
                                         const models::Vehicle& vehicle,
                                         const SteadyFlightSetup& setup, const Eigen::VectorXd& x,
                                         const models::Perturbations& perturbations = {});
Eigen::MatrixXd steady_flight_jacobian(const eom::Environment& env, const models::Vehicle& vehicle,
                                       const SteadyFlightSetup& setup, const Eigen::VectorXd& x,
                                       const models::Perturbations& perturbations = {});

// Throws TrimError (one line) when no trim exists: a control at its limit that is still needed,
// a singular Jacobian, more unknowns than equations, or a residual it cannot zero.
SteadyFlightTrim trim_steady_flight(const eom::Environment& env, const models::Vehicle& vehicle,
                                    std::span<const double> parameters, const SteadyFlight& flight,
                                    const std::vector<TrimControl>& controls,
                                    const SteadyFlightOptions& options = {},
                                    const models::Perturbations& perturbations = {});

}  // namespace gnomon::trim
