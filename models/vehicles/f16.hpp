#pragma once
// The F-16 of NASA's check cases 11-16: F16_aero, F16_prop and F16_inertia through the DAVE-ML
// engine, flown by F16_control (LQR SAS and autopilot) or F16_gnc (the same plus a circle
// navigator), all evaluated inside the right-hand side from the current state.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "models/dml/model.hpp"
#include "models/vehicles/aero_coefficients.hpp"
#include "models/vehicles/dml_port.hpp"
#include "models/vehicles/f16_control_law.hpp"
#include "models/vehicles/mass_properties.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::models {

// The point the control law's LQR perturbations are taken about: the design point in the model
// file (2.6538 deg, 287.81 KEAS, a flat-Earth trim), or this simulator's own trim, which makes
// engaging the SAS/autopilot at the trim point transient-free.
enum class LqrReference { design, trim };

// Which body rate a model is fed: relative to inertial space, to the Earth (and so to still
// air), or to the local NED frame.
enum class BodyRateFrame { eci, ecef, ned };

struct F16Config {
  std::string aero_path, prop_path, inertia_path, control_path;
  // F16_inertia's vrsPositionOfCM; NASA's F-16 cases all fly at 25 % MAC [F16-RM].
  double cg_percent_mac = 25.0;
  bool sas_on = false;
  bool autopilot_on = false;
  bool circle_pole = false;  // F16_gnc: 1 = circle the North Pole, 0 = the equator/date line
  // Initial commands, SI (a run's own copies are parameters, f16::Parameter).
  // keas_command_m_s <= 0 means "the trim value", set by apply_trim.
  double keas_command_m_s = 0.0;
  double altitude_command_m = 0.0;
  double base_course_command_rad = 0.0;
  double lateral_offset_m = 0.0;
  // Carry the cross-track distance y from the initial course line as a state (case 13.4). With
  // cross_track_feedback the lateral error is y - lateral_offset, otherwise -lateral_offset.
  bool cross_track_state = false;
  bool cross_track_feedback = true;
  // Rates the control law sees: the same bodyAngularRate signal as the aero damping (one
  // standard name, one quantity; docs/conventions.md, items 2 and 3).
  BodyRateFrame controller_rates = BodyRateFrame::ecef;
  // Rates the aerodynamic damping terms see: relative to the air mass, which turns with the
  // Earth in still air (docs/conventions.md, item 3).
  BodyRateFrame aero_rates = BodyRateFrame::ecef;
  LqrReference lqr_reference = LqrReference::trim;
  // Trim feed-forwards; empty: the control model's own initial values.
  std::optional<double> throttle_trim, long_stick_trim;
  bool operator==(const F16Config&) const = default;
};

namespace f16 {
// The F-16's slots in VehicleRunState::parameters.
enum Parameter : std::size_t {
  kAltitudeCommand,     // m
  kKeasCommand,         // m/s
  kBaseCourseCommand,   // rad (F16_control only)
  kLateralOffset,       // m (F16_control only)
  kCrossTrackFeedback,  // 0 or 1 (with the cross-track state)
  kLongStickTrim,       // fraction, + aft
  kThrottleTrim,        // fraction 0..1
  kReferenceAlpha,      // rad: the point the LQR works about
  kReferencePitch,      // rad
  kReferenceKeas,       // m/s
  kParameterCount
};
// The F-16's slots in Vehicle::dml_models().
enum DmlModel : std::size_t { kAeroModel, kPropModel, kInertiaModel };
}  // namespace f16

class F16 : public VehicleBase<F16> {
 public:
  explicit F16(const F16Config& config);

  std::string name() const override { return "f16"; }

  std::size_t num_vehicle_states() const override { return config_.cross_track_state ? 1 : 0; }
  std::vector<double> initial_vehicle_states() const override;
  std::vector<std::string> vehicle_state_names() const override;

  template <class T>
  void compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const;

  // The loads with given trim feed-forwards; `open_loop` forces SAS and autopilot off (how the
  // F-16 is trimmed). The trim solver differentiates through the feed-forwards.
  template <class T>
  void compute_with_trim(const FlightCondition<T>& fc, VehicleLoads<T>& out,
                         const T& long_stick_trim, const T& throttle_trim, bool open_loop) const;

  template <class T>
  F16Controls<T> controls(const FlightCondition<T>& fc, const T& long_stick_trim,
                          const T& throttle_trim, bool open_loop) const;

  // Autopilot commands changed by case events: altitude_command [m], keas_command [m/s],
  // base_course_command [rad] and lateral_offset [m] (the last two not with F16_gnc), and with
  // the cross-track state cross_track_feedback (0 or 1).
  std::vector<std::string> parameter_names() const override;
  void check_parameter(std::size_t index, double value_si) const override;
  std::vector<double> initial_parameters() const override;
  std::unique_ptr<VehicleScratch> make_scratch() const override;
  std::vector<DmlModelRef> dml_models() const override;
  void prepare_run(VehicleRunState& run) const override;
  // This run's mass properties: F16_inertia's, or those of its perturbation.
  const MassProperties<double>& mass_of(const VehicleRunState& run) const;

  // Elevator, aileron and rudder [deg] and throttle [fraction], added to what the control law
  // commands: with SAS and autopilot off, the airframe's own inputs; with them on, inputs at
  // the actuators, the loop-breaking point of the closed loop.
  std::vector<LinearInput> linear_inputs() const override;

  std::vector<std::string> extra_column_names() const override;
  void extra_columns(const FlightCondition<double>& fc, std::span<double> values) const override;

  // The trim result feeds the control law through a run's parameters: a KEAS command not given
  // explicitly becomes the trim equivalent airspeed, and with LqrReference::trim the LQR works
  // about this point.
  void apply_trim(std::span<double> parameters, double long_stick, double throttle, double keas_m_s,
                  double alpha_rad, double pitch_rad) const;
  const F16Config& config() const { return config_; }
  const MassProperties<double>& mass_properties() const { return mass_; }
  bool has_navigator() const { return control_.has_navigator(); }

  // Thrust [N] along body x for a power lever angle [%] at an altitude and Mach number.
  double thrust_N(double power_lever_pct, double altitude_m, double mach) const;

 private:
  template <class T>
  Vec3<T> body_rates(const FlightCondition<T>& fc, BodyRateFrame frame) const;

  F16Config config_;
  dml::Model inertia_;
  MassPropertiesPorts inertia_ports_;
  std::vector<double> inertia_start_;  // vrsPositionOfCM set to the configuration's CG
  MassProperties<double> mass_;
  dml::Model aero_, prop_;
  F16ControlLaw control_;
  ReferenceGeometry geometry_;
  // Aero inputs and outputs by index.
  DmlPort vt_, alpha_, beta_, p_, q_, r_, el_, ail_, rdr_;
  DmlPort cx_, cy_, cz_, cl_, cm_, cn_;
  // Propulsion.
  DmlPort pwr_, prop_alt_, prop_mach_, thrust_x_;
  std::vector<double> aero_start_, prop_start_;
};

}  // namespace gnomon::models
