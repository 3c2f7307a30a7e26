#pragma once
// The nonlinear model a linearisation is taken of: x' = F(x, u) and the output columns of
// gnomon run z = H(x, u) (NASA's and the vehicle's own), in the flight states of
// linearize/flight_states.hpp, at a fixed time and with a fixed set of vehicle parameters
// (commands, modes, trim feed-forwards). Evaluated in double (the finite-difference checks and the
// responses) and in AD (the exact Jacobian).
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "linearize/flight_states.hpp"
#include "models/eom/rigid_body.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::linearize {

class FlightModel {
 public:
  // Turbulence is left out: the model flies the mean wind. The perturbations are the
  // scenario's DAVE-ML settings (Scenario::dml_perturbations), so that `--set MODEL:ID=VALUE`
  // linearises the vehicle it flies.
  FlightModel(const eom::Environment& env, std::shared_ptr<const models::Vehicle> vehicle,
              double t_s, std::vector<double> parameters,
              std::vector<std::shared_ptr<const dml::Perturbation>> perturbations);

  std::size_t num_states() const { return kFlightStates + vehicle_->num_vehicle_states(); }
  std::size_t num_inputs() const { return vehicle_->linear_inputs().size(); }
  // The NASA columns of simulator/output_columns.hpp (SI), then the vehicle's own (in the
  // units their names carry).
  std::size_t num_columns() const;
  double t_s() const { return t_s_; }
  const eom::Environment& environment() const { return env_; }
  const models::Vehicle& vehicle() const { return *vehicle_; }
  std::vector<NamedQuantity> state_names() const;

  // xdot = F(x, u); columns (when not empty, num_columns() entries) = H(x, u).
  void evaluate(std::span<const double> x, std::span<const double> u, std::span<double> xdot,
                std::span<double> columns) const;
  void evaluate(std::span<const AD> x, std::span<const AD> u, std::span<AD> xdot,
                std::span<AD> columns) const;

  // d[F; H]/d[x, u] at (x, u), exact (forward AD in slices of kMaxDerivatives columns):
  // (num_states + num_columns) x (num_states + num_inputs).
  Eigen::MatrixXd jacobian(std::span<const double> x, std::span<const double> u) const;

 private:
  template <class T>
  void evaluate_t(std::span<const T> x, std::span<const T> u, std::span<T> xdot,
                  std::span<T> columns) const;

  eom::Environment env_;
  std::shared_ptr<const models::Vehicle> vehicle_;
  double t_s_;
  models::VehicleRunState run_;
};

}  // namespace gnomon::linearize
