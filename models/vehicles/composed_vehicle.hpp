#pragma once
// A vehicle composed from DAVE-ML models by a vehicle file (docs/vehicle-file.md): any number
// of models, each input wired to a flight-condition signal, another model's output, a vehicle
// parameter or a vehicle state; outputs bound to the loads and mass properties; states, events
// and parameters as the file declares them. Every name is bound to an index when the vehicle is
// loaded, so the right-hand side looks nothing up and (for double) allocates nothing.
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/dml/model.hpp"
#include "models/vehicles/aero_coefficients.hpp"
#include "models/vehicles/composed_spec.hpp"
#include "models/vehicles/dml_units.hpp"
#include "models/vehicles/flight_signals.hpp"
#include "models/vehicles/mass_properties.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::models {

// "FILE:LINE: problem" about a vehicle file. Exit status 2 at the command line.
class VehicleFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The vehicle quantities [outputs] binds, by their AIAA names (composed_quantities.cpp).
enum class Quantity : std::size_t {
  lift,
  drag,
  force_x,
  force_y,
  force_z,
  roll,
  pitch,
  yaw,
  area,
  span,
  chord,
  thrust_x,
  thrust_y,
  thrust_z,
  thrust_roll,
  thrust_pitch,
  thrust_yaw,
  mass,
  ixx,
  iyy,
  izz,
  izx,
  ixy,
  iyz,
  cm_x,
  cm_y,
  cm_z,
  mrc_station,
  aero_force_x,  // dimensional aerodynamic loads, about the MRC
  aero_force_y,
  aero_force_z,
  aero_moment_roll,
  aero_moment_pitch,
  aero_moment_yaw,
  count
};
inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(Quantity::count);
struct QuantityInfo {
  std::string_view name;
  UnitDimension dimension;
  bool required;
};
const QuantityInfo& quantity_info(Quantity q);
std::optional<Quantity> find_quantity(std::string_view name);

// Where a value comes from, bound once.
struct BoundSource {
  enum class Kind { none, signal, model, parameter, state, constant };
  Kind kind = Kind::none;
  FlightSignal signal = FlightSignal::time;
  std::size_t model = 0;   // model slot
  std::size_t index = 0;   // variable index, parameter slot or state index
  double si_factor = 1.0;  // SI = raw model value * si_factor
  double value_si = 0.0;   // a constant
  UnitDimension dimension = UnitDimension::dimensionless;
  std::string text;  // as written, for messages
  bool bound() const { return kind != Kind::none; }
};

// A finding of the loader that is not an error (an input nothing feeds, an output nothing
// uses), for `gnomon vehicle check`.
struct VehicleFinding {
  int line = 0;
  std::string message;
};

class ComposedVehicle : public VehicleBase<ComposedVehicle> {
 public:
  // Loads the models and binds everything; throws VehicleFileError (or dml::LoadError for a
  // bad model file) naming the file and line.
  explicit ComposedVehicle(const ComposedVehicleSpec& spec);

  std::string name() const override { return name_; }
  std::size_t num_vehicle_states() const override { return states_.size(); }
  std::vector<double> initial_vehicle_states() const override;
  std::vector<std::string> vehicle_state_names() const override;
  using Vehicle::vehicle_events;
  std::vector<VehicleEvent> vehicle_events(const Perturbations& perturbations) const override;
  std::vector<std::string> parameter_names() const override;
  void check_parameter(std::size_t index, double value_si) const override;
  std::vector<double> initial_parameters() const override;
  std::unique_ptr<VehicleScratch> make_scratch() const override;
  std::vector<DmlModelRef> dml_models() const override;
  void prepare_run(VehicleRunState& run) const override;
  std::vector<std::string> extra_column_names() const override;
  void extra_columns(const FlightCondition<double>& fc, std::span<double> values) const override;
  void extra_columns_of_pass(const FlightCondition<AD>& fc, std::span<AD> values) const override;

  TrimDeclaration trim_declaration() const override { return trim_; }
  std::vector<LinearInput> linear_inputs() const override { return linear_inputs_; }

  bool cm_moves_in_body() const override { return cm_moves_; }
  Vec3<double> cm_shift_body_m(std::span<const double> states,
                               const VehicleRunState& run) const override;
  Vec3<AD> cm_shift_body_m(std::span<const AD> states, const VehicleRunState& run) const override;

  template <class T>
  void compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const;

  // For `gnomon vehicle check` and tests.
  const std::vector<VehicleFinding>& findings() const { return findings_; }
  struct ModelInfo {
    std::string name;
    const dml::Model* model;
    int line;
  };
  std::vector<ModelInfo> models() const;
  const BoundSource& quantity(Quantity q) const { return quantities_[static_cast<std::size_t>(q)]; }
  // Mass properties at a vehicle state and the initial parameters (events, tests; allocates).
  // Only for a vehicle whose mass properties depend on states and parameters alone.
  MassProperties<double> mass_properties(std::span<const double> states) const;

 private:
  friend class ComposedLoader;
  struct Feed {
    std::size_t index = 0;  // the input fed
    double si_factor = 1.0;
    BoundSource source;
  };
  struct BoundModel {
    std::string name;
    int line = 0;
    dml::Model model;
    std::vector<double> start;   // initial values, overrides applied
    std::vector<double> loaded;  // evaluated once at load (start for a static model's value)
    std::vector<Feed> feeds;
    std::vector<std::size_t> computed;  // variables the model computes (zeroed while inactive)
    BoundSource active_while;
    bool is_static = false;     // no signal, parameter or state reaches it: evaluated once
    bool reads_air = false;     // reaches an air-data signal: not evaluated in vacuum
    bool reads_signal = false;  // reaches any flight-condition signal
    // [linear_input] increments added to inputs of this model after its feeds.
    struct Increment {
      std::size_t input = 0;  // in FlightCondition::input_increments
      std::size_t index = 0;  // the model variable
      double factor = 1.0;    // model units per unit of the increment (gain included)
    };
    std::vector<Increment> increments;
  };
  struct State {
    std::string name;
    std::string unit;
    bool discrete = false;
    double initial_si = 0.0;
    BoundSource rate, rate_while;
  };
  struct Parameter {
    std::string name;
    double initial_si = 0.0;
    std::vector<double> allowed_si;
    std::optional<double> min_si, max_si;
  };
  // An event's numbers are read from their sources at the vehicle's start, through a run's
  // perturbations (vehicle_events): a threshold, the delay of the event it schedules (unbound:
  // none), the values it sets.
  struct Change {
    bool state = true;
    std::size_t index = 0;
    BoundSource source;
  };
  struct Event {
    std::string name;
    bool has_trigger_g = false;
    bool on_time = false;
    std::size_t state = 0;
    BoundSource threshold;
    int direction = 0;
    std::string then;
    BoundSource then_delay;
    std::vector<Change> changes;
    std::string note;
  };
  struct Column {
    std::string name;
    BoundSource source;
    double unit_factor = 1.0;  // value in the name's unit = SI / unit_factor
  };

  template <class T>
  struct Work;
  // The run's AD work vectors, every model's variables at its start values (a static model's
  // at the run's own evaluation of it): per run, so that an AD pass allocates nothing.
  std::vector<std::vector<AD>>& ad_work(const VehicleRunState& run) const;
  template <class T>
  T read(const BoundSource& s, const Work<T>& w) const;
  // A model source in its model's own unit.
  template <class T>
  T read_raw(const BoundSource& s, const Work<T>& w) const;
  template <class T>
  void run_models(Work<T>& w, std::span<const std::size_t> order, const VehicleRunState* run) const;
  // A model's inputs from what feeds them, and the case's input increments.
  template <class T>
  void feed_inputs(const BoundModel& bm, std::vector<T>& v, const Work<T>& w) const;
  template <class T>
  MassProperties<T> read_mass(const Work<T>& w) const;
  template <class T>
  void read_columns(const Work<T>& w, std::span<T> values) const;
  template <class T>
  Vec3<T> cm_shift(std::span<const T> states, const VehicleRunState& run) const;
  std::string event_note(const Event& e, std::span<const double> before,
                         std::span<const double> after, std::span<const double> parameters) const;
  // Every model at the vehicle's start (states and parameters initial, signals at the inputs'
  // initial values) through these perturbations (none: as loaded), and a source's SI value
  // there (values null: the models as loaded); a flight-condition signal has none (the loader
  // refuses it where one is needed).
  std::vector<std::vector<double>> evaluate_at_start(const Perturbations& perturbations) const;
  double start_value(const BoundSource& s, const std::vector<std::vector<double>>* values) const;
  // The models no signal reaches, evaluated at a vehicle state (events; allocates).
  std::vector<std::vector<double>> state_values(std::span<const double> states,
                                                std::span<const double> parameters) const;
  bool state_function(const BoundSource& s) const;

  std::string file_;
  std::string name_;
  std::vector<BoundModel> models_;
  std::vector<std::size_t> order_;       // non-static models, in dependency order
  std::vector<std::size_t> mass_order_;  // those the mass properties need
  std::vector<std::size_t> static_order_;
  std::vector<std::size_t> state_order_;  // non-static models no signal reaches (event notes)

  std::array<BoundSource, kQuantityCount> quantities_{};
  bool reads_rate_ecef_ = false;  // a model input is a bodyAngularRateWrtEcef_* signal
  bool has_aero_ = false;         // coefficients
  bool has_aero_loads_ = false;   // dimensional forces or moments
  ReferenceGeometry geometry_;
  bool cm_moves_ = false;
  bool mass_is_state_function_ = false;  // no signal reaches the mass properties
  double initial_cm_station_m_ = 0.0;
  std::vector<State> states_;
  std::vector<Parameter> parameters_;
  std::vector<Event> events_;
  std::vector<Column> columns_;
  std::vector<VehicleFinding> findings_;
  TrimDeclaration trim_;  // from [trim] (composed_trim.cpp)
  std::vector<LinearInput> linear_inputs_;
  void declare_trim(const ComposedVehicleSpec& spec);
  void declare_trim_controls(const ComposedVehicleSpec& spec);
  void declare_trim_level(const ComposedVehicleSpec& spec);
  void declare_trim_settings(const ComposedVehicleSpec& spec);
};

}  // namespace gnomon::models
