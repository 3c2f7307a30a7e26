#include "models/vehicles/composed_vehicle.hpp"

#include <algorithm>
#include <cstdio>
#include <type_traits>

namespace gnomon::models {
namespace {

using D = UnitDimension;
constexpr QuantityInfo kQuantities[] = {
    {"totalCoefficientOfLift", D::dimensionless, false},
    {"totalCoefficientOfDrag", D::dimensionless, false},
    {"aeroBodyForceCoefficient_X", D::dimensionless, false},
    {"aeroBodyForceCoefficient_Y", D::dimensionless, false},
    {"aeroBodyForceCoefficient_Z", D::dimensionless, false},
    {"aeroBodyMomentCoefficient_Roll", D::dimensionless, false},
    {"aeroBodyMomentCoefficient_Pitch", D::dimensionless, false},
    {"aeroBodyMomentCoefficient_Yaw", D::dimensionless, false},
    {"referenceWingArea", D::area, false},
    {"referenceWingSpan", D::length, false},
    {"referenceWingChord", D::length, false},
    {"thrustBodyForce_X", D::force, false},
    {"thrustBodyForce_Y", D::force, false},
    {"thrustBodyForce_Z", D::force, false},
    {"thrustBodyMoment_Roll", D::moment, false},
    {"thrustBodyMoment_Pitch", D::moment, false},
    {"thrustBodyMoment_Yaw", D::moment, false},
    {"totalMass", D::mass, true},
    {"bodyMomentOfInertia_Roll", D::inertia, true},
    {"bodyMomentOfInertia_Pitch", D::inertia, true},
    {"bodyMomentOfInertia_Yaw", D::inertia, true},
    {"bodyProductOfInertia_ZX", D::inertia, false},
    {"bodyProductOfInertia_XY", D::inertia, false},
    {"bodyProductOfInertia_YZ", D::inertia, false},
    {"bodyPositionOfCmWrtMrc_X", D::length, false},
    {"bodyPositionOfCmWrtMrc_Y", D::length, false},
    {"bodyPositionOfCmWrtMrc_Z", D::length, false},
    {"vrsPositionOfMrc", D::length, false},
    {"aeroBodyForce_X", D::force, false},
    {"aeroBodyForce_Y", D::force, false},
    {"aeroBodyForce_Z", D::force, false},
    {"aeroBodyMoment_Roll", D::moment, false},
    {"aeroBodyMoment_Pitch", D::moment, false},
    {"aeroBodyMoment_Yaw", D::moment, false},
};
static_assert(std::size(kQuantities) == kQuantityCount);

// The right-hand side's work vectors, one per model; one per run. The AD ones are refilled from
// the double values (a static model's) or the start values at every AD pass, and kept here so
// that the pass allocates nothing (AD values hold their derivatives in place).
struct ComposedScratch final : VehicleScratch {
  std::vector<std::vector<double>> values;
  std::vector<double> rates;  // for extra_columns
  std::vector<std::vector<AD>> ad_values;
};

template <class T>
T constant(double x, Eigen::Index n) {
  if constexpr (std::is_same_v<T, double>) {
    (void)n;
    return x;
  } else {
    return ad_constant(x, n);
  }
}

bool on(double flag) {
  return flag > 0.5;
}

}  // namespace

const QuantityInfo& quantity_info(Quantity q) {
  return kQuantities[static_cast<std::size_t>(q)];
}

std::optional<Quantity> find_quantity(std::string_view name) {
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    if (kQuantities[i].name == name) return static_cast<Quantity>(i);
  }
  return std::nullopt;
}

template <class T>
struct ComposedVehicle::Work {
  std::vector<std::vector<T>>* values = nullptr;
  std::span<const T> states;
  std::span<const double> parameters;
  const FlightCondition<T>* fc = nullptr;  // null where no flight condition exists (CM shift)
  Eigen::Index n = 0;                      // AD derivative length
  // For the parameters' tangents (VehicleRunState::parameter_tangents) in an AD pass that
  // seeds them: a sensitivity pass, the level trim's Jacobian.
  const VehicleRunState* run = nullptr;
  // The body rate relative to the Earth, worked out once per right-hand side for a vehicle
  // whose models read it (three signals, one rotation).
  bool has_rate_ecef = false;
  Vec3<T> rate_ecef = Vec3<T>::Zero();
};

std::vector<std::vector<AD>>& ComposedVehicle::ad_work(const VehicleRunState& run) const {
  auto& scratch = static_cast<ComposedScratch&>(*run.scratch);
  for (std::size_t m = 0; m < models_.size(); ++m) {
    const std::vector<double>& from = models_[m].is_static ? scratch.values[m] : models_[m].start;
    std::vector<AD>& to = scratch.ad_values[m];
    for (std::size_t k = 0; k < from.size(); ++k) to[k] = AD(from[k]);
  }
  return scratch.ad_values;
}

template <class T>
T ComposedVehicle::read(const BoundSource& s, const Work<T>& w) const {
  using K = BoundSource::Kind;
  switch (s.kind) {
    case K::signal:
      if (w.has_rate_ecef) {
        if (s.signal == FlightSignal::rate_ecef_roll) return w.rate_ecef.x();
        if (s.signal == FlightSignal::rate_ecef_pitch) return w.rate_ecef.y();
        if (s.signal == FlightSignal::rate_ecef_yaw) return w.rate_ecef.z();
      }
      return flight_signal_value(s.signal, *w.fc);
    case K::model: {
      T x = (*w.values)[s.model][s.index] * s.si_factor;
      if constexpr (!std::is_same_v<T, double>) {
        // A model whose inputs are all constants computes derivative-free values.
        if (x.derivatives().size() != w.n) x = ad_constant(x.value(), w.n);
      }
      return x;
    }
    case K::parameter:
      if constexpr (!std::is_same_v<T, double>) {
        if (w.run && w.run->parameter_tangents && w.run->parameter_tangents->width > 0) {
          return run_parameter<T>(*w.run, s.index);
        }
      }
      return constant<T>(w.parameters[s.index], w.n);
    case K::state:
      // A discrete state is a mode: constant between events, so it carries no derivative.
      if (states_[s.index].discrete) return constant<T>(value_of(w.states[s.index]), w.n);
      return w.states[s.index];
    case K::constant:
      return constant<T>(s.value_si, w.n);
    case K::none:
      break;
  }
  return constant<T>(0.0, w.n);
}

template <class T>
T ComposedVehicle::read_raw(const BoundSource& s, const Work<T>& w) const {
  T x = (*w.values)[s.model][s.index];
  if constexpr (!std::is_same_v<T, double>) {
    if (x.derivatives().size() != w.n) x = ad_constant(x.value(), w.n);
  }
  return x;
}

template <class T>
void ComposedVehicle::feed_inputs(const BoundModel& bm, std::vector<T>& v, const Work<T>& w) const {
  for (const Feed& f : bm.feeds) {
    if (f.source.kind == BoundSource::Kind::model && f.source.si_factor == f.si_factor) {
      // The same unit at both ends: the value as the other model wrote it, with no round
      // trip through SI (x * f / f is not always x).
      v[f.index] = read_raw(f.source, w);
    } else {
      v[f.index] = read(f.source, w) / f.si_factor;
    }
  }
  if (w.fc && !w.fc->input_increments.empty()) {
    for (const auto& inc : bm.increments) {
      v[inc.index] += inc.factor * w.fc->input_increments[inc.input];
    }
  }
}

template <class T>
void ComposedVehicle::run_models(Work<T>& w, std::span<const std::size_t> order,
                                 const VehicleRunState* run) const {
  for (std::size_t m : order) {
    const BoundModel& bm = models_[m];
    std::vector<T>& v = (*w.values)[m];
    const bool vacuum = w.fc && w.fc->air.vacuum && bm.reads_air;
    const bool inactive = bm.active_while.bound() && !on(value_of(read(bm.active_while, w)));
    if (vacuum || inactive) {
      std::copy(bm.start.begin(), bm.start.end(), v.begin());
      if (inactive) {
        for (std::size_t k : bm.computed) v[k] = T(0.0);
      }
      continue;
    }
    feed_inputs(bm, v, w);
    evaluate_model(bm.model, v, run ? run->perturbation(m) : nullptr);
  }
}

template <class T>
MassProperties<T> ComposedVehicle::read_mass(const Work<T>& w) const {
  const auto q = [&](Quantity x) {
    const BoundSource& s = quantity(x);
    return s.bound() ? read(s, w) : constant<T>(0.0, w.n);
  };
  MassProperties<T> m;
  m.mass_kg = q(Quantity::mass);
  const T ixx = q(Quantity::ixx), iyy = q(Quantity::iyy), izz = q(Quantity::izz);
  const T izx = q(Quantity::izx), ixy = q(Quantity::ixy), iyz = q(Quantity::iyz);
  // DAVE-ML's products of inertia are the integrals; the tensor carries them negated.
  m.inertia_kg_m2 << ixx, -ixy, -izx, -ixy, iyy, -iyz, -izx, -iyz, izz;
  if (quantity(Quantity::cm_x).bound()) m.cm_wrt_mrc_m.x() = q(Quantity::cm_x);
  if (quantity(Quantity::cm_y).bound()) m.cm_wrt_mrc_m.y() = q(Quantity::cm_y);
  if (quantity(Quantity::cm_z).bound()) m.cm_wrt_mrc_m.z() = q(Quantity::cm_z);
  return m;
}

template <class T>
void ComposedVehicle::compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const {
  std::vector<std::vector<T>>* values = nullptr;
  Eigen::Index n = 0;
  if constexpr (std::is_same_v<T, double>) {
    values = &static_cast<ComposedScratch&>(*fc.run->scratch).values;
  } else {
    n = fc.position.altitude_m.derivatives().size();
    values = &ad_work(*fc.run);
  }
  Work<T> w{values, fc.vehicle_states, fc.run->parameters, &fc, n, fc.run};
  if (reads_rate_ecef_) {
    w.rate_ecef = fc.omega_body_wrt_eci_rad_s - earth_rate_in_body(fc);
    w.has_rate_ecef = true;
  }
  run_models(w, order_, fc.run);

  const MassProperties<T> mp = read_mass(w);
  out.mass_kg = mp.mass_kg;
  out.inertia_kg_m2 = mp.inertia_kg_m2;
  const auto q = [&](Quantity x) {
    const BoundSource& s = quantity(x);
    return s.bound() ? read(s, w) : constant<T>(0.0, n);
  };
  if (has_aero_ && !fc.air.vacuum) {
    AeroCoefficients<T> c;
    c.body_axes = quantity(Quantity::force_x).bound();
    if (c.body_axes) {
      c.body_x = q(Quantity::force_x);
      c.body_z = q(Quantity::force_z);
    } else {
      c.lift = q(Quantity::lift);
      c.drag = q(Quantity::drag);
    }
    c.side = q(Quantity::force_y);
    c.roll = q(Quantity::roll);
    c.pitch = q(Quantity::pitch);
    c.yaw = q(Quantity::yaw);
    aero_loads(fc.air, c, geometry_, mp.cm_wrt_mrc_m, out.aero_force_N, out.aero_moment_Nm);
  }
  if (has_aero_loads_ && !fc.air.vacuum) {
    // Forces and moments a model gives directly, the moments about the MRC: moved to the CM as
    // the coefficients' are, M_cm = M_mrc - (r_cm - r_mrc) x F.
    const Vec3<T> f(q(Quantity::aero_force_x), q(Quantity::aero_force_y),
                    q(Quantity::aero_force_z));
    const Vec3<T> m(q(Quantity::aero_moment_roll), q(Quantity::aero_moment_pitch),
                    q(Quantity::aero_moment_yaw));
    if (has_aero_) {
      out.aero_force_N += f;
      out.aero_moment_Nm += m - mp.cm_wrt_mrc_m.cross(f);
    } else {
      out.aero_force_N = f;
      out.aero_moment_Nm = m - mp.cm_wrt_mrc_m.cross(f);
    }
  }
  const auto any = [&](Quantity a, Quantity b, Quantity c) {
    return quantity(a).bound() || quantity(b).bound() || quantity(c).bound();
  };
  if (any(Quantity::thrust_x, Quantity::thrust_y, Quantity::thrust_z)) {
    out.propulsive_force_N =
        Vec3<T>(q(Quantity::thrust_x), q(Quantity::thrust_y), q(Quantity::thrust_z));
  }
  if (any(Quantity::thrust_roll, Quantity::thrust_pitch, Quantity::thrust_yaw)) {
    out.propulsive_moment_Nm =
        Vec3<T>(q(Quantity::thrust_roll), q(Quantity::thrust_pitch), q(Quantity::thrust_yaw));
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const State& s = states_[i];
    const bool flows =
        !s.discrete && (!s.rate_while.bound() || on(value_of(read(s.rate_while, w))));
    out.vehicle_state_rates[i] = flows ? read(s.rate, w) : constant<T>(0.0, n);
  }
}

template void ComposedVehicle::compute(const FlightCondition<double>&, VehicleLoads<double>&) const;
template void ComposedVehicle::compute(const FlightCondition<AD>&, VehicleLoads<AD>&) const;

template <class T>
Vec3<T> ComposedVehicle::cm_shift(std::span<const T> states, const VehicleRunState& run) const {
  const Eigen::Index n = [&]() -> Eigen::Index {
    if constexpr (std::is_same_v<T, double>) {
      return 0;
    } else {
      return states.empty() ? 0 : states[0].derivatives().size();
    }
  }();
  if (!cm_moves_) return Vec3<T>(constant<T>(0.0, n), constant<T>(0.0, n), constant<T>(0.0, n));
  std::vector<std::vector<T>>* values = nullptr;
  if constexpr (std::is_same_v<T, double>) {
    values = &static_cast<ComposedScratch&>(*run.scratch).values;
  } else {
    values = &ad_work(run);
  }
  Work<T> w{values, states, run.parameters, nullptr, n, &run};
  run_models(w, mass_order_, &run);
  const T station =
      (quantity(Quantity::mrc_station).bound() ? read(quantity(Quantity::mrc_station), w)
                                               : constant<T>(0.0, n)) -
      read_mass(w).cm_wrt_mrc_m.x();
  // The shift is + forward, stations + aft.
  return Vec3<T>(constant<T>(initial_cm_station_m_, n) - station, constant<T>(0.0, n),
                 constant<T>(0.0, n));
}

Vec3<double> ComposedVehicle::cm_shift_body_m(std::span<const double> states,
                                              const VehicleRunState& run) const {
  return cm_shift(states, run);
}

Vec3<AD> ComposedVehicle::cm_shift_body_m(std::span<const AD> states,
                                          const VehicleRunState& run) const {
  return cm_shift(states, run);
}

std::vector<std::vector<double>> ComposedVehicle::state_values(
    std::span<const double> states, std::span<const double> parameters) const {
  std::vector<std::vector<double>> values(models_.size());
  for (std::size_t m = 0; m < models_.size(); ++m) values[m] = models_[m].loaded;
  Work<double> w{&values, states, parameters, nullptr, 0};
  run_models(w, state_order_, nullptr);
  return values;
}

bool ComposedVehicle::state_function(const BoundSource& s) const {
  return s.bound() && (s.kind != BoundSource::Kind::signal) &&
         (s.kind != BoundSource::Kind::model || !models_[s.model].reads_signal);
}

MassProperties<double> ComposedVehicle::mass_properties(std::span<const double> states) const {
  if (!mass_is_state_function_) {
    throw std::logic_error(name_ + ": its mass properties depend on the flight condition");
  }
  const std::vector<double> params = initial_parameters();
  std::vector<std::vector<double>> values = state_values(states, params);
  Work<double> w{&values, states, params, nullptr, 0};
  return read_mass(w);
}

std::vector<double> ComposedVehicle::initial_vehicle_states() const {
  std::vector<double> x;
  for (const State& s : states_) x.push_back(s.initial_si);
  return x;
}

std::vector<std::string> ComposedVehicle::vehicle_state_names() const {
  std::vector<std::string> out;
  for (const State& s : states_) out.push_back(s.unit == "nd" ? s.name : s.name + "_" + s.unit);
  return out;
}

std::vector<std::string> ComposedVehicle::parameter_names() const {
  std::vector<std::string> out;
  for (const Parameter& p : parameters_) out.push_back(p.name);
  return out;
}

std::vector<double> ComposedVehicle::initial_parameters() const {
  std::vector<double> out;
  for (const Parameter& p : parameters_) out.push_back(p.initial_si);
  return out;
}

void ComposedVehicle::check_parameter(std::size_t index, double value_si) const {
  const Parameter& p = parameters_.at(index);
  const auto text = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return std::string(buf);
  };
  if (!p.allowed_si.empty() &&
      std::find(p.allowed_si.begin(), p.allowed_si.end(), value_si) == p.allowed_si.end()) {
    std::string list;
    for (double a : p.allowed_si) list += (list.empty() ? "" : ", ") + text(a);
    throw std::invalid_argument(p.name + " = " + text(value_si) + " (SI) is not one of " + list);
  }
  if ((p.min_si && value_si < *p.min_si) || (p.max_si && value_si > *p.max_si)) {
    throw std::invalid_argument(p.name + " = " + text(value_si) + " (SI) is outside [" +
                                (p.min_si ? text(*p.min_si) : "-inf") + ", " +
                                (p.max_si ? text(*p.max_si) : "inf") + "]");
  }
}

std::unique_ptr<VehicleScratch> ComposedVehicle::make_scratch() const {
  auto s = std::make_unique<ComposedScratch>();
  for (const BoundModel& m : models_) {
    s->values.push_back(m.is_static ? m.loaded : m.start);
    s->ad_values.emplace_back(m.start.size());
  }
  s->rates.assign(states_.size(), 0.0);
  return s;
}

void ComposedVehicle::prepare_run(VehicleRunState& run) const {
  bool perturbed = false;
  for (std::size_t m : static_order_) perturbed = perturbed || run.perturbation(m) != nullptr;
  if (!perturbed) return;
  auto& s = static_cast<ComposedScratch&>(*run.scratch);
  for (std::size_t m : static_order_) s.values[m] = models_[m].start;
  Work<double> w{&s.values, {}, run.parameters, nullptr, 0};
  run_models(w, static_order_, &run);
}

std::vector<DmlModelRef> ComposedVehicle::dml_models() const {
  std::vector<DmlModelRef> out;
  for (const BoundModel& m : models_) out.push_back(DmlModelRef{&m.model, &m.start, m.is_static});
  return out;
}

std::vector<ComposedVehicle::ModelInfo> ComposedVehicle::models() const {
  std::vector<ModelInfo> out;
  for (const BoundModel& m : models_) out.push_back(ModelInfo{m.name, &m.model, m.line});
  return out;
}

std::vector<std::string> ComposedVehicle::extra_column_names() const {
  std::vector<std::string> out;
  for (const Column& c : columns_) out.push_back(c.name);
  return out;
}

void ComposedVehicle::extra_columns(const FlightCondition<double>& fc,
                                    std::span<double> values) const {
  auto& scratch = static_cast<ComposedScratch&>(*fc.run->scratch);
  VehicleLoads<double> loads;
  loads.vehicle_state_rates = scratch.rates;
  compute(fc, loads);
  Work<double> w{&scratch.values, fc.vehicle_states, fc.run->parameters, &fc, 0};
  read_columns(w, values);
}

void ComposedVehicle::extra_columns_of_pass(const FlightCondition<AD>& fc,
                                            std::span<AD> values) const {
  auto& scratch = static_cast<ComposedScratch&>(*fc.run->scratch);
  Work<AD> w{&scratch.ad_values,
             fc.vehicle_states,
             fc.run->parameters,
             &fc,
             fc.position.altitude_m.derivatives().size(),
             fc.run};
  read_columns(w, values);
}

template <class T>
void ComposedVehicle::read_columns(const Work<T>& w, std::span<T> values) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    values[i] = read(columns_[i].source, w) / columns_[i].unit_factor;
}

std::string ComposedVehicle::event_note(const Event& e, std::span<const double> before,
                                        std::span<const double> after,
                                        std::span<const double> parameters) const {
  std::string note = e.note.empty() ? e.name : e.note;
  char buf[200];
  // What the change did to the vehicle, where that depends on its states alone.
  auto vb = state_values(before, parameters), va = state_values(after, parameters);
  const Work<double> wb{&vb, before, parameters, nullptr, 0};
  const Work<double> wa{&va, after, parameters, nullptr, 0};
  if (mass_is_state_function_) {
    std::snprintf(buf, sizeof buf, "; mass %.6f -> %.6f kg", read_mass(wb).mass_kg,
                  read_mass(wa).mass_kg);
    note += buf;
  }
  const BoundSource& thrust = quantity(Quantity::thrust_x);
  if (state_function(thrust)) {
    std::snprintf(buf, sizeof buf, "; thrust %.0f -> %.0f N", read(thrust, wb), read(thrust, wa));
    note += buf;
  }
  if (cm_moves_) {
    const auto station = [&](const Work<double>& w) {
      const BoundSource& mrc = quantity(Quantity::mrc_station);
      return (mrc.bound() ? read(mrc, w) : 0.0) - read_mass(w).cm_wrt_mrc_m.x();
    };
    std::snprintf(buf, sizeof buf, "; CM %.6f -> %.6f m aft of the datum", station(wb),
                  station(wa));
    note += buf;
  }
  for (const Change& c : e.changes) {
    if (!c.state) continue;
    std::snprintf(buf, sizeof buf, "; %s %.10g -> %.10g", states_[c.index].name.c_str(),
                  before[c.index], after[c.index]);
    note += buf;
  }
  return note;
}

}  // namespace gnomon::models
