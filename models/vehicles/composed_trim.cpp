// A vehicle file's [trim] section (docs/trim-general.md): which parameters a steady-flight trim
// may move, checked against the file's parameters, and which flight-condition quantities it
// solves for.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "models/vehicles/composed_vehicle.hpp"

namespace gnomon::models {

namespace {

[[noreturn]] void fail(const ComposedVehicleSpec& spec, int line, const std::string& message) {
  throw VehicleFileError(spec.file + ":" + std::to_string(line) + ": " + message);
}

std::size_t trim_parameter_slot(const ComposedVehicleSpec& spec, const SpecWire& w) {
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (spec.parameters[i].name == w.target) return i;
  }
  fail(spec, w.line, w.target + ": no [parameter " + w.target + "]");
}

}  // namespace

void ComposedVehicle::declare_trim_controls(const ComposedVehicleSpec& spec) {
  for (const SpecWire& c : spec.trim.controls) {
    std::size_t slot = spec.parameters.size();
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      if (spec.parameters[i].name == c.source) slot = i;
    }
    if (slot == spec.parameters.size()) {
      fail(spec, c.line, "control " + c.source + ": no [parameter " + c.source + "]");
    }
    for (const TrimDeclaration::Control& known : trim_.controls) {
      if (known.slot == slot) fail(spec, c.line, "control " + c.source + " twice");
    }
    const Parameter& p = parameters_[slot];
    if (!p.min_si || !p.max_si) {
      fail(spec, c.line, "control " + c.source + ": the trim needs its [parameter] min and max");
    }
    if (!p.allowed_si.empty()) {
      fail(spec, c.line,
           "control " + c.source +
               ": a parameter with allowed values is a switch, not a control the trim can move");
    }
    const std::string& unit = spec.parameters[slot].unit;
    trim_.controls.push_back(
        TrimDeclaration::Control{p.name, slot, *p.min_si, *p.max_si, unit, si_factor(unit)});
  }
}

void ComposedVehicle::declare_trim_level(const ComposedVehicleSpec& spec) {
  trim_.level = spec.trim.equations.source == "level";
  if (trim_.level && trim_.controls.size() != 2) {
    fail(spec, spec.trim.equations.line,
         "equations = level needs exactly two controls (it solves u', w' and q' with the pitch "
         "and them), not " +
             std::to_string(trim_.controls.size()));
  }
  if (!spec.trim.pitch_limits.source.empty()) {
    if (!trim_.level) {
      fail(spec, spec.trim.pitch_limits.line, "pitch_limits_deg is for equations = level");
    }
    std::istringstream ss(spec.trim.pitch_limits.source);
    double lo = 0.0, hi = 0.0;
    ss >> lo >> hi;
    trim_.pitch_min_rad = lo * si_factor("deg");
    trim_.pitch_max_rad = hi * si_factor("deg");
  }
  for (const auto* list : {&spec.trim.during, &spec.trim.results}) {
    if (!list->empty() && !trim_.level) {
      fail(spec, list->front().line, "during and result are for equations = level");
    }
  }
}

void ComposedVehicle::declare_trim_settings(const ComposedVehicleSpec& spec) {
  const auto reject_control = [&](std::size_t slot, const SpecWire& w, const char* what) {
    for (const TrimDeclaration::Control& c : trim_.controls) {
      if (c.slot == slot) {
        fail(spec, w.line, std::string(what) + " " + w.target + ": it is a control of the trim");
      }
    }
  };
  for (const SpecWire& d : spec.trim.during) {
    const std::size_t slot = trim_parameter_slot(spec, d);
    char* end = nullptr;
    const double x = std::strtod(d.source.c_str(), &end);
    if (end == d.source.c_str() || *end != '\0' || !std::isfinite(x)) {
      fail(spec, d.line, "during " + d.target + ": \"" + d.source + "\" is not a finite number");
    }
    const double si = x * si_factor(spec.parameters[slot].unit);
    try {
      check_parameter(slot, si);
    } catch (const std::invalid_argument& e) {
      fail(spec, d.line, std::string("during: ") + e.what());
    }
    reject_control(slot, d, "during");
    trim_.during.push_back(TrimDeclaration::Setting{slot, si});
  }
  for (const SpecWire& r : spec.trim.results) {
    const std::size_t slot = trim_parameter_slot(spec, r);
    const auto signal = find_flight_signal(r.source);
    if (!signal) {
      fail(spec, r.line,
           "result " + r.target + ": \"" + r.source +
               "\" is not a flight-condition signal (docs/vehicle-file.md)");
    }
    const UnitDimension d = find_unit(spec.parameters[slot].unit)->dimension;
    if (d != signal->dimension) {
      fail(spec, r.line,
           "unit mismatch: result " + r.target + " is " + dimension_name(d) + " but " + r.source +
               " is " + dimension_name(signal->dimension));
    }
    reject_control(slot, r, "result");
    // A value the case gives is the case's: it is not replaced by the trim's.
    if (spec.parameters[slot].set_by_case) continue;
    trim_.results.push_back(TrimDeclaration::Result{slot, r.source});
  }
}

void ComposedVehicle::declare_trim(const ComposedVehicleSpec& spec) {
  declare_trim_controls(spec);
  declare_trim_level(spec);
  declare_trim_settings(spec);
  for (const SpecWire& f : spec.trim.free) {
    if (f.source == "airspeed") {
      trim_.free_airspeed = true;
    } else if (f.source == "flight_path_angle") {
      trim_.free_flight_path_angle = true;
    } else {
      fail(spec, f.line, "free " + f.source + ": airspeed or flight_path_angle");
    }
  }
}

}  // namespace gnomon::models
