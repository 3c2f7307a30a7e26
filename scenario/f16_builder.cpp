// [vehicle] type = f16: the F-16 of NASA cases 11-16.
//
//   aero_model, prop_model, inertia_model   DAVE-ML files (bundled names or paths)
//   control_model                  F16_control.dml (cases 11-13) or F16_gnc.dml (15, 16)
//   cg_percent_mac = 25            F16_inertia's vrsPositionOfCM (default 25, as [F16-RM])
//   stability_augmentation = off   on | off  (sasOn)
//   autopilot = off                on | off  (apOn)
//   circle = pole                  pole | equator: F16_gnc's circlePoleSW
//   altitude_command_ft            altCmd (default: the initial altitude)
//   keas_command_kt                keasCmd (default: the trim equivalent airspeed)
//   base_course_command_deg        baseChiCmd (F16_control only; default 0)
//   lateral_offset_ft = 0          subtracted from the lateral deviation (F16_control only)
//   lateral_deviation = none       none | cross_track: integrate the cross-track distance from
//                                  the initial course line (a state)
//   cross_track_feedback = on      on | off: feed it to the autopilot (latOffset = y - offset);
//                                  an event may switch it on (cross_track_feedback = 1)
//   controller_rates = ecef        ned | ecef | eci: the body rates the control law sees
//   aero_rates = ecef              ned | ecef | eci: the body rates F16_aero's damping sees
//   lqr_reference = trim           trim | design: the LQR works about this simulator's trim or
//                                  about the model file's design point (trimmedAlpha, ...)
//   throttle_trim, long_stick_trim fractions, when the case does not trim
//
// [trim] (section present = trim before running): straight, wings-level, unaccelerated flight at
// the initial point; the pitch in [initial] euler_deg is only the first guess.
//   tolerance = 1e-10              max |residual| in SI
//   max_iterations = 50

#include "core/units.hpp"
#include "models/trim/level_flight.hpp"
#include "models/vehicles/f16.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/vehicle_builders.hpp"

namespace gnomon::runner {
namespace {

bool on_off(const CaseFile& cf, const char* key, bool fallback) {
  const auto v = cf.text("vehicle", key);
  if (!v) return fallback;
  if (*v == "on") return true;
  if (*v == "off") return false;
  for (const CaseEntry* e : cf.all("vehicle", key)) cf.fail(*e, "\"" + *v + "\" is not on or off");
  return fallback;
}

template <class E>
E choice(const CaseFile& cf, const char* key, E fallback,
         std::initializer_list<std::pair<const char*, E>> options) {
  const auto v = cf.text("vehicle", key);
  if (!v) return fallback;
  std::string list;
  for (const auto& [name, value] : options) {
    if (*v == name) return value;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  for (const CaseEntry* e : cf.all("vehicle", key)) {
    cf.fail(*e, "\"" + *v + "\" is not one of " + list);
  }
  return fallback;
}

trim::TrimOptions read_trim(const CaseFile& cf) {
  trim::TrimOptions o;
  if (auto t = cf.number("trim", "tolerance")) o.tolerance = *t;
  if (auto n = cf.number("trim", "max_iterations")) o.max_iterations = static_cast<int>(*n);
  if (!(o.tolerance > 0.0) || o.max_iterations < 1) {
    throw CaseError(cf.path() + ": [trim]: tolerance and max_iterations must be positive");
  }
  return o;
}

}  // namespace

simulator::TrimResult trim_f16(const CaseSpec& spec, const models::F16& f16,
                               std::span<const double> parameters, const trim::TrimOptions& options,
                               const models::Perturbations& perturbations) {
  try {
    return trim::trim_level_flight(spec.environment, f16, parameters, spec.initial, options,
                                   perturbations);
  } catch (const trim::TrimError& e) {
    throw CaseError(spec.path + ": [trim]: " + e.what());
  }
}

F16Spec read_f16(const CaseFile& cf, const eom::InitialCondition& initial) {
  models::F16Config cfg;
  cfg.aero_path = resolve_model_path(cf, cf.required_text("vehicle", "aero_model"));
  cfg.prop_path = resolve_model_path(cf, cf.required_text("vehicle", "prop_model"));
  cfg.inertia_path = resolve_model_path(cf, cf.required_text("vehicle", "inertia_model"));
  cfg.control_path = resolve_model_path(cf, cf.required_text("vehicle", "control_model"));
  if (auto p = cf.number("vehicle", "cg_percent_mac")) cfg.cg_percent_mac = *p;
  cfg.sas_on = on_off(cf, "stability_augmentation", false);
  cfg.autopilot_on = on_off(cf, "autopilot", false);
  cfg.circle_pole = choice(cf, "circle", true, {{"pole", true}, {"equator", false}});
  cfg.altitude_command_m =
      cf.quantity("vehicle", "altitude_command", Dimension::length).value_or(initial.altitude_m);
  cfg.keas_command_m_s = cf.quantity("vehicle", "keas_command", Dimension::speed).value_or(0.0);
  cfg.base_course_command_rad =
      cf.quantity("vehicle", "base_course_command", Dimension::angle).value_or(0.0);
  cfg.lateral_offset_m = cf.quantity("vehicle", "lateral_offset", Dimension::length).value_or(0.0);
  cfg.cross_track_state =
      choice(cf, "lateral_deviation", false, {{"none", false}, {"cross_track", true}});
  cfg.cross_track_feedback = on_off(cf, "cross_track_feedback", true);
  if (cf.text("vehicle", "cross_track_feedback") && !cfg.cross_track_state) {
    throw CaseError(cf.path() + ": [vehicle]: cross_track_feedback needs " +
                    "lateral_deviation = cross_track");
  }
  cfg.controller_rates = choice(cf, "controller_rates", models::BodyRateFrame::ecef,
                                {{"ned", models::BodyRateFrame::ned},
                                 {"ecef", models::BodyRateFrame::ecef},
                                 {"eci", models::BodyRateFrame::eci}});
  cfg.aero_rates = choice(cf, "aero_rates", models::BodyRateFrame::ecef,
                          {{"ned", models::BodyRateFrame::ned},
                           {"ecef", models::BodyRateFrame::ecef},
                           {"eci", models::BodyRateFrame::eci}});
  cfg.lqr_reference =
      choice(cf, "lqr_reference", models::LqrReference::trim,
             {{"trim", models::LqrReference::trim}, {"design", models::LqrReference::design}});
  cfg.throttle_trim = cf.number("vehicle", "throttle_trim");
  cfg.long_stick_trim = cf.number("vehicle", "long_stick_trim");
  F16Spec spec;
  spec.trims_given = cfg.throttle_trim || cfg.long_stick_trim;
  spec.circle_given = cf.text("vehicle", "circle").has_value();
  spec.navigator_keys_given = cf.text("vehicle", "base_course_command_deg") ||
                              cf.text("vehicle", "lateral_offset_ft") || cfg.cross_track_state;
  if (cf.has_section("trim")) spec.trim = read_trim(cf);
  spec.config = cfg;
  return spec;
}

void build_f16(const CaseSpec& spec, const F16Spec& v, simulator::Scenario& sc,
               VehicleCache* cache) {
  const std::string& path = spec.path;
  std::shared_ptr<const models::F16> f16;
  try {
    f16 = cache ? cache->get<models::F16>(v.config) : std::make_shared<const models::F16>(v.config);
  } catch (const std::runtime_error& e) {
    // dml::LoadError is a runtime_error and already names the file and line.
    throw CaseError(path + ": [vehicle]: " + e.what());
  }
  if (!f16->has_navigator() && v.circle_given) {
    throw CaseError(path + ": [vehicle]: circle applies to F16_gnc only");
  }
  if (f16->has_navigator() && v.navigator_keys_given) {
    throw CaseError(path + ": [vehicle]: " + v.config.control_path +
                    " navigates by itself; base_course_command, lateral_offset and "
                    "lateral_deviation apply to F16_control only");
  }
  std::vector<double> parameters = f16->initial_parameters();
  sc.dml_perturbations = dml_perturbations(spec, *f16);
  if (v.trim) {
    if (v.trims_given) {
      throw CaseError(path + ": [vehicle]: throttle_trim/long_stick_trim and [trim] " +
                      "contradict each other");
    }
    const simulator::TrimResult t = trim_f16(spec, *f16, parameters, *v.trim, sc.dml_perturbations);
    sc.initial.euler_rad[1] = t.pitch_rad;
    f16->apply_trim(parameters, t.long_stick, t.throttle, t.equivalent_airspeed_m_s, t.alpha_rad,
                    t.pitch_rad);
    sc.trim = t;
  } else if (!(v.config.keas_command_m_s > 0.0) && v.config.autopilot_on) {
    throw CaseError(path + ": [vehicle]: the autopilot needs keas_command_kt when the " +
                    "case does not trim");
  }
  sc.vehicle_parameters = std::move(parameters);
  sc.vehicle = std::move(f16);
}

}  // namespace gnomon::runner
