#include "models/vehicles/twostage.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include "core/rotation.hpp"
#include "core/wgs84.hpp"
#include "models/vehicles/aero_coefficients.hpp"

namespace gnomon::models {
namespace ts = twostage;

namespace {

// A constant with the derivative length of `ref`: Eigen's AutoDiff asserts when an expression
// of derivative-free scalars meets a seeded one (core/README.md).
template <class T>
T constant_like(double value, const T& ref) {
  if constexpr (std::is_same_v<T, double>) {
    (void)ref;
    return value;
  } else {
    return ad_constant(value, ref.derivatives().size());
  }
}

// Reused by the double right-hand side so it allocates nothing; one per run.
struct TwoStageScratch final : VehicleScratch {
  std::vector<double> aero, prop, inertia;
  // The inputs `inertia` was last evaluated at (staged flag, fuel used 1 and 2).
  std::array<double, 3> inertia_inputs = {NAN, NAN, NAN};
};

bool on(double flag) {
  return flag > 0.5;
}

dml::Model load_with(const std::string& path) {
  return dml::Model::load(path);
}

std::vector<double> start_values(const dml::Model& m,
                                 const std::vector<std::pair<std::string, double>>& overrides) {
  std::vector<double> v = m.initial_values<double>();
  for (const auto& [var, value] : overrides) override_constant(m, v, var, value);
  return v;
}

}  // namespace

TwoStageRocket::TwoStageRocket(const TwoStageConfig& c)
    : name_(c.name),
      coast_s_(c.coast_s),
      aero_(load_with(c.aero_path)),
      prop_(load_with(c.prop_path)),
      inertia_(load_with(c.inertia_path)),
      aero_ports_(aero_),
      prop_ports_(prop_),
      inertia_ports_(inertia_),
      aero_start_(start_values(aero_, c.aero_overrides)),
      prop_start_(start_values(prop_, c.prop_overrides)),
      inertia_start_(start_values(inertia_, c.inertia_overrides)) {
  if (!(coast_s_ >= 0.0)) throw std::runtime_error(name_ + ": coast time must not be negative");
  std::vector<double> v = aero_start_;
  aero_.evaluate(v);
  geometry_ = aero_ports_.geometry(v);

  v = inertia_start_;
  inertia_.evaluate(v);
  capacity_kg_[0] = inertia_ports_.stage1_capacity.si(v);
  capacity_kg_[1] = inertia_ports_.stage2_capacity.si(v);
  for (double cap : capacity_kg_) {
    if (!(cap > 0.0)) {
      throw std::runtime_error(inertia_.path() + ": stage fuel capacity is not positive");
    }
  }

  std::vector<double> prop_work = prop_start_;
  for (int stage = 0; stage <= 2; ++stage) {
    const PropOutput p = propulsion(stage == 1, stage == 2, prop_work);
    thrust_N_[stage] = p.force_x;
    mass_rate_kg_s_[stage] = p.mass_rate;
  }
  if (!(mass_rate_kg_s_[1] > 0.0 && mass_rate_kg_s_[2] > 0.0)) {
    throw std::runtime_error(prop_.path() + ": a firing stage has no propellant flow");
  }

  const std::vector<double> x0 = initial_vehicle_states();
  initial_cm_from_nose_m_ = mrc_from_nose_m(x0) - mass_properties(x0).cm_wrt_mrc_m.x();
}

template <class T>
void TwoStageRocket::evaluate_inertia(std::span<const T> x, std::vector<T>& v) const {
  const T& ref = x[ts::kStage1FuelUsed];
  inertia_ports_.staged.set_si(v, constant_like(on(value_of(x[ts::kStaged])) ? 1.0 : 0.0, ref));
  inertia_ports_.stage1_fuel_used.set_si(v, x[ts::kStage1FuelUsed]);
  inertia_ports_.stage2_fuel_used.set_si(v, x[ts::kStage2FuelUsed]);
  inertia_.evaluate(v);
}

// The equations of motion ask for the CM shift and then for the loads at the same state, so the
// double path evaluates the inertia model again only when its inputs change.
const std::vector<double>& TwoStageRocket::inertia_work(std::span<const double> x,
                                                        const VehicleRunState& run) const {
  auto& scratch = static_cast<TwoStageScratch&>(*run.scratch);
  const std::array<double, 3> inputs = {on(x[ts::kStaged]) ? 1.0 : 0.0, x[ts::kStage1FuelUsed],
                                        x[ts::kStage2FuelUsed]};
  if (inputs != scratch.inertia_inputs) {
    evaluate_inertia(x, scratch.inertia);
    scratch.inertia_inputs = inputs;
  }
  return scratch.inertia;
}

std::unique_ptr<VehicleScratch> TwoStageRocket::make_scratch() const {
  auto s = std::make_unique<TwoStageScratch>();
  s->aero = aero_start_;
  s->prop = prop_start_;
  s->inertia = inertia_start_;
  return s;
}

template <class T>
Vec3<T> TwoStageRocket::cm_shift(std::span<const T> x, const VehicleRunState& run) const {
  const T& ref = x[ts::kStage1FuelUsed];
  auto shift = [&](const std::vector<T>& v) {
    // cm_wrt_mrc is + forward, the model's stations + aft.
    const T cm_from_nose =
        inertia_ports_.mrc_from_nose.si(v) - inertia_ports_.mass.read(v).cm_wrt_mrc_m.x();
    return Vec3<T>(constant_like(initial_cm_from_nose_m_, ref) - cm_from_nose,
                   constant_like(0.0, ref), constant_like(0.0, ref));
  };
  if constexpr (std::is_same_v<T, double>) {
    return shift(inertia_work(x, run));
  } else {
    (void)run;
    std::vector<T> v(inertia_start_.begin(), inertia_start_.end());
    evaluate_inertia(x, v);
    return shift(v);
  }
}

template Vec3<double> TwoStageRocket::cm_shift(std::span<const double>,
                                               const VehicleRunState&) const;
template Vec3<AD> TwoStageRocket::cm_shift(std::span<const AD>, const VehicleRunState&) const;

std::vector<double> TwoStageRocket::initial_vehicle_states() const {
  std::vector<double> x(ts::kStateCount, 0.0);
  x[ts::kStage1Firing] = 1.0;  // stage 1 fires from t = 0
  return x;
}

std::vector<std::string> TwoStageRocket::vehicle_state_names() const {
  return {"stage1_fuel_used_kg", "stage2_fuel_used_kg", "stage1_firing", "stage2_firing", "staged"};
}

TwoStageRocket::PropOutput TwoStageRocket::propulsion(bool stage1_firing, bool stage2_firing,
                                                      std::vector<double>& v) const {
  prop_ports_.stage1_firing.set_si(v, stage1_firing ? 1.0 : 0.0);
  prop_ports_.stage2_firing.set_si(v, stage2_firing ? 1.0 : 0.0);
  prop_.evaluate(v);
  return PropOutput{prop_ports_.force_x.si(v),  prop_ports_.force_y.si(v),
                    prop_ports_.force_z.si(v),  prop_ports_.moment_l.si(v),
                    prop_ports_.moment_m.si(v), prop_ports_.moment_n.si(v),
                    prop_ports_.mass_rate.si(v)};
}

std::vector<double> TwoStageRocket::inertia_values(std::span<const double> x) const {
  std::vector<double> v = inertia_start_;
  evaluate_inertia(x, v);
  return v;
}

MassProperties<double> TwoStageRocket::mass_properties(std::span<const double> x) const {
  return inertia_ports_.mass.read(inertia_values(x));
}

double TwoStageRocket::mrc_from_nose_m(std::span<const double> x) const {
  return inertia_ports_.mrc_from_nose.si(inertia_values(x));
}

template <class T>
void TwoStageRocket::compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const {
  const auto& x = fc.vehicle_states;
  const bool stage1_firing = on(value_of(x[ts::kStage1Firing]));
  const bool stage2_firing = on(value_of(x[ts::kStage2Firing]));
  const T& ref = x[ts::kStage1FuelUsed];

  auto& scratch = static_cast<TwoStageScratch&>(*fc.run->scratch);
  // The flags are the prop model's only inputs, so its outputs are constants of the state.
  const PropOutput p = propulsion(stage1_firing, stage2_firing, scratch.prop);
  out.propulsive_force_N = Vec3<T>(constant_like(p.force_x, ref), constant_like(p.force_y, ref),
                                   constant_like(p.force_z, ref));
  out.propulsive_moment_Nm = Vec3<T>(constant_like(p.moment_l, ref), constant_like(p.moment_m, ref),
                                     constant_like(p.moment_n, ref));
  auto& rates = out.vehicle_state_rates;
  rates[ts::kStage1FuelUsed] = constant_like(stage1_firing ? p.mass_rate : 0.0, ref);
  rates[ts::kStage2FuelUsed] = constant_like(stage2_firing ? p.mass_rate : 0.0, ref);
  rates[ts::kStage1Firing] = constant_like(0.0, ref);
  rates[ts::kStage2Firing] = constant_like(0.0, ref);
  rates[ts::kStaged] = constant_like(0.0, ref);

  MassProperties<T> mp;
  AeroCoefficients<T> coeff;
  if constexpr (std::is_same_v<T, double>) {
    mp = inertia_ports_.mass.read(inertia_work(x, *fc.run));
    if (!fc.air.vacuum) {
      aero_ports_.feed(fc.air, scratch.aero);
      aero_.evaluate(scratch.aero);
      coeff = aero_ports_.read(scratch.aero);
    }
  } else {
    std::vector<T> iv(inertia_start_.begin(), inertia_start_.end());
    evaluate_inertia(x, iv);
    mp = inertia_ports_.mass.read(iv);
    if (!fc.air.vacuum) {
      std::vector<T> av(aero_start_.begin(), aero_start_.end());
      aero_ports_.feed(fc.air, av);
      aero_.evaluate(av);
      coeff = aero_ports_.read(av);
    }
  }
  out.mass_kg = mp.mass_kg;
  out.inertia_kg_m2 = mp.inertia_kg_m2;
  if (!fc.air.vacuum) {
    aero_loads(fc.air, coeff, geometry_, mp.cm_wrt_mrc_m, out.aero_force_N, out.aero_moment_Nm);
  }
}

template void TwoStageRocket::compute(const FlightCondition<double>&, VehicleLoads<double>&) const;
template void TwoStageRocket::compute(const FlightCondition<AD>&, VehicleLoads<AD>&) const;

std::string TwoStageRocket::note(const char* what, std::span<const double> before,
                                 std::span<const double> after) const {
  const auto mb = mass_properties(before), ma = mass_properties(after);
  const double tb = thrust_N_[on(before[ts::kStage1Firing])   ? 1
                              : on(before[ts::kStage2Firing]) ? 2
                                                              : 0];
  const double ta = thrust_N_[on(after[ts::kStage1Firing])   ? 1
                              : on(after[ts::kStage2Firing]) ? 2
                                                             : 0];
  const double rb = mrc_from_nose_m(before), ra = mrc_from_nose_m(after);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s; mass %.6f -> %.6f kg; thrust %.0f -> %.0f N; MRC %.6f -> %.6f m and "
                "CM %.6f -> %.6f m aft of the nose",
                what, mb.mass_kg, ma.mass_kg, tb, ta, rb, ra, rb - mb.cm_wrt_mrc_m.x(),
                ra - ma.cm_wrt_mrc_m.x());
  return buf;
}

std::vector<VehicleEvent> TwoStageRocket::vehicle_events() const {
  std::vector<VehicleEvent> ev(3);

  ev[0].name = "stage1_burnout";
  ev[0].g = [cap = capacity_kg_[0]](double, std::span<const double> x) {
    return x[ts::kStage1FuelUsed] - cap;
  };
  ev[0].direction = +1;
  ev[0].apply = [this](double, std::span<double> x, std::span<double>) {
    const std::vector<double> before(x.begin(), x.end());
    // The root lies within rounding of empty; empty is what burnout means.
    x[ts::kStage1FuelUsed] = capacity_kg_[0];
    x[ts::kStage1Firing] = 0.0;
    return note("stage 1 empty, engine off, stage 1 kept", before, x);
  };
  ev[0].then = "staging_stage2_ignition";
  ev[0].then_delay_s = coast_s_;

  ev[1].name = "staging_stage2_ignition";
  ev[1].apply = [this](double, std::span<double> x, std::span<double>) {
    if (on(x[ts::kStage1Firing])) {
      throw std::logic_error(name_ + ": staging while stage 1 still fires");
    }
    const std::vector<double> before(x.begin(), x.end());
    x[ts::kStaged] = 1.0;
    x[ts::kStage2Firing] = 1.0;
    return note("stage 1 dropped, stage 2 lit", before, x);
  };

  ev[2].name = "stage2_burnout";
  ev[2].g = [cap = capacity_kg_[1]](double, std::span<const double> x) {
    return x[ts::kStage2FuelUsed] - cap;
  };
  ev[2].direction = +1;
  ev[2].apply = [this](double, std::span<double> x, std::span<double>) {
    const std::vector<double> before(x.begin(), x.end());
    x[ts::kStage2FuelUsed] = capacity_kg_[1];
    x[ts::kStage2Firing] = 0.0;
    return note("stage 2 empty, engine off", before, x);
  };
  return ev;
}

std::vector<std::string> TwoStageRocket::extra_column_names() const {
  return {"mass_kg",  "stage1_fuel_used_kg", "stage2_fuel_used_kg",
          "thrust_N", "cm_wrt_mrc_x_m",      "inertia_pitch_kg_m2",
          "staged"};
}

void TwoStageRocket::extra_columns(const FlightCondition<double>& fc,
                                   std::span<double> values) const {
  std::array<double, ts::kStateCount> rates{};
  VehicleLoads<double> loads;
  loads.vehicle_state_rates = rates;
  compute(fc, loads);
  const auto& x = fc.vehicle_states;
  const auto mp = mass_properties(x);
  values[0] = loads.mass_kg;
  values[1] = x[ts::kStage1FuelUsed];
  values[2] = x[ts::kStage2FuelUsed];
  values[3] = loads.propulsive_force_N.x();
  values[4] = mp.cm_wrt_mrc_m.x();
  values[5] = loads.inertia_kg_m2(1, 1);
  values[6] = x[ts::kStaged];
}

}  // namespace gnomon::models
