#include "scenario/vehicle_file.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "models/vehicles/dml_units.hpp"
#include "scenario/case_schema.hpp"
#include "scenario/case_spec.hpp"
#include "scenario/vehicle_builders.hpp"

namespace gnomon::runner {
namespace fs = std::filesystem;
namespace {

using models::SpecWire;

double number_of(const CaseFile& cf, const CaseEntry& e) {
  const auto x = parse_number(e.value);
  if (!x) cf.fail(e, "\"" + e.value + "\" is not a finite number");
  return *x;
}

std::vector<double> numbers_of(const CaseFile& cf, const CaseEntry& e) {
  std::istringstream ss(e.value);
  std::vector<double> out;
  for (std::string t; ss >> t;) {
    const auto x = parse_number(t);
    if (!x) cf.fail(e, "\"" + t + "\" is not a finite number");
    out.push_back(*x);
  }
  return out;
}

std::string unit_of(const CaseFile& cf, const CaseEntry& e) {
  if (!models::find_unit(e.value)) {
    cf.fail(e, "\"" + e.value +
                   "\" is not a DAVE-ML unit Gnomon converts (kg, s, m, ft, deg, "
                   "rad, rad_s, nd, ... models/vehicles/dml_units.cpp)");
  }
  return e.value;
}

// Refuses a key given twice in its section (except the repeatable ones).
void check_repeats(const CaseFile& cf, const std::vector<const CaseEntry*>& entries,
                   std::initializer_list<std::string_view> repeatable) {
  std::set<std::string> seen;
  for (const CaseEntry* e : entries) {
    if (std::find(repeatable.begin(), repeatable.end(), e->key) != repeatable.end()) continue;
    if (!seen.insert(e->key).second) cf.fail(*e, "given twice in its section");
  }
}

[[noreturn]] void unknown_key(const CaseFile& cf, const CaseEntry& e, const std::string& known) {
  cf.fail(e, "unknown key (known here: " + known + ")");
}

models::SpecModel read_model(const CaseFile& cf, const CaseSection& s) {
  models::SpecModel m;
  m.name = s.name;
  m.line = s.line;
  bool has_file = false;
  const auto entries = cf.entries_in("model", s.name);
  check_repeats(cf, entries, {"override"});
  for (const CaseEntry* e : entries) {
    if (e->key == "file") {
      // Beside the vehicle file (in the working folder for a file named without one), else
      // bundled.
      std::error_code ec;
      m.path = cf.directory().empty() && fs::is_regular_file(e->value, ec)
                   ? e->value
                   : resolve_model_path(cf, e->value);
      m.line = e->line;
      has_file = true;
    } else if (e->key == "override") {
      std::istringstream ss(e->value);
      std::string var, num, extra;
      ss >> var >> num;
      if (var.empty() || num.empty() || (ss >> extra)) {
        cf.fail(*e, "expected 'VARIABLE VALUE' (value in the model's own units)");
      }
      const auto x = parse_number(num);
      if (!x) cf.fail(*e, "\"" + num + "\" is not a finite number");
      m.overrides.push_back(models::SpecOverride{var, *x, e->line});
    } else if (e->key.starts_with("input.") && e->key.size() > 6) {
      m.inputs.push_back(SpecWire{e->key.substr(6), e->value, e->line});
    } else if (e->key == "active_while") {
      m.active_while = SpecWire{"", e->value, e->line};
    } else {
      unknown_key(cf, *e, "file, override, input.VARIABLE, active_while");
    }
  }
  if (!has_file) cf.fail(s, "needs file = DAVE-ML FILE");
  return m;
}

models::SpecParameter read_parameter(const CaseFile& cf, const CaseSection& s) {
  models::SpecParameter p;
  p.name = s.name;
  p.line = s.line;
  bool has_initial = false;
  const auto entries = cf.entries_in("parameter", s.name);
  check_repeats(cf, entries, {});
  for (const CaseEntry* e : entries) {
    if (e->key == "unit") {
      p.unit = unit_of(cf, *e);
    } else if (e->key == "initial") {
      p.initial = number_of(cf, *e);
      has_initial = true;
    } else if (e->key == "allowed") {
      p.allowed = numbers_of(cf, *e);
      if (p.allowed.empty()) cf.fail(*e, "no values");
    } else if (e->key == "min") {
      p.has_min = true;
      p.min = number_of(cf, *e);
    } else if (e->key == "max") {
      p.has_max = true;
      p.max = number_of(cf, *e);
    } else if (e->key != "description") {
      unknown_key(cf, *e, "unit, initial, allowed, min, max, description");
    }
  }
  if (!has_initial) cf.fail(s, "needs initial = VALUE");
  return p;
}

models::SpecState read_state(const CaseFile& cf, const CaseSection& s) {
  models::SpecState st;
  st.name = s.name;
  st.line = s.line;
  const auto entries = cf.entries_in("state", s.name);
  check_repeats(cf, entries, {});
  for (const CaseEntry* e : entries) {
    if (e->key == "kind") {
      if (e->value != "continuous" && e->value != "discrete") {
        cf.fail(*e, "\"" + e->value + "\" is not continuous or discrete");
      }
      st.discrete = e->value == "discrete";
    } else if (e->key == "unit") {
      st.unit = unit_of(cf, *e);
    } else if (e->key == "initial") {
      st.initial = number_of(cf, *e);
    } else if (e->key == "rate") {
      st.rate = SpecWire{"", e->value, e->line};
    } else if (e->key == "rate_while") {
      st.rate_while = SpecWire{"", e->value, e->line};
    } else if (e->key != "description") {
      unknown_key(cf, *e, "kind, unit, initial, rate, rate_while, description");
    }
  }
  return st;
}

models::SpecEvent read_event(const CaseFile& cf, const CaseSection& s) {
  models::SpecEvent ev;
  ev.name = s.name;
  ev.line = s.line;
  const auto entries = cf.entries_in("event", s.name);
  check_repeats(cf, entries, {"set"});
  for (const CaseEntry* e : entries) {
    if (e->key == "when") {
      ev.when = SpecWire{e->value, "", e->line};
    } else if (e->key == "after") {
      ev.after = SpecWire{"", e->value, e->line};
    } else if (e->key == "delay") {
      ev.delay = SpecWire{"", e->value, e->line};
    } else if (e->key == "set") {
      std::istringstream ss(e->value);
      std::string target, value, extra;
      ss >> target >> value;
      if (target.empty() || value.empty() || (ss >> extra)) {
        cf.fail(*e, "expected 'state.NAME VALUE' or 'parameter.NAME VALUE'");
      }
      ev.sets.push_back(SpecWire{target, value, e->line});
    } else if (e->key == "note") {
      ev.note = e->value;
    } else {
      unknown_key(cf, *e, "when, after, delay, set, note");
    }
  }
  return ev;
}

models::SpecLinearInput read_linear_input(const CaseFile& cf, const CaseSection& s) {
  models::SpecLinearInput in;
  in.name = s.name;
  in.line = s.line;
  const auto entries = cf.entries_in("linear_input", s.name);
  check_repeats(cf, entries, {});
  for (const CaseEntry* e : entries) {
    if (e->key == "adds_to") {
      in.adds_to = e->value;
      in.line = e->line;
    } else if (e->key == "unit") {
      in.unit = unit_of(cf, *e);
    } else if (e->key == "gain") {
      in.gain = number_of(cf, *e);
    } else if (e->key == "description") {
      in.description = e->value;
    } else {
      unknown_key(cf, *e, "adds_to, unit, gain, description");
    }
  }
  if (in.adds_to.empty()) cf.fail(s, "needs adds_to = MODEL.VARIABLE (a model input)");
  return in;
}

std::vector<SpecWire> read_pairs(const CaseFile& cf, std::string_view section) {
  std::vector<SpecWire> out;
  const auto entries = cf.entries_in(section);
  check_repeats(cf, entries, {});
  for (const CaseEntry* e : entries) out.push_back(SpecWire{e->key, e->value, e->line});
  return out;
}

// [trim]: control = PARAMETER and free = airspeed|flight_path_angle, each repeatable; checked
// against the parameters when the vehicle is loaded.
void read_trim_during_or_result(const CaseFile& cf, const CaseEntry& e, models::SpecTrim& t) {
  std::istringstream ss(e.value);
  std::string target, value, extra;
  ss >> target >> value;
  if (target.empty() || value.empty() || (ss >> extra)) {
    cf.fail(e, e.key == "during" ? "expected 'PARAMETER VALUE' (VALUE in its unit)"
                                 : "expected 'PARAMETER SIGNAL'");
  }
  (e.key == "during" ? t.during : t.results).push_back(SpecWire{target, value, e.line});
}

// A key that names one value and may appear once.
void read_trim_once(const CaseFile& cf, const CaseEntry& e, SpecWire& into) {
  if (!into.source.empty()) cf.fail(e, "given twice in its section");
  into = SpecWire{"", e.value, e.line};
}

models::SpecTrim read_trim(const CaseFile& cf) {
  models::SpecTrim t;
  for (const CaseEntry* e : cf.entries_in("trim")) {
    if (e->key == "control") {
      t.controls.push_back(SpecWire{"", e->value, e->line});
    } else if (e->key == "free") {
      if (e->value != "airspeed" && e->value != "flight_path_angle") {
        cf.fail(*e, "\"" + e->value + "\": free is airspeed or flight_path_angle");
      }
      t.free.push_back(SpecWire{"", e->value, e->line});
    } else if (e->key == "equations") {
      if (e->value != "steady" && e->value != "level") {
        cf.fail(*e, "\"" + e->value + "\": equations is steady or level");
      }
      read_trim_once(cf, *e, t.equations);
    } else if (e->key == "pitch_limits_deg") {
      const std::vector<double> v = numbers_of(cf, *e);
      if (v.size() != 2 || !(v[0] < v[1])) cf.fail(*e, "expected 'MIN MAX' with MIN < MAX");
      read_trim_once(cf, *e, t.pitch_limits);
    } else if (e->key == "during" || e->key == "result") {
      read_trim_during_or_result(cf, *e, t);
    } else {
      unknown_key(cf, *e, "control, free, equations, pitch_limits_deg, during, result");
    }
  }
  return t;
}

bool wants_name(const CaseSection& s) {
  return s.section == "model" || s.section == "parameter" || s.section == "state" ||
         s.section == "event" || s.section == "linear_input";
}

void check_section_header(const CaseFile& cf, const CaseSection& s) {
  const bool named = !s.name.empty();
  if (s.section != "vehicle" && s.section != "outputs" && s.section != "columns" &&
      s.section != "trim" && !wants_name(s)) {
    cf.fail(s,
            "unknown section (known: [vehicle], [model NAME], [outputs], [parameter NAME], "
            "[state NAME], [event NAME], [columns], [trim], [linear_input NAME])");
  }
  if (wants_name(s) && !named) cf.fail(s, "needs a name: [" + s.section + " NAME]");
  if (!wants_name(s) && named) cf.fail(s, "[" + s.section + "] takes no name");
}

void read_vehicle_section(const CaseFile& cf, models::ComposedVehicleSpec& spec) {
  const auto entries = cf.entries_in("vehicle");
  check_repeats(cf, entries, {});
  for (const CaseEntry* e : entries) {
    if (e->key == "name") {
      spec.name = e->value;
    } else if (e->key != "description") {
      unknown_key(cf, *e, "name, description");
    }
  }
}

void read_section(const CaseFile& cf, const CaseSection& s, models::ComposedVehicleSpec& spec) {
  if (s.section == "vehicle") {
    read_vehicle_section(cf, spec);
  } else if (s.section == "model") {
    spec.models.push_back(read_model(cf, s));
  } else if (s.section == "parameter") {
    spec.parameters.push_back(read_parameter(cf, s));
  } else if (s.section == "state") {
    spec.states.push_back(read_state(cf, s));
  } else if (s.section == "linear_input") {
    spec.linear_inputs.push_back(read_linear_input(cf, s));
  } else if (s.section == "event") {
    spec.events.push_back(read_event(cf, s));
  } else if (s.section == "outputs") {
    spec.outputs = read_pairs(cf, "outputs");
  } else if (s.section == "trim") {
    spec.trim = read_trim(cf);
  } else {
    spec.columns = read_pairs(cf, "columns");
  }
}

models::ComposedVehicleSpec read_spec(const CaseFile& cf) {
  models::ComposedVehicleSpec spec;
  spec.file = cf.path();
  spec.name = fs::path(cf.path()).stem().string();
  bool has_vehicle = false;
  for (const CaseSection& s : cf.sections()) {
    check_section_header(cf, s);
    has_vehicle = has_vehicle || s.section == "vehicle";
    read_section(cf, s, spec);
  }
  if (!has_vehicle) throw CaseError(cf.path() + ":1: no [vehicle] section");
  return spec;
}

// The SI factor of an event-style unit suffix ("_ft", "_s"; none: SI).
std::optional<double> suffix_factor(const std::string& key, const std::string& name) {
  if (key == name) return 1.0;
  if (!key.starts_with(name + "_")) return std::nullopt;
  const std::string suffix = key.substr(name.size() + 1);
  const auto u = models::find_unit(suffix);
  if (!u) return std::nullopt;
  return u->si_factor;
}

}  // namespace

models::ComposedVehicleSpec parse_vehicle_file(const std::string& text, const std::string& path) {
  return read_spec(CaseFile::parse(text, path));
}

models::ComposedVehicleSpec read_vehicle_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw CaseError(path + ": no such vehicle file");
  return read_spec(CaseFile::load(path));
}

std::string resolve_vehicle_path(const CaseFile& cf, const std::string& name) {
  std::error_code ec;
  const fs::path p(name);
  if (p.is_absolute()) return name;
  const fs::path beside = fs::path(cf.directory()) / p;
  if (!cf.directory().empty() && fs::is_regular_file(beside, ec)) return beside.string();
  return (fs::path(data_dir()) / p).string();
}

namespace {

// The [model NAME] a `NAME<suffix>` key of the case's [vehicle] names.
models::SpecModel& model_of(const CaseFile& cf, const CaseEntry& e, std::string_view suffix,
                            models::ComposedVehicleSpec& spec) {
  const std::string name = e.key.substr(0, e.key.size() - suffix.size());
  for (auto& m : spec.models) {
    if (m.name == name) return m;
  }
  cf.fail(e, spec.file + " has no [model " + name + "]");
}

// MODEL_model = FILE | none.
void override_model_file(const CaseFile& cf, const CaseEntry& e,
                         models::ComposedVehicleSpec& spec) {
  models::SpecModel& m = model_of(cf, e, "_model", spec);
  if (e.value == "none") {
    spec.models.erase(spec.models.begin() + (&m - spec.models.data()));
    return;
  }
  m.path = resolve_model_path(cf, e.value);
  std::error_code ec;
  if (!fs::is_regular_file(m.path, ec)) cf.fail(e, m.path + ": cannot open the file");
}

// MODEL_override = VAR VALUE, every entry of the key at once.
void override_model_values(const CaseFile& cf, const CaseEntry& e,
                           models::ComposedVehicleSpec& spec) {
  models::SpecModel& m = model_of(cf, e, "_override", spec);
  try {
    for (const auto& [var, value] : read_overrides(cf, e.key, m.path)) {
      m.overrides.push_back(models::SpecOverride{var, value, m.line});
    }
  } catch (const CaseError&) {
    throw;
  } catch (const std::runtime_error& ex) {
    cf.fail(e, ex.what());
  }
  for (const CaseEntry* same : cf.all("vehicle", e.key)) same->used = true;
}

// PARAMETER[_UNIT] = VALUE; false when no parameter has that name.
bool override_parameter(const CaseFile& cf, const CaseEntry& e, models::ComposedVehicleSpec& spec) {
  for (auto& p : spec.parameters) {
    const auto factor = suffix_factor(e.key, p.name);
    if (!factor) continue;
    const auto x = parse_number(e.value);
    if (!x) cf.fail(e, "\"" + e.value + "\" is not a finite number");
    // In the parameter's own unit as given, with no round trip through SI.
    const bool same_unit = e.key == p.name + "_" + p.unit;
    p.initial = same_unit ? *x : *x * *factor / models::si_factor(p.unit);
    p.set_by_case = true;
    if ((p.has_min && p.initial < p.min) || (p.has_max && p.initial > p.max) ||
        (!p.allowed.empty() &&
         std::find(p.allowed.begin(), p.allowed.end(), p.initial) == p.allowed.end())) {
      cf.fail(e, "outside what " + spec.file + " allows for parameter " + p.name);
    }
    return true;
  }
  return false;
}

[[noreturn]] void fail_unknown_vehicle_key(const CaseFile& cf, const CaseEntry& e,
                                           const models::ComposedVehicleSpec& spec) {
  std::string params;
  std::vector<std::string> keys = {"name"};
  for (const auto& m : spec.models) {
    keys.push_back(m.name + "_model");
    keys.push_back(m.name + "_override");
  }
  for (const auto& p : spec.parameters) {
    params += ", " + p.name + "[_UNIT]";
    keys.push_back(p.name);
  }
  std::string hint;
  for (const auto& k : keys) {
    if (edit_distance(k, e.key) <= 2) {
      hint = "; did you mean " + k + "?";
      break;
    }
  }
  cf.fail(e, "not a key for " + spec.file + " (name, MODEL_model, MODEL_override" + params + ")" +
                 hint);
}

}  // namespace

void apply_case_overrides(const CaseFile& cf, models::ComposedVehicleSpec& spec) {
  // Model files first, so an override is checked against the model the case flies whatever
  // the order of its keys.
  std::vector<const CaseEntry*> entries = cf.entries_in("vehicle");
  std::stable_partition(entries.begin(), entries.end(),
                        [](const CaseEntry* e) { return e->key.ends_with("_model"); });
  std::set<std::string> done;  // repeatable keys are read all at once
  for (const CaseEntry* e : entries) {
    if (e->key == "file" || e->key == "type" || !done.insert(e->key).second) continue;
    e->used = true;
    if (e->key == "name") {
      spec.name = e->value;
    } else if (e->key.ends_with("_model")) {
      override_model_file(cf, *e, spec);
    } else if (e->key.ends_with("_override")) {
      override_model_values(cf, *e, spec);
    } else if (!override_parameter(cf, *e, spec)) {
      fail_unknown_vehicle_key(cf, *e, spec);
    }
  }
}

}  // namespace gnomon::runner
