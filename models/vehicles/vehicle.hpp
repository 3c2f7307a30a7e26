#pragma once
// What a vehicle is to the equations of motion: given the flight condition it sees, it returns
// its mass properties and the forces and moments about its centre of mass. Templated on the
// scalar through a pair of virtual overloads (double and AD), so the same model gives exact
// Jacobians.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/geodesy.hpp"
#include "core/scalar.hpp"
#include "models/dml/model.hpp"

namespace gnomon::models {

// Work space a vehicle's double right-hand side reuses so that it allocates nothing. Each
// vehicle derives its own; one per run, never shared between runs.
struct VehicleScratch {
  virtual ~VehicleScratch() = default;
};

// The derivatives of the run's parameters along the AD directions of the pass under way,
// d(parameters[k])/d(direction jj) at d[k * width + jj]. With width 0 (every other pass, every
// other run) the parameters are constants of the AD right-hand side, as they always were.
struct ParameterTangents {
  std::vector<double> d;
  std::size_t width = 0;
};

// The mutable half of one run (the idea of Drake's Context): the loaded Vehicle stays const and
// may be shared by runs in several threads; everything a run changes lives here. Created per
// run from the scenario's initial parameters (Vehicle::make_run_state).
struct VehicleRunState {
  // By Vehicle::parameter_index: commands and modes that events change between integration
  // segments, and trim feed-forwards set when the scenario is built. SI.
  std::vector<double> parameters;
  // Written by the right-hand side through a const VehicleRunState (pointer constness is
  // shallow on purpose: the parameters are read-only there, the scratch is not).
  std::unique_ptr<VehicleScratch> scratch;
  // By slot of Vehicle::dml_models(): this run's perturbation of that DAVE-ML model (a Monte
  // Carlo sample of its uncertainties, offsets of its variables), or null for the model as
  // loaded. Const and shared: the scenario builds them once, its runs and its trim read them.
  std::vector<std::shared_ptr<const dml::Perturbation>> perturbations;
  const dml::Perturbation* perturbation(std::size_t slot) const {
    return slot < perturbations.size() ? perturbations[slot].get() : nullptr;
  }
  // The derivatives an AD right-hand side gives the parameters: set by a sensitivity run
  // (sensitivity/tangent.cpp) or the level trim (its Jacobian by the controls it moves), which
  // own them; null otherwise, and the parameters are constants. Vehicles that read parameters
  // in the AD right-hand side honour it (run_parameter below).
  const ParameterTangents* parameter_tangents = nullptr;
};

// parameters[slot] as a scalar of the right-hand side: for AD, seeded with its tangents when a
// sensitivity pass set them, so that one pass gives J s + df/dp.
template <class T>
T run_parameter(const VehicleRunState& run, std::size_t slot) {
  const double x = run.parameters[slot];
  if constexpr (std::is_same_v<T, double>) {
    return x;
  } else {
    const ParameterTangents* pt = run.parameter_tangents;
    if (!pt || pt->width == 0) return T(x);
    const auto w = static_cast<Eigen::Index>(pt->width);
    return T(x, Derivatives::Map(pt->d.data() + slot * pt->width, w));
  }
}

// A run's perturbations of the vehicle's DAVE-ML models, by slot (null: as loaded).
using Perturbations = std::vector<std::shared_ptr<const dml::Perturbation>>;

// One of a vehicle's DAVE-ML models, for perturbing it per run: the model and the start values
// the vehicle evaluates it from (its constant overrides applied).
struct DmlModelRef {
  const dml::Model* model = nullptr;
  const std::vector<double>* start = nullptr;
  // A model no flight signal, state or parameter reaches: a run evaluates it once, in double,
  // so an AD right-hand side never sees its variables.
  bool evaluated_once = false;
};

// Evaluates `model` with the run's perturbation when there is one, as loaded otherwise (so an
// unperturbed run is bit for bit the same as before perturbations existed).
template <class T>
void evaluate_model(const dml::Model& model, std::vector<T>& values,
                    const dml::Perturbation* perturbation) {
  if (perturbation) {
    model.evaluate(values, *perturbation);
  } else {
    model.evaluate(values);
  }
}

// Air data from the Earth-relative velocity minus the wind (the atmosphere co-rotates with the
// Earth).
template <class T>
struct AirData {
  Vec3<T> velocity_body_m_s;  // air-relative velocity of the CM in body axes
  T true_airspeed_m_s{};
  T alpha_rad{};  // atan2(w, u)
  T beta_rad{};   // asin(v / V), + wind in the right ear
  T mach{};
  T dynamic_pressure_Pa{};
  T equivalent_airspeed_m_s{};  // V * sqrt(rho / rho0)
  T density_kg_m3{};
  T pressure_Pa{};
  T temperature_K{};
  T speed_of_sound_m_s{};
  // No atmosphere ([environment] atmosphere = none): density, pressure, q and Mach are 0 and a
  // vehicle leaves its aerodynamic model unevaluated, so no table sees a meaningless input.
  bool vacuum = false;
};

// The flight condition handed to a vehicle at every right-hand-side call.
template <class T>
struct FlightCondition {
  double t_s = 0.0;
  const VehicleRunState* run = nullptr;  // this run's parameters and scratch (never null)
  std::span<const T> vehicle_states;     // the state components the vehicle owns (fuel used, ...)
  Geodetic<T> position;                  // latitude, longitude, altitude on the planet's figure
  double rotation_rate_rad_s =
      wgs84::omega_earth;            // of the planet (and the air with it) about its axis
  Vec3<T> velocity_ned_m_s;          // Earth-relative velocity in NED
  Vec3<T> euler_rad;                 // yaw, pitch, roll relative to NED
  Vec3<T> omega_body_wrt_eci_rad_s;  // p, q, r relative to inertial space
  Vec3<T> omega_body_wrt_ned_rad_s;  // p, q, r relative to the local NED frame
  AirData<T> air;
  // Linearisation only (linearize/): increments added to the vehicle's control inputs, in the
  // order and units of Vehicle::linear_inputs(). Empty in every run, where they cost nothing.
  std::span<const T> input_increments;
};

// A control input a linear model can take (the B and D columns): name and unit.
struct LinearInput {
  std::string name;
  std::string unit;
  std::string description;
};

// Forces and moments in body axes; moments about the current CM.
template <class T>
struct VehicleLoads {
  T mass_kg{};
  Mat3<T> inertia_kg_m2 = Mat3<T>::Zero();  // about the CM, body axes (tensor: -Ixz off-diagonal)
  Vec3<T> aero_force_N = Vec3<T>::Zero();
  Vec3<T> aero_moment_Nm = Vec3<T>::Zero();
  Vec3<T> propulsive_force_N = Vec3<T>::Zero();
  Vec3<T> propulsive_moment_Nm = Vec3<T>::Zero();
  std::span<T>
      vehicle_state_rates;  // d/dt of FlightCondition::vehicle_states, filled by the vehicle
};

// What a steady-flight trim may move for this vehicle (docs/trim-general.md): its controls,
// vehicle parameters by slot within their bounds, and the flight-condition quantities it solves
// for when the controls are too few (a glider has no thrust to hold an airspeed).
struct TrimDeclaration {
  struct Control {
    std::string name;
    std::size_t slot = 0;  // in VehicleRunState::parameters
    double min_si = 0.0, max_si = 0.0;
    std::string unit;  // the parameter's unit, for reports: value = SI / unit_factor
    double unit_factor = 1.0;
  };
  std::vector<Control> controls;
  bool free_airspeed = false;
  bool free_flight_path_angle = false;
  // equations = level (docs/trim-general.md, "Level trim"): the pitch and exactly two controls
  // solve u', w' and q' at the initial point, with the yaw and roll as given; the pitch stays
  // within these limits.
  bool level = false;
  double pitch_min_rad = -1.5707963267948966, pitch_max_rad = 1.5707963267948966;
  // Parameters held at a value while trimming (an autopilot engaged after the trim is off
  // during it); SI.
  struct Setting {
    std::size_t slot = 0;
    double value_si = 0.0;
  };
  std::vector<Setting> during;
  // Parameters that take the value of a flight-condition signal (flight_signals.hpp, by name)
  // at the trimmed state: a command that holds the trim, a control law's reference point.
  struct Result {
    std::size_t slot = 0;
    std::string signal;
  };
  std::vector<Result> results;
};

// A discrete event the vehicle itself carries (burnout, staging), handled exactly by the run
// loop: the solver stops at it, apply() changes the vehicle states and the run's parameters
// (never the vehicle), the solver restarts.
struct VehicleEvent {
  std::string name;
  // State event: fires when g crosses zero in `direction` (+1 rising, -1 falling, 0 both).
  // Empty: the event only fires when another event schedules it.
  std::function<double(double t, std::span<const double> vehicle_states)> g;
  int direction = 0;
  // Makes the change (vehicle states may jump, modes switch); returns the event-log note.
  std::function<std::string(double t, std::span<double> vehicle_states,
                            std::span<double> parameters)>
      apply;
  // After firing, schedule the event named `then` at t + then_delay_s (if `then` is not empty).
  std::string then;
  double then_delay_s = 0.0;
  // The numbers the event was built with (its trigger's threshold, the delay of the event it
  // schedules, the values it sets), SI: two builds of one event for different perturbations
  // of the vehicle's models differ exactly where these do.
  std::vector<double> values_si;
};

class Vehicle {
 public:
  virtual ~Vehicle() = default;

  virtual std::string name() const = 0;

  // Vehicle-owned state components appended after the rigid-body state.
  virtual std::size_t num_vehicle_states() const { return 0; }
  virtual std::vector<double> initial_vehicle_states() const { return {}; }
  virtual std::vector<std::string> vehicle_state_names() const { return {}; }

  virtual void loads(const FlightCondition<double>& fc, VehicleLoads<double>& out) const = 0;
  virtual void loads(const FlightCondition<AD>& fc, VehicleLoads<AD>& out) const = 0;

  // A vehicle whose CM moves through its body (a rocket burning and staging) says so here and
  // gives the CM's position, body axes, relative to the body point that was the CM at its
  // initial vehicle states. The position state follows that body point; the environment and
  // the position output are taken at the CM (models/eom/rigid_body.hpp).
  virtual bool cm_moves_in_body() const { return false; }
  virtual Vec3<double> cm_shift_body_m(std::span<const double> /*vehicle_states*/,
                                       const VehicleRunState& /*run*/) const {
    return Vec3<double>::Zero();
  }
  virtual Vec3<AD> cm_shift_body_m(std::span<const AD> vehicle_states,
                                   const VehicleRunState& run) const;

  // The vehicle's own discrete events for a run with these perturbations of its DAVE-ML models
  // (by slot of dml_models(); empty or null: as loaded). A threshold, delay or set value read
  // from a model is that model's value under the run's perturbations, so a dispersed or
  // offset fuel capacity moves its burnout. Their handlers change the run, not the vehicle.
  virtual std::vector<VehicleEvent> vehicle_events(const Perturbations& perturbations) const;
  std::vector<VehicleEvent> vehicle_events() const;

  // Named discrete parameters (autopilot commands, mode switches) that case events may change
  // between integration segments, never inside one. Values in SI. Names are resolved to indices
  // into VehicleRunState::parameters once, when a scenario is built; a run looks nothing up.
  virtual std::vector<std::string> parameter_names() const { return {}; }
  // The index of a name parameter_names() lists; nullopt for any other name.
  std::optional<std::size_t> parameter_index(const std::string& name) const;
  // Where parameter_names()[i] lives in VehicleRunState::parameters.
  virtual std::size_t parameter_slot(std::size_t i) const { return i; }
  // Throws std::invalid_argument for a value the parameter cannot take (a flag not 0 or 1).
  virtual void check_parameter(std::size_t /*index*/, double /*value_si*/) const {}
  // The parameters a run starts from when the scenario sets none (all slots, not only the
  // names events may change).
  virtual std::vector<double> initial_parameters() const { return {}; }
  virtual std::unique_ptr<VehicleScratch> make_scratch() const { return nullptr; }
  // The DAVE-ML models a run may perturb, by slot (VehicleRunState::perturbations).
  virtual std::vector<DmlModelRef> dml_models() const { return {}; }
  VehicleRunState make_run_state(
      std::vector<double> parameters,
      std::vector<std::shared_ptr<const dml::Perturbation>> perturbations = {}) const {
    VehicleRunState run{std::move(parameters), make_scratch(), std::move(perturbations), nullptr};
    prepare_run(run);
    return run;
  }
  // Work a run's perturbations need once, before its first right-hand side (mass properties
  // from a perturbed inertia model), kept in its scratch.
  virtual void prepare_run(VehicleRunState& /*run*/) const {}
  VehicleRunState make_run_state() const { return make_run_state(initial_parameters()); }

  // The inputs of the vehicle's linear model, added where the control law's outputs enter the
  // airframe (FlightCondition::input_increments). Empty: the vehicle has no control inputs.
  virtual std::vector<LinearInput> linear_inputs() const { return {}; }

  // What the steady-flight trim may move; empty: nothing but the attitude.
  virtual TrimDeclaration trim_declaration() const { return {}; }

  // Extra output columns after NASA's (controls, mass, ...), in SI; name with unit suffix.
  virtual std::vector<std::string> extra_column_names() const { return {}; }
  virtual void extra_columns(const FlightCondition<double>& /*fc*/,
                             std::span<double> /*values*/) const {}
  // The same in AD, as the AD pass of loads() that made fc left them (nothing is evaluated
  // again, so an adjoint tap or forward seeds see each model once): the rows' derivatives of
  // forward sensitivities and the adjoint's objective are exact for these columns too. A
  // vehicle with extra columns overrides both.
  virtual void extra_columns_of_pass(const FlightCondition<AD>& /*fc*/,
                                     std::span<AD> values) const {
    if (!values.empty()) throw std::logic_error(name() + ": its columns have no AD evaluation");
  }
};

// Implements both virtual overloads from one member template `compute<T>(fc, out)`.
template <class Derived>
class VehicleBase : public Vehicle {
 public:
  void loads(const FlightCondition<double>& fc, VehicleLoads<double>& out) const final {
    static_cast<const Derived*>(this)->compute(fc, out);
  }
  void loads(const FlightCondition<AD>& fc, VehicleLoads<AD>& out) const final {
    static_cast<const Derived*>(this)->compute(fc, out);
  }
};

// Zero with the derivative length of the states (Eigen's AutoDiff asserts when derivative-free
// and seeded scalars meet, core/README.md).
inline Vec3<AD> Vehicle::cm_shift_body_m(std::span<const AD> vehicle_states,
                                         const VehicleRunState& /*run*/) const {
  const Eigen::Index n = vehicle_states.empty() ? 0 : vehicle_states[0].derivatives().size();
  return Vec3<AD>(ad_constant(0.0, n), ad_constant(0.0, n), ad_constant(0.0, n));
}

inline std::vector<VehicleEvent> Vehicle::vehicle_events(
    const Perturbations& /*perturbations*/) const {
  return {};
}

inline std::vector<VehicleEvent> Vehicle::vehicle_events() const {
  return vehicle_events(Perturbations{});
}

inline std::optional<std::size_t> Vehicle::parameter_index(const std::string& name) const {
  const std::vector<std::string> names = parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return parameter_slot(i);
  }
  return std::nullopt;
}

}  // namespace gnomon::models
