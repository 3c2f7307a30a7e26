// Loading a ComposedVehicle: every name of the vehicle file bound to an index, every unit to an
// SI factor, the models put in dependency order, once (docs/vehicle-file.md).
#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "core/text.hpp"
#include "models/vehicles/composed_vehicle.hpp"
#include "models/vehicles/dml_port.hpp"

namespace gnomon::models {

class ComposedLoader {
 public:
  ComposedLoader(ComposedVehicle& v, const ComposedVehicleSpec& spec) : v_(v), spec_(spec) {}
  void load();

 private:
  using Kind = BoundSource::Kind;
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw VehicleFileError(spec_.file + ":" + std::to_string(line) + ": " + message);
  }
  void warn(int line, const std::string& message) {
    v_.findings_.push_back(VehicleFinding{line, message});
  }
  DmlUnit unit_of(const std::string& units, int line, const std::string& what) const;
  BoundSource resolve(const std::string& text, int line, bool allow_number = false,
                      UnitDimension number_dimension = UnitDimension::dimensionless,
                      double number_factor = 1.0);
  void check_dimension(const BoundSource& s, UnitDimension want, int line,
                       const std::string& what) const;
  void warn_dimensionless(const BoundSource& s, const std::string& units, int line,
                          const std::string& what);
  double load_value(const BoundSource& s, int line) const;
  void load_parameters();
  void load_states();
  void load_models();
  ComposedVehicle::BoundModel load_model(const SpecModel& sm) const;
  ComposedVehicle::Feed wire_input(std::size_t slot, const SpecModel& sm, const SpecWire& w,
                                   std::set<std::size_t>& fed);
  void wire_unfed(std::size_t slot, const SpecModel& sm, std::size_t k);
  void wire_model(std::size_t slot, const SpecModel& sm);
  void order_models();
  std::vector<std::size_t> dependency_order() const;
  [[noreturn]] void report_cycle(std::size_t reader, std::size_t source, const BoundSource& wire,
                                 const std::vector<std::size_t>& stack) const;
  void classify_model(std::size_t m);
  void evaluate_at_load();
  void bind_quantities();
  void bind_by_standard_name(const QuantityInfo& info, BoundSource& slot, int& line);
  void bind_states();
  void bind_mass();
  void load_events();
  void load_trigger(const SpecEvent& se, ComposedVehicle::Event& e);
  void load_follower(const SpecEvent& se, std::size_t slot_of_se,
                     const std::map<std::string, std::size_t>& slot);
  ComposedVehicle::Change load_change(const SpecWire& s);
  void load_columns();
  void load_linear_inputs();
  void report_unused();
  void mark_used(const BoundSource& s) {
    if (s.kind == Kind::model) used_.insert({s.model, s.index});
  }
  std::set<std::size_t> reached_models(const BoundSource& s) const;
  static bool is_air_data(FlightSignal signal) {
    const auto& all = flight_signals();
    return std::any_of(all.begin(), all.end(),
                       [&](const auto& s) { return s.signal == signal && s.air_data; });
  }
  bool reaches(const BoundSource& s, const std::function<bool(const BoundSource&)>& pred) const;

  ComposedVehicle& v_;
  const ComposedVehicleSpec& spec_;
  std::map<std::string, std::size_t> model_slot_, param_slot_, state_slot_;
  std::set<std::pair<std::size_t, std::size_t>> used_;
};

DmlUnit ComposedLoader::unit_of(const std::string& units, int line, const std::string& what) const {
  const auto u = find_unit(units);
  if (!u) fail(line, what + ": no SI conversion known for units \"" + units + "\"");
  return *u;
}

BoundSource ComposedLoader::resolve(const std::string& text, int line, bool allow_number,
                                    UnitDimension number_dimension, double number_factor) {
  BoundSource s;
  s.text = text;
  if (allow_number) {
    std::istringstream ss(text);
    double x = 0.0;
    std::string rest;
    if ((ss >> x) && !(ss >> rest) && std::isfinite(x)) {
      s.kind = Kind::constant;
      s.value_si = x * number_factor;
      s.dimension = number_dimension;
      return s;
    }
  }
  const auto dot = text.find('.');
  if (dot == std::string::npos) {
    const auto sig = find_flight_signal(text);
    if (!sig) {
      std::string known;
      for (const auto& f : flight_signals())
        known += (known.empty() ? "" : ", ") + std::string(f.name);
      fail(line, "\"" + text +
                     "\" is not a flight-condition signal, MODEL.VARIABLE, parameter.NAME or "
                     "state.NAME (signals: " +
                     known + ")");
    }
    s.kind = Kind::signal;
    s.signal = sig->signal;
    s.dimension = sig->dimension;
    return s;
  }
  const std::string head = text.substr(0, dot), tail = text.substr(dot + 1);
  // A declared parameter or state, by its section's name.
  const auto declared = [&](const auto& slots, const auto& declarations, Kind kind) {
    const auto it = slots.find(tail);
    if (it == slots.end()) fail(line, "\"" + text + "\": no [" + head + " " + tail + "]");
    s.kind = kind;
    s.index = it->second;
    s.dimension = unit_of(declarations[it->second].unit, line, text).dimension;
    return s;
  };
  if (head == "parameter") return declared(param_slot_, spec_.parameters, Kind::parameter);
  if (head == "state") return declared(state_slot_, spec_.states, Kind::state);
  const auto it = model_slot_.find(head);
  if (it == model_slot_.end()) {
    fail(line, "\"" + text + "\": no [model " + head + "] (nor parameter. or state.)");
  }
  const auto& model = v_.models_[it->second].model;
  const auto var = find_variable(model, tail);
  if (!var) fail(line, "\"" + text + "\": " + model.path() + " has no variable \"" + tail + "\"");
  const DmlUnit u = unit_of(model.variables()[*var].units, line, text);
  s.kind = Kind::model;
  s.model = it->second;
  s.index = *var;
  s.si_factor = u.si_factor;
  s.dimension = u.dimension;
  return s;
}

void ComposedLoader::check_dimension(const BoundSource& s, UnitDimension want, int line,
                                     const std::string& what) const {
  if (s.dimension == want) return;
  fail(line, "unit mismatch: " + what + " is " + dimension_name(want) + " but " + s.text + " is " +
                 dimension_name(s.dimension));
}

// nd, frac and pct all convert to SI with factor 1, so a fraction fed into a percentage is
// off by 100 without any error: say so.
void ComposedLoader::warn_dimensionless(const BoundSource& s, const std::string& units, int line,
                                        const std::string& what) {
  std::string from;
  if (s.kind == Kind::model) from = v_.models_[s.model].model.variables()[s.index].units;
  if (s.kind == Kind::parameter) from = spec_.parameters[s.index].unit;
  if (s.kind == Kind::state) from = spec_.states[s.index].unit;
  const auto scaled = [](const std::string& u) { return u == "pct" || u == "frac"; };
  if (from.empty() || from == units || !(scaled(from) || scaled(units))) return;
  warn(line, what + " is " + units + " but is fed " + from + " from " + s.text +
                 " unconverted (Gnomon does not scale between nd, frac and pct)");
}

// A source's SI value when the vehicle is loaded: models at their load-time evaluation (states
// and parameters initial, signals at the inputs' initial values).
double ComposedLoader::load_value(const BoundSource& s, int line) const {
  switch (s.kind) {
    case Kind::constant:
      return s.value_si;
    case Kind::parameter:
      return v_.parameters_[s.index].initial_si;
    case Kind::model:
    case Kind::state:
      return v_.start_value(s, nullptr);
    default:
      fail(line, s.text + ": a flight-condition signal has no value when the vehicle is loaded");
  }
}

void ComposedLoader::load_parameters() {
  for (std::size_t i = 0; i < spec_.parameters.size(); ++i) {
    const SpecParameter& p = spec_.parameters[i];
    if (!param_slot_.emplace(p.name, i).second) fail(p.line, "parameter " + p.name + " twice");
    const DmlUnit u = unit_of(p.unit, p.line, "parameter " + p.name);
    ComposedVehicle::Parameter bp;
    bp.name = p.name;
    bp.initial_si = p.initial * u.si_factor;
    for (double a : p.allowed) bp.allowed_si.push_back(a * u.si_factor);
    if (p.has_min) bp.min_si = p.min * u.si_factor;
    if (p.has_max) bp.max_si = p.max * u.si_factor;
    v_.parameters_.push_back(std::move(bp));
    try {
      v_.check_parameter(i, v_.parameters_.back().initial_si);
    } catch (const std::invalid_argument& e) {
      fail(p.line, std::string("initial: ") + e.what());
    }
  }
}

void ComposedLoader::load_states() {
  for (std::size_t i = 0; i < spec_.states.size(); ++i) {
    const SpecState& s = spec_.states[i];
    if (!state_slot_.emplace(s.name, i).second) fail(s.line, "state " + s.name + " twice");
    if (param_slot_.count(s.name)) fail(s.line, s.name + " is both a parameter and a state");
    const DmlUnit u = unit_of(s.unit, s.line, "state " + s.name);
    ComposedVehicle::State bs;
    bs.name = s.name;
    bs.unit = s.unit;
    bs.discrete = s.discrete;
    bs.initial_si = s.initial * u.si_factor;
    v_.states_.push_back(std::move(bs));
  }
}

ComposedVehicle::BoundModel ComposedLoader::load_model(const SpecModel& sm) const {
  std::optional<dml::Model> m;
  try {
    m.emplace(dml::Model::load(sm.path));
  } catch (const std::runtime_error& e) {
    fail(sm.line, "model " + sm.name + ": " + e.what());
  }
  ComposedVehicle::BoundModel bm{sm.name, sm.line, std::move(*m), {},    {},    {},
                                 {},      {},      false,         false, false, {}};
  bm.start = bm.model.initial_values<double>();
  for (const SpecOverride& o : sm.overrides) {
    const auto var = find_variable(bm.model, o.variable);
    if (!var) fail(o.line, sm.path + " has no variable \"" + o.variable + "\"");
    if (!bm.model.variables()[*var].is_input) {
      fail(o.line, "\"" + o.variable + "\" is computed by " + sm.path + ", not a constant");
    }
    bm.start[*var] = o.value;
  }
  for (std::size_t k = 0; k < bm.model.variables().size(); ++k) {
    if (!bm.model.variables()[k].is_input) bm.computed.push_back(k);
  }
  return bm;
}

void ComposedLoader::load_models() {
  if (spec_.models.empty()) fail(1, "the vehicle has no [model NAME] section");
  for (std::size_t i = 0; i < spec_.models.size(); ++i) {
    const SpecModel& sm = spec_.models[i];
    if (!model_slot_.emplace(sm.name, i).second) fail(sm.line, "model " + sm.name + " twice");
    if (param_slot_.count(sm.name) || state_slot_.count(sm.name)) {
      fail(sm.line, sm.name + " names a model and a parameter or state");
    }
    if (sm.name == "parameter" || sm.name == "state") {
      fail(sm.line, "a model may not be called \"" + sm.name + "\"");
    }
    v_.models_.push_back(load_model(sm));
  }
  for (std::size_t i = 0; i < spec_.models.size(); ++i) wire_model(i, spec_.models[i]);
}

ComposedVehicle::Feed ComposedLoader::wire_input(std::size_t slot, const SpecModel& sm,
                                                 const SpecWire& w, std::set<std::size_t>& fed) {
  const auto& bm = v_.models_[slot];
  const auto var = find_variable(bm.model, w.target);
  if (!var) fail(w.line, sm.path + " has no variable \"" + w.target + "\"");
  const dml::VariableInfo& info = bm.model.variables()[*var];
  if (!info.is_input) {
    fail(w.line, "\"" + w.target + "\" is computed by " + sm.path + "; only an input can be fed");
  }
  if (!fed.insert(*var).second) fail(w.line, "\"" + w.target + "\" is fed twice");
  BoundSource src = resolve(w.source, w.line);
  if (src.kind == Kind::model && src.model == slot) {
    fail(w.line, "algebraic loop: " + sm.name + "." + w.target + " <- " + w.source);
  }
  const DmlUnit u = unit_of(info.units, w.line, sm.name + "." + w.target);
  check_dimension(src, u.dimension, w.line, sm.name + "." + w.target + " (" + info.units + ")");
  if (info.is_state && src.kind != Kind::state) {
    fail(w.line, sm.name + "." + w.target + " is a DAVE-ML <isState/>: feed it from state.NAME");
  }
  warn_dimensionless(src, info.units, w.line, sm.name + "." + w.target);
  mark_used(src);
  return ComposedVehicle::Feed{*var, u.si_factor, src};
}

void ComposedLoader::wire_unfed(std::size_t slot, const SpecModel& sm, std::size_t k) {
  auto& bm = v_.models_[slot];
  const dml::VariableInfo& info = bm.model.variables()[k];
  const std::string what = sm.name + "." + info.var_id + " (" + info.name + ")";
  if (const auto sig = find_flight_signal(info.name)) {
    const DmlUnit u = unit_of(info.units, sm.line, what);
    BoundSource src;
    src.kind = Kind::signal;
    src.signal = sig->signal;
    src.dimension = sig->dimension;
    src.text = std::string(sig->name);
    check_dimension(src, u.dimension, sm.line, what + " (" + info.units + ")");
    bm.feeds.push_back(ComposedVehicle::Feed{k, u.si_factor, src});
    return;
  }
  if (info.is_state) {
    fail(sm.line, what + " is a DAVE-ML <isState/> that no state feeds (add input." + info.var_id +
                      " = state.NAME)");
  }
  if (info.declared_input && info.is_std_aiaa) {
    fail(sm.line, what +
                      " is a standard AIAA input that is not a flight-condition signal "
                      "Gnomon provides and nothing feeds (add input." +
                      info.var_id + " = SOURCE)");
  }
  const bool overridden =
      std::any_of(sm.overrides.begin(), sm.overrides.end(),
                  [&](const SpecOverride& o) { return find_variable(bm.model, o.variable) == k; });
  if (info.declared_input && !overridden) {
    std::ostringstream ss;
    ss << "unconnected input " << what << " keeps its initial value " << bm.start[k];
    warn(sm.line, ss.str());
  }
}

void ComposedLoader::wire_model(std::size_t slot, const SpecModel& sm) {
  std::set<std::size_t> fed;
  for (const SpecWire& w : sm.inputs)
    v_.models_[slot].feeds.push_back(wire_input(slot, sm, w, fed));
  const std::size_t n = v_.models_[slot].model.variables().size();
  for (std::size_t k = 0; k < n; ++k) {
    if (v_.models_[slot].model.variables()[k].is_input && !fed.count(k)) wire_unfed(slot, sm, k);
  }
  auto& bm = v_.models_[slot];
  if (!sm.active_while.source.empty()) {
    bm.active_while = resolve(sm.active_while.source, sm.active_while.line);
    if (bm.active_while.kind != Kind::state && bm.active_while.kind != Kind::parameter) {
      fail(sm.active_while.line, "active_while takes state.NAME or parameter.NAME");
    }
  }
}

void ComposedLoader::report_cycle(std::size_t reader, std::size_t source, const BoundSource& wire,
                                  const std::vector<std::size_t>& stack) const {
  // The cycle: from the source's place on the stack back to the source, each link a wire.
  std::string cycle;
  const auto at = std::find(stack.begin(), stack.end(), source);
  for (auto it = at; it != stack.end(); ++it) cycle += v_.models_[*it].name + " <- ";
  cycle += v_.models_[source].name;
  int line = v_.models_[reader].line;
  for (const auto& w : spec_.models[reader].inputs) {
    if (w.source.rfind(v_.models_[source].name + ".", 0) == 0) line = w.line;
  }
  fail(line,
       "algebraic loop: " + cycle + " (" + v_.models_[reader].name + " reads " + wire.text + ")");
}

std::vector<std::size_t> ComposedLoader::dependency_order() const {
  const std::size_t n = v_.models_.size();
  std::vector<int> color(n, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<std::size_t> stack, order;
  std::function<void(std::size_t)> visit = [&](std::size_t m) {
    color[m] = 1;
    stack.push_back(m);
    for (const auto& f : v_.models_[m].feeds) {
      if (f.source.kind != Kind::model) continue;
      const std::size_t d = f.source.model;
      if (color[d] == 1) report_cycle(m, d, f.source, stack);
      if (color[d] == 0) visit(d);
    }
    stack.pop_back();
    color[m] = 2;
    order.push_back(m);
  };
  for (std::size_t m = 0; m < n; ++m) {
    if (color[m] == 0) visit(m);
  }
  return order;
}

void ComposedLoader::classify_model(std::size_t m) {
  auto& bm = v_.models_[m];
  bool is_static = !bm.active_while.bound();
  bool reads_air = false;
  bool reads_signal = false;
  for (const auto& f : bm.feeds) {
    switch (f.source.kind) {
      case Kind::model:
        is_static = is_static && v_.models_[f.source.model].is_static;
        reads_air = reads_air || v_.models_[f.source.model].reads_air;
        reads_signal = reads_signal || v_.models_[f.source.model].reads_signal;
        break;
      case Kind::signal:
        is_static = false;
        reads_signal = true;
        reads_air = reads_air || is_air_data(f.source.signal);
        break;
      case Kind::constant:
        break;
      default:
        is_static = false;
    }
    const FlightSignal sig = f.source.signal;
    v_.reads_rate_ecef_ = v_.reads_rate_ecef_ ||
                          (f.source.kind == Kind::signal && (sig == FlightSignal::rate_ecef_roll ||
                                                             sig == FlightSignal::rate_ecef_pitch ||
                                                             sig == FlightSignal::rate_ecef_yaw));
  }
  bm.is_static = is_static;
  bm.reads_air = reads_air;
  bm.reads_signal = reads_signal;
  (is_static ? v_.static_order_ : v_.order_).push_back(m);
  if (!is_static && !reads_signal) v_.state_order_.push_back(m);
}

void ComposedLoader::order_models() {
  // Dependencies come first in the order, so each model's classification sees its sources'.
  for (std::size_t m : dependency_order()) classify_model(m);
}

void ComposedLoader::evaluate_at_load() {
  std::vector<std::vector<double>> values = v_.evaluate_at_start({});
  for (std::size_t m = 0; m < v_.models_.size(); ++m) v_.models_[m].loaded = std::move(values[m]);
}

void ComposedLoader::bind_by_standard_name(const QuantityInfo& info, BoundSource& slot, int& line) {
  // Among the variables the models flag <isOutput/>.
  std::vector<std::string> found;
  for (std::size_t m = 0; m < v_.models_.size(); ++m) {
    const auto& vars = v_.models_[m].model.variables();
    for (std::size_t k = 0; k < vars.size(); ++k) {
      if (vars[k].is_output && (vars[k].name == info.name || vars[k].var_id == info.name)) {
        found.push_back(v_.models_[m].name + "." + vars[k].var_id);
      }
    }
  }
  if (found.size() > 1) {
    fail(spec_.models.front().line, std::string(info.name) + " is an output of " + found[0] +
                                        " and " + found[1] + ": name one in [outputs]");
  }
  if (found.size() == 1) {
    slot = resolve(found[0], spec_.models.front().line);
    line = v_.models_[slot.model].line;
  }
}

void ComposedLoader::bind_quantities() {
  std::array<int, kQuantityCount> line{};
  for (const SpecWire& w : spec_.outputs) {
    const auto q = find_quantity(w.target);
    if (!q) fail(w.line, "\"" + w.target + "\" is not a vehicle quantity (docs/vehicle-file.md)");
    auto& slot = v_.quantities_[static_cast<std::size_t>(*q)];
    if (slot.bound()) fail(w.line, w.target + " bound twice");
    slot = resolve(w.source, w.line);
    line[static_cast<std::size_t>(*q)] = w.line;
  }
  for (std::size_t qi = 0; qi < kQuantityCount; ++qi) {
    const auto q = static_cast<Quantity>(qi);
    const QuantityInfo& info = quantity_info(q);
    auto& slot = v_.quantities_[qi];
    if (!slot.bound()) bind_by_standard_name(info, slot, line[qi]);
    if (!slot.bound()) {
      if (info.required) {
        fail(spec_.models.front().line, std::string("no model output is ") +
                                            std::string(info.name) +
                                            " (required; bind it in [outputs])");
      }
      continue;
    }
    check_dimension(slot, info.dimension, line[qi], std::string(info.name));
    mark_used(slot);
  }
  const auto bound = [&](Quantity q) { return v_.quantity(q).bound(); };
  if (bound(Quantity::force_x) != bound(Quantity::force_z)) {
    fail(spec_.models.front().line,
         "body-axis force coefficients need both aeroBodyForceCoefficient_X and _Z");
  }
  if (bound(Quantity::force_x) && (bound(Quantity::lift) || bound(Quantity::drag))) {
    fail(spec_.models.front().line, "both body-axis X/Z and lift/drag coefficients are bound");
  }
  for (Quantity q : {Quantity::lift, Quantity::drag, Quantity::force_x, Quantity::force_y,
                     Quantity::force_z, Quantity::roll, Quantity::pitch, Quantity::yaw}) {
    v_.has_aero_ = v_.has_aero_ || bound(q);
  }
  for (Quantity q :
       {Quantity::aero_force_x, Quantity::aero_force_y, Quantity::aero_force_z,
        Quantity::aero_moment_roll, Quantity::aero_moment_pitch, Quantity::aero_moment_yaw}) {
    v_.has_aero_loads_ = v_.has_aero_loads_ || bound(q);
  }
  if (v_.has_aero_ && !bound(Quantity::area)) {
    fail(spec_.models.front().line, "aerodynamic coefficients without referenceWingArea");
  }
  // The reference geometry as the models state it when loaded (it is a constant of each file).
  const auto value = [&](Quantity q) {
    return bound(q) ? load_value(v_.quantity(q), line[static_cast<std::size_t>(q)]) : 0.0;
  };
  v_.geometry_ =
      ReferenceGeometry{value(Quantity::area), value(Quantity::span), value(Quantity::chord)};
}

void ComposedLoader::bind_states() {
  for (std::size_t i = 0; i < spec_.states.size(); ++i) {
    const SpecState& s = spec_.states[i];
    auto& bs = v_.states_[i];
    if (s.discrete) {
      if (!s.rate.source.empty()) fail(s.rate.line, "a discrete state has no rate");
    } else {
      if (s.rate.source.empty()) fail(s.line, "continuous state " + s.name + " needs a rate");
      bs.rate = resolve(s.rate.source, s.rate.line);
      const UnitDimension d = unit_of(s.unit, s.line, s.name).dimension;
      const std::pair<UnitDimension, UnitDimension> rates[] = {
          {UnitDimension::mass, UnitDimension::mass_rate},
          {UnitDimension::angle, UnitDimension::angular_rate},
          {UnitDimension::length, UnitDimension::speed}};
      for (const auto& [of, rate] : rates) {
        if (d == of) check_dimension(bs.rate, rate, s.rate.line, "the rate of " + s.name);
      }
      mark_used(bs.rate);
    }
    if (!s.rate_while.source.empty()) {
      bs.rate_while = resolve(s.rate_while.source, s.rate_while.line);
      mark_used(bs.rate_while);
    }
  }
}

std::set<std::size_t> ComposedLoader::reached_models(const BoundSource& s) const {
  std::set<std::size_t> out;
  std::function<void(const BoundSource&)> walk = [&](const BoundSource& src) {
    if (src.kind != Kind::model || !out.insert(src.model).second) return;
    for (const auto& f : v_.models_[src.model].feeds) walk(f.source);
    walk(v_.models_[src.model].active_while);
  };
  walk(s);
  return out;
}

bool ComposedLoader::reaches(const BoundSource& s,
                             const std::function<bool(const BoundSource&)>& pred) const {
  if (pred(s)) return true;
  for (std::size_t m : reached_models(s)) {
    for (const auto& f : v_.models_[m].feeds) {
      if (pred(f.source)) return true;
    }
    if (pred(v_.models_[m].active_while)) return true;
  }
  return false;
}

void ComposedLoader::bind_mass() {
  const Quantity mass_quantities[] = {Quantity::mass, Quantity::ixx,        Quantity::iyy,
                                      Quantity::izz,  Quantity::izx,        Quantity::ixy,
                                      Quantity::iyz,  Quantity::cm_x,       Quantity::cm_y,
                                      Quantity::cm_z, Quantity::mrc_station};
  std::set<std::size_t> closure;
  bool signal = false, state = false;
  for (Quantity q : mass_quantities) {
    const BoundSource& s = v_.quantity(q);
    if (!s.bound()) continue;
    const auto r = reached_models(s);
    closure.insert(r.begin(), r.end());
    signal = signal || reaches(s, [](const BoundSource& x) { return x.kind == Kind::signal; });
    if (q == Quantity::cm_x || q == Quantity::mrc_station) {
      state = state || reaches(s, [](const BoundSource& x) { return x.kind == Kind::state; });
    }
  }
  for (std::size_t m : v_.order_) {
    if (closure.count(m)) v_.mass_order_.push_back(m);
  }
  v_.mass_is_state_function_ = !signal;
  v_.cm_moves_ = state;
  if (v_.cm_moves_ && signal) {
    fail(spec_.models.front().line,
         "the CM moves with the vehicle states, so its mass properties may depend on states and "
         "parameters only, not on flight-condition signals");
  }
  const auto value = [&](Quantity q) {
    return v_.quantity(q).bound() ? load_value(v_.quantity(q), 0) : 0.0;
  };
  v_.initial_cm_station_m_ = value(Quantity::mrc_station) - value(Quantity::cm_x);
}

void ComposedLoader::load_trigger(const SpecEvent& se, ComposedVehicle::Event& e) {
  std::istringstream ss(se.when.target);
  std::string left, op, right, extra;
  ss >> left >> op >> right;
  if (left.empty() || right.empty() || (ss >> extra)) {
    fail(se.when.line, "expected 'when = state.NAME|time >=|<=|crosses VALUE'");
  }
  e.has_trigger_g = true;
  UnitDimension d = UnitDimension::time;
  double factor = 1.0;
  if (left == "time") {
    e.on_time = true;
  } else {
    const BoundSource l = resolve(left, se.when.line);
    if (l.kind != Kind::state) {
      fail(se.when.line,
           "a trigger compares state.NAME or time (an event sees the vehicle "
           "states only), not \"" +
               left + "\"");
    }
    e.state = l.index;
    const DmlUnit u = unit_of(spec_.states[l.index].unit, se.when.line, left);
    d = u.dimension;
    factor = u.si_factor;
  }
  if (op == ">=") {
    e.direction = +1;
  } else if (op == "<=") {
    e.direction = -1;
  } else if (op == "crosses") {
    e.direction = 0;
  } else {
    fail(se.when.line, "\"" + op + "\" is not >=, <= or crosses");
  }
  const BoundSource r = resolve(right, se.when.line, true, d, factor);
  check_dimension(r, d, se.when.line, "the trigger's " + left);
  mark_used(r);
  e.threshold = r;
  (void)load_value(r, se.when.line);  // refuses a signal, which has no value at the start
}

void ComposedLoader::load_follower(const SpecEvent& se, std::size_t slot_of_se,
                                   const std::map<std::string, std::size_t>& slot) {
  const auto it = slot.find(se.after.source);
  if (it == slot.end()) fail(se.after.line, "no [event " + se.after.source + "]");
  if (it->second == slot_of_se) fail(se.after.line, "an event cannot follow itself");
  auto& before = v_.events_[it->second];
  if (!before.then.empty()) {
    fail(se.after.line, "event " + se.after.source + " is already followed by " + before.then);
  }
  before.then = se.name;
  if (se.delay.source.empty()) return;
  const BoundSource d = resolve(se.delay.source, se.delay.line, true, UnitDimension::time);
  check_dimension(d, UnitDimension::time, se.delay.line, "delay");
  before.then_delay = d;
  if (!(load_value(d, se.delay.line) >= 0.0)) fail(se.delay.line, "delay must not be negative");
}

ComposedVehicle::Change ComposedLoader::load_change(const SpecWire& s) {
  const BoundSource target = resolve(s.target, s.line);
  ComposedVehicle::Change c;
  DmlUnit u;
  if (target.kind == Kind::state) {
    u = unit_of(spec_.states[target.index].unit, s.line, s.target);
  } else if (target.kind == Kind::parameter) {
    c.state = false;
    u = unit_of(spec_.parameters[target.index].unit, s.line, s.target);
  } else {
    fail(s.line, "an event sets state.NAME or parameter.NAME, not \"" + s.target + "\"");
  }
  c.index = target.index;
  const BoundSource value = resolve(s.source, s.line, true, u.dimension, u.si_factor);
  check_dimension(value, u.dimension, s.line, s.target);
  mark_used(value);
  c.source = value;
  const double value_si = load_value(value, s.line);
  if (!c.state) {
    try {
      v_.check_parameter(c.index, value_si);
    } catch (const std::invalid_argument& ex) {
      fail(s.line, ex.what());
    }
  }
  return c;
}

void ComposedLoader::load_events() {
  std::map<std::string, std::size_t> slot;
  for (std::size_t i = 0; i < spec_.events.size(); ++i) {
    if (!slot.emplace(spec_.events[i].name, i).second) {
      fail(spec_.events[i].line, "event " + spec_.events[i].name + " twice");
    }
  }
  v_.events_.resize(spec_.events.size());
  for (std::size_t i = 0; i < spec_.events.size(); ++i) {
    const SpecEvent& se = spec_.events[i];
    auto& e = v_.events_[i];
    e.name = se.name;
    e.note = se.note;
    const bool has_when = !se.when.target.empty(), has_after = !se.after.source.empty();
    if (has_when == has_after) {
      fail(se.line, "event " + se.name +
                        (has_when ? " has both when and after"
                                  : " has no trigger (when = ... or "
                                    "after = EVENT)"));
    }
    if (has_when) load_trigger(se, e);
    if (has_after) {
      load_follower(se, i, slot);
    } else if (!se.delay.source.empty()) {
      fail(se.delay.line, "delay is for an event with after = EVENT");
    }
    for (const SpecWire& s : se.sets) e.changes.push_back(load_change(s));
  }
}

void ComposedLoader::load_columns() {
  for (const SpecWire& c : spec_.columns) {
    BoundSource src;
    if (const auto q = find_quantity(c.source)) {
      src = v_.quantity(*q);
      if (!src.bound()) fail(c.line, c.source + " is not bound in this vehicle");
    } else {
      src = resolve(c.source, c.line);
      mark_used(src);
    }
    // The name's unit, when its last parts spell one of the source's dimension
    // (elevatorDeflection_deg, crossTrack_ft); SI otherwise.
    double factor = 1.0;
    for (std::size_t at = c.target.find('_'); at != std::string::npos;
         at = c.target.find('_', at + 1)) {
      const auto u = find_unit(std::string_view(c.target).substr(at + 1));
      if (u && u->dimension == src.dimension) {
        factor = u->si_factor;
        break;
      }
    }
    v_.columns_.push_back(ComposedVehicle::Column{c.target, src, factor});
  }
}

void ComposedLoader::load_linear_inputs() {
  std::set<std::string> names;
  for (std::size_t i = 0; i < spec_.linear_inputs.size(); ++i) {
    const SpecLinearInput& in = spec_.linear_inputs[i];
    if (!names.insert(in.name).second) fail(in.line, "linear input " + in.name + " twice");
    const BoundSource target = resolve(in.adds_to, in.line);
    if (target.kind != Kind::model) {
      fail(in.line, "adds_to names MODEL.VARIABLE, an input of a model, not " + in.adds_to);
    }
    auto& bm = v_.models_[target.model];
    const dml::VariableInfo& info = bm.model.variables()[target.index];
    if (!info.is_input) fail(in.line, in.adds_to + " is computed by its model, not an input");
    if (bm.is_static) {
      fail(in.line, in.adds_to + ": model " + bm.name +
                        " is evaluated once, when the vehicle is loaded; an increment needs a "
                        "model evaluated at every right-hand side");
    }
    const DmlUnit u = unit_of(in.unit, in.line, "linear input " + in.name);
    const DmlUnit to = unit_of(info.units, in.line, in.adds_to);
    if (u.dimension != to.dimension) {
      fail(in.line, "unit mismatch: " + in.adds_to + " (" + info.units + ") is " +
                        dimension_name(to.dimension) + " but linear input " + in.name + " is " +
                        dimension_name(u.dimension));
    }
    // The same unit: exactly the gain (no round trip through SI).
    const double factor = in.gain * (in.unit == info.units ? 1.0 : u.si_factor / to.si_factor);
    bm.increments.push_back({i, target.index, factor});
    v_.linear_inputs_.push_back(LinearInput{in.name, in.unit, in.description});
  }
}

void ComposedLoader::report_unused() {
  for (std::size_t m = 0; m < v_.models_.size(); ++m) {
    const auto& vars = v_.models_[m].model.variables();
    for (std::size_t k = 0; k < vars.size(); ++k) {
      if (vars[k].is_output && !used_.count({m, k})) {
        warn(v_.models_[m].line, "unused output " + v_.models_[m].name + "." + vars[k].var_id +
                                     " (" + vars[k].name + ")");
      }
    }
  }
}

void ComposedLoader::load() {
  v_.file_ = spec_.file;
  v_.name_ = spec_.name;
  load_parameters();
  load_states();
  load_models();
  order_models();
  evaluate_at_load();
  bind_quantities();
  bind_states();
  bind_mass();
  load_events();
  load_columns();
  load_linear_inputs();
  report_unused();
}

ComposedVehicle::ComposedVehicle(const ComposedVehicleSpec& spec) {
  ComposedLoader(*this, spec).load();
  declare_trim(spec);
}

}  // namespace gnomon::models
