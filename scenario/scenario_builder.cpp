#include "scenario/scenario_builder.hpp"

#include <utility>

#include "core/units.hpp"
#include "scenario/case_file.hpp"
#include "scenario/planet_section.hpp"
#include "scenario/vehicle_builders.hpp"

namespace gnomon::runner {
namespace {

// Splits an event key into a vehicle parameter and the SI factor of its unit suffix.
bool match_parameter(const std::string& key, const std::string& param, double& factor) {
  static const std::pair<const char*, double> kUnits[] = {
      {"ft", units::ft},     {"m", 1.0},          {"kt", units::knot}, {"ft_s", units::ft},
      {"m_s", 1.0},          {"deg", units::deg}, {"rad", 1.0},        {"s", 1.0},
      {"deg_s", units::deg}, {"rad_s", 1.0},      {"kg", 1.0},
  };
  if (key == param) {
    factor = 1.0;
    return true;
  }
  if (!key.starts_with(param + "_")) return false;
  const std::string suffix = key.substr(param.size() + 1);
  for (const auto& [u, f] : kUnits) {
    if (suffix == u) {
      factor = f;
      return true;
    }
  }
  return false;
}

[[noreturn]] void fail_at(const CaseSpec& spec, const EventAssignment& a,
                          const std::string& message) {
  throw CaseError(spec.path + ":" + std::to_string(a.line) + ": " + a.key + ": " + message);
}

simulator::ParameterStep resolve(const CaseSpec& spec, const models::Vehicle& vehicle,
                                 const std::vector<std::string>& params, const EventAssignment& a) {
  simulator::ParameterStep step;
  std::string key = a.key;
  if (key.starts_with("delta_")) {
    step.increment = true;
    key = key.substr(6);
  }
  double factor = 0.0;
  for (const auto& p : params) {
    if (match_parameter(key, p, factor)) {
      step.name = p;
      step.slot = *vehicle.parameter_index(p);
      step.value_si = a.value * factor;
      if (!step.increment) {
        try {
          vehicle.check_parameter(step.slot, step.value_si);
        } catch (const std::invalid_argument& e) {
          fail_at(spec, a, e.what());
        }
      }
      return step;
    }
  }
  std::string list;
  for (const auto& p : params) list += (list.empty() ? "" : ", ") + p;
  fail_at(spec, a,
          "not a parameter of vehicle " + vehicle.name() + " with a known unit" +
              (list.empty() ? " (it has none)" : " (parameters: " + list + ")"));
}

std::vector<simulator::CommandEvent> resolve_events(const CaseSpec& spec,
                                                    const models::Vehicle& vehicle) {
  const std::vector<std::string> params = vehicle.parameter_names();
  std::vector<simulator::CommandEvent> out;
  for (const EventSpec& ev : spec.events) {
    simulator::CommandEvent ce{ev.name, ev.t_s, {}};
    for (const EventAssignment& a : ev.assignments) {
      ce.changes.push_back(resolve(spec, vehicle, params, a));
    }
    out.push_back(std::move(ce));
  }
  return out;
}

}  // namespace

simulator::Scenario build_scenario(const CaseSpec& spec, VehicleCache* cache) {
  simulator::Scenario sc;
  sc.id = spec.id;
  sc.title = spec.title;
  sc.path = spec.path;
  sc.reference_id = spec.reference_id;
  sc.end_time_s = spec.end_time_s;
  sc.output_interval_s = spec.output_interval_s;
  sc.environment = spec.environment;
  sc.initial = spec.initial;
  sc.solver = spec.solver;
  build_vehicle(spec, sc, cache);
  sc.time_events = resolve_events(spec, *sc.vehicle);
  sc.stops = resolve_stops(spec, *sc.vehicle);
  sc.notes = spec.notes;
  return sc;
}

simulator::Scenario load_case(const std::string& id_or_path) {
  return build_scenario(parse_case(id_or_path));
}

}  // namespace gnomon::runner
