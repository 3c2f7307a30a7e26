#pragma once
// The state vector for an initial condition given the way NASA's cases state them.
#include <vector>

#include <Eigen/Dense>

#include "models/vehicles/vehicle.hpp"

namespace gnomon::eom {

// Initial conditions as NASA's cases state them; SI.
struct InitialCondition {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double altitude_m = 0.0;
  Eigen::Vector3d velocity_ned_m_s = Eigen::Vector3d::Zero();  // Earth-relative
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();         // yaw, pitch, roll
  Eigen::Vector3d body_rate_rad_s = Eigen::Vector3d::Zero();
  // The frame body_rate_rad_s is relative to. wander_azimuth: the local-level frame without
  // its rotation about the vertical, in which a body at rest flies straight and level.
  enum class RateFrame { eci, ecef, ned, wander_azimuth } body_rate_frame = RateFrame::eci;
};

struct Environment;  // models/eom/rigid_body.hpp

// The rigid-body state (plus the vehicle's own states) at t = 0, when ECI coincides with ECEF,
// with its position measured from env.position_origin_eci_m. On the flat figure the planet's
// origin must be the initial point (the runner sets it).
std::vector<double> initial_state(const InitialCondition& ic, const models::Vehicle& vehicle,
                                  const Environment& env);

}  // namespace gnomon::eom
