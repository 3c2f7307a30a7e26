#pragma once
// The NESC two-stage rocket (case 17): aerodynamics, propulsion and mass properties from the
// three twostage_*.dml files, with the fuel burned by each stage integrated as a vehicle state so
// mass, CG and inertia are continuous functions of the state. Burnout, staging and stage-2
// ignition are discrete events (see twostage.md for the logic and the variable-mass terms).
#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "models/dml/model.hpp"
#include "models/vehicles/twostage_ports.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::models {

// Vehicle-state layout. The three flags are states, not members, so the vehicle is a pure
// function of the state vector: a case can be run twice, and a solver evaluating trial states
// after an event sees the modes that belong to them. Their rates are zero.
namespace twostage {
inline constexpr std::size_t kStage1FuelUsed = 0;  // kg
inline constexpr std::size_t kStage2FuelUsed = 1;  // kg
inline constexpr std::size_t kStage1Firing = 2;    // 0 or 1
inline constexpr std::size_t kStage2Firing = 3;    // 0 or 1
inline constexpr std::size_t kStaged = 4;          // 0 or 1: stage 1 dropped
inline constexpr std::size_t kStateCount = 5;
}  // namespace twostage

struct TwoStageConfig {
  std::string name = "twostage";
  std::string aero_path, prop_path, inertia_path;
  // Constants set before evaluation, in the model's own units: (variable, value).
  std::vector<std::pair<std::string, double>> aero_overrides, prop_overrides, inertia_overrides;
  double coast_s = 96.79;  // stage-1 burnout to staging and stage-2 ignition
  bool operator==(const TwoStageConfig&) const = default;
};

class TwoStageRocket : public VehicleBase<TwoStageRocket> {
 public:
  explicit TwoStageRocket(const TwoStageConfig& config);

  std::string name() const override { return name_; }
  std::size_t num_vehicle_states() const override { return twostage::kStateCount; }
  std::vector<double> initial_vehicle_states() const override;
  std::vector<std::string> vehicle_state_names() const override;
  std::vector<VehicleEvent> vehicle_events() const override;
  std::unique_ptr<VehicleScratch> make_scratch() const override;
  std::vector<std::string> extra_column_names() const override;
  void extra_columns(const FlightCondition<double>& fc, std::span<double> values) const override;

  template <class T>
  void compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const;

  // The CM moves forward through the body as fuel burns and jumps forward at staging.
  bool cm_moves_in_body() const override { return true; }
  Vec3<double> cm_shift_body_m(std::span<const double> states,
                               const VehicleRunState& run) const override {
    return cm_shift(states, run);
  }
  Vec3<AD> cm_shift_body_m(std::span<const AD> states, const VehicleRunState& run) const override {
    return cm_shift(states, run);
  }

  // Mass properties and MRC position (m from the nose, +aft) at a vehicle state; for events,
  // output and tests (allocates).
  MassProperties<double> mass_properties(std::span<const double> states) const;
  double mrc_from_nose_m(std::span<const double> states) const;
  double stage_capacity_kg(int stage) const { return capacity_kg_[stage - 1]; }
  // Prop-model thrust and propellant rate with only `stage` firing (0: none).
  double thrust_N(int stage) const { return thrust_N_[stage]; }
  double mass_rate_kg_s(int stage) const { return mass_rate_kg_s_[stage]; }
  const ReferenceGeometry& geometry() const { return geometry_; }

 private:
  struct PropOutput {
    double force_x, force_y, force_z, moment_l, moment_m, moment_n, mass_rate;
  };
  PropOutput propulsion(bool stage1_firing, bool stage2_firing, std::vector<double>& work) const;
  std::vector<double> inertia_values(std::span<const double> states) const;
  template <class T>
  void evaluate_inertia(std::span<const T> states, std::vector<T>& values) const;
  const std::vector<double>& inertia_work(std::span<const double> states,
                                          const VehicleRunState& run) const;
  template <class T>
  Vec3<T> cm_shift(std::span<const T> states, const VehicleRunState& run) const;
  std::string note(const char* what, std::span<const double> before,
                   std::span<const double> after) const;

  std::string name_;
  double coast_s_;

  dml::Model aero_, prop_, inertia_;
  TwoStageAeroPorts aero_ports_;
  TwoStagePropPorts prop_ports_;
  TwoStageInertiaPorts inertia_ports_;
  std::vector<double> aero_start_, prop_start_, inertia_start_;  // overrides applied
  ReferenceGeometry geometry_;

  double initial_cm_from_nose_m_ = 0.0;  // +aft
  double capacity_kg_[2] = {0.0, 0.0};
  double thrust_N_[3] = {0.0, 0.0, 0.0};  // none, stage 1, stage 2 firing
  double mass_rate_kg_s_[3] = {0.0, 0.0, 0.0};
};

}  // namespace gnomon::models
