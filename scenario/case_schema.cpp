#include "scenario/case_schema.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace gnomon::runner {
namespace {

using D = Dimension;
using K = ValueKind;
using Values = std::span<const std::string_view>;

// Allowed values. Each list is the one its reader accepts; case_schema_test.cpp parses a case
// with every value, so a list that names a value the reader refuses fails there.
constexpr std::string_view kTrueFalse[] = {"true", "false"};
constexpr std::string_view kMethods[] = {
    "cvode-bdf", "cvode-adams", "arkode-erk", "arkode-esdirk", "ida", "radau5", "erk-compensated"};
constexpr std::string_view kRateFrames[] = {"eci", "ecef", "ned", "wander_azimuth"};
constexpr std::string_view kAtmospheres[] = {"us1976", "exponential", "table", "none"};
constexpr std::string_view kTurbulenceModels[] = {"dryden", "none"};
constexpr std::string_view kIntensities[] = {"light", "moderate", "severe"};
constexpr std::string_view kPresets[] = {"wgs84", "moon", "mars"};
constexpr std::string_view kShapes[] = {"ellipsoid", "sphere", "flat"};
constexpr std::string_view kGravity[] = {"uniform", "point_mass", "j2", "zonal", "harmonics"};
constexpr std::string_view kVehicleTypes[] = {"file"};

// Conditions.
constexpr std::string_view kFile[] = {"file"};
constexpr std::string_view kTrimFree[] = {"airspeed", "flight_path_angle"};
constexpr std::string_view kUs1976[] = {"us1976"};
constexpr std::string_view kExponential[] = {"exponential"};
constexpr std::string_view kTable[] = {"table"};
constexpr std::string_view kExponentialOrTable[] = {"exponential", "table"};

constexpr Applies type_is(Values v) {
  return Applies{"vehicle", "type", v};
}
constexpr Applies atmosphere_is(Values v) {
  return Applies{"environment", "atmosphere", v};
}

constexpr SectionSchema kSections[] = {
    {.name = "case", .required = true, .description = "What the case is and how long it runs."},
    {.name = "initial",
     .required = true,
     .description = "The state at t = 0 over the rotating planet."},
    {.name = "vehicle",
     .required = true,
     .description = "The vehicle: its type and the DAVE-ML models it is made of."},
    {.name = "trim",
     .applies = type_is(kFile),
     .description = "Present (even empty): trim before running, at the initial point; [initial] "
                    "pitch is the first guess. Straight flight at a flight-path angle or a "
                    "steady coordinated turn, moving the controls the vehicle file's [trim] "
                    "declares, or its level trim (the F-16: straight, wings-level, "
                    "unaccelerated flight; docs/trim-general.md)."},
    {.name = "solver", .description = "The integrator and its tolerances."},
    {.name = "environment", .description = "The atmosphere and the mean wind."},
    {.name = "turbulence",
     .description = "MIL-F-8785C Dryden turbulence on top of the mean wind (docs/atmosphere.md)."},
    {.name = "planet",
     .description = "The figure, rotation and gravity the vehicle flies over (docs/planets.md); "
                    "absent: WGS-84 with J2."},
    {.name = "stop", .description = "Conditions that end the run before end_time."},
    {.name = "dispersion",
     .description = "Read by gnomon mc only (docs/montecarlo.md); a single run ignores it.",
     .other_keys = "`PARAMETER = normal SIGMA`, `uniform LOW HIGH` or `truncnormal SIGMA LOW "
                   "HIGH`, PARAMETER a scalar key named SECTION.KEY with its unit suffix "
                   "(initial.altitude_ft)."},
    {.name = "correlation",
     .description = "Read by gnomon mc only (docs/montecarlo.md); a single run ignores it.",
     .other_keys = "`PARAMETER_A PARAMETER_B = RHO`: the correlation of two dispersed "
                   "parameters."},
    {.name = "event",
     .named = true,
     .description = "One per event, each with its own NAME: at time, set or step vehicle "
                    "parameters (command steps).",
     .other_keys = "`PARAMETER[_UNIT] = VALUE` sets a vehicle parameter at the event time; "
                   "`delta_PARAMETER[_UNIT] = VALUE` adds to it. Units: ft, m, kt, ft_s, m_s, "
                   "deg, rad, s, deg_s, rad_s, kg. Which parameters exist depends on the vehicle; "
                   "they are resolved when the scenario is built, and an unknown one is refused "
                   "there with the vehicle's list (for example altitude_command_ft on the "
                   "F-16)."},
};

constexpr KeySchema kKeys[] = {
    // [case]
    {.section = "case",
     .key = "title",
     .kind = K::text,
     .default_value = kRequired,
     .description = "One line naming the case; gnomon list shows it."},
    {.section = "case",
     .key = "description",
     .kind = K::text,
     .default_value = "none",
     .description = "Free text for the reader of the file; the run ignores it."},
    {.section = "case",
     .key = "reference",
     .kind = K::text,
     .default_value = "the file's name without .case",
     .description = "The check case whose NASA participants gnomon validate compares with."},
    {.section = "case",
     .key = "end_time",
     .dimension = D::time,
     .default_value = kRequired,
     .description = "Simulated time at which the run ends (> 0)."},
    {.section = "case",
     .key = "output_interval",
     .dimension = D::time,
     .default_value = "0.1 s",
     .description = "Time between output rows (> 0); it does not change the integration."},

    // [initial]
    {.section = "initial",
     .key = "latitude",
     .dimension = D::angle,
     .default_value = kRequired,
     .description = "Geodetic latitude, within +-90 deg."},
    {.section = "initial",
     .key = "longitude",
     .dimension = D::angle,
     .default_value = kRequired,
     .description = "Longitude, east positive."},
    {.section = "initial",
     .key = "altitude",
     .dimension = D::length,
     .default_value = kRequired,
     .description = "Height above the planet's reference figure (ellipsoid, sphere or plane)."},
    {.section = "initial",
     .key = "velocity_ned",
     .dimension = D::speed,
     .kind = K::numbers,
     .count = 3,
     .default_value = "0 0 0",
     .description = "Velocity relative to the planet's surface: north, east, down."},
    {.section = "initial",
     .key = "euler",
     .dimension = D::angle,
     .kind = K::numbers,
     .count = 3,
     .default_value = "0 0 0",
     .description = "Attitude to local NED: yaw (heading), pitch, roll."},
    {.section = "initial",
     .key = "body_rate",
     .dimension = D::angular_rate,
     .kind = K::numbers,
     .count = 3,
     .default_value = "0 0 0",
     .description = "Body rates p, q, r relative to body_rate_frame."},
    {.section = "initial",
     .key = "body_rate_frame",
     .kind = K::choice,
     .default_value = "eci",
     .allowed = kRateFrames,
     .description = "The frame body_rate is relative to; wander_azimuth is local level without "
                    "its turn about the vertical (a body at rest flies straight and level)."},

    // [vehicle]
    {.section = "vehicle",
     .key = "type",
     .kind = K::choice,
     .default_value = "file",
     .allowed = kVehicleTypes,
     .description = "file: a vehicle file (docs/vehicle-file.md; the sphere, cannonball, brick, "
                    "two-stage rocket and F-16 are bundled as vehicles/*.vehicle). The compiled "
                    "F-16, type = f16, was removed: fly file = vehicles/f16.vehicle."},
    {.section = "vehicle",
     .key = "file",
     .kind = K::path,
     .default_value = kRequired,
     .applies = type_is(kFile),
     .description = "The vehicle file (vehicles/NAME.vehicle: beside the case or bundled). The "
                    "[vehicle] keys beside it override the file's: name, MODEL_model = FILE|none, "
                    "MODEL_override = VARIABLE VALUE (repeatable), PARAMETER[_UNIT] = VALUE "
                    "(docs/vehicle-file.md)."},
    // [trim]
    {.section = "trim",
     .key = "flight_path_angle",
     .dimension = D::angle,
     .default_value = "from [initial] velocity_ned",
     .applies = type_is(kFile),
     .description = "The climb angle to trim for (+ up); a starting value when freed."},
    {.section = "trim",
     .key = "airspeed",
     .dimension = D::speed,
     .default_value = "|[initial] velocity_ned|",
     .applies = type_is(kFile),
     .description = "The true airspeed to trim for; a starting value when freed."},
    {.section = "trim",
     .key = "turn_rate",
     .dimension = D::angular_rate,
     .default_value = "0 (straight)",
     .applies = type_is(kFile),
     .description = "A steady coordinated turn at this rate about the local vertical (+ right)."},
    {.section = "trim",
     .key = "hold",
     .kind = K::text,
     .default_value = "none",
     .applies = type_is(kFile),
     .repeatable = true,
     .format = "PARAMETER",
     .description = "A control of the vehicle's [trim] kept at its initial value (a fixed-stick "
                    "trim)."},
    {.section = "trim",
     .key = "free",
     .kind = K::choice,
     .default_value = "the vehicle's [trim] free",
     .allowed = kTrimFree,
     .applies = type_is(kFile),
     .repeatable = true,
     .description = "A flight-condition quantity the trim solves for, beside the vehicle's."},
    {.section = "trim",
     .key = "tolerance",
     .default_value = "1e-10",
     .unit = "SI",
     .description = "Newton trim converges when max |residual| (m/s2, rad/s2) is below this."},
    {.section = "trim",
     .key = "max_iterations",
     .kind = K::integer,
     .default_value = "50",
     .description = "Newton iterations before the trim gives up."},

    // [solver]
    {.section = "solver",
     .key = "method",
     .kind = K::choice,
     .default_value = "cvode-bdf",
     .allowed = kMethods,
     .description = "The integrator (solvers/README.md); --solver overrides it."},
    {.section = "solver",
     .key = "rtol",
     .default_value = "1e-12",
     .description = "Relative tolerance (> 0)."},
    {.section = "solver",
     .key = "atol",
     .default_value = "1e-10",
     .description = "Absolute tolerance (> 0), on every state in SI."},
    {.section = "solver",
     .key = "max_step",
     .dimension = D::time,
     .default_value = "0 (no limit)",
     .description = "Largest step the integrator may take."},

    // [environment]
    {.section = "environment",
     .key = "atmosphere",
     .kind = K::choice,
     .default_value = "us1976",
     .allowed = kAtmospheres,
     .description = "US Standard Atmosphere 1976, an exponential one, a CSV table, or vacuum."},
    {.section = "environment",
     .key = "temperature_offset_K",
     .default_value = "0",
     .applies = atmosphere_is(kUs1976),
     .unit = "K",
     .description = "Hot or cold day: added to the temperature, pressure unchanged."},
    {.section = "environment",
     .key = "density_sl_kg_m3",
     .default_value = kRequired,
     .applies = atmosphere_is(kExponential),
     .unit = "kg/m3",
     .description = "Density at zero altitude (> 0)."},
    {.section = "environment",
     .key = "scale_height",
     .dimension = D::length,
     .default_value = kRequired,
     .applies = atmosphere_is(kExponential),
     .description = "Density falls by e over this height (> 0)."},
    {.section = "environment",
     .key = "temperature_K",
     .default_value = kRequired,
     .applies = atmosphere_is(kExponential),
     .unit = "K",
     .description = "The isothermal atmosphere's temperature (> 0)."},
    {.section = "environment",
     .key = "gas_constant_J_kg_K",
     .default_value = "287.0531",
     .applies = atmosphere_is(kExponential),
     .unit = "J/(kg K)",
     .description = "Specific gas constant, for pressure and the speed of sound (> 0)."},
    {.section = "environment",
     .key = "gamma",
     .default_value = "1.4",
     .applies = atmosphere_is(kExponentialOrTable),
     .description = "Ratio of specific heats, for the speed of sound (> 1)."},
    {.section = "environment",
     .key = "atmosphere_table",
     .kind = K::path,
     .default_value = kRequired,
     .applies = atmosphere_is(kTable),
     .description = "CSV of altitude, temperature, pressure, density (and optionally speed of "
                    "sound), units in the header names; relative to the case file."},
    {.section = "environment",
     .key = "wind_ned",
     .dimension = D::speed,
     .kind = K::numbers,
     .count = 3,
     .default_value = "0 0 0",
     .description = "Steady wind (the air's velocity over the ground): north, east, down."},
    {.section = "environment",
     .key = "wind_shear_ned",
     .dimension = D::inverse_time,
     .kind = K::numbers,
     .count = 3,
     .default_value = "0 0 0",
     .description = "Wind change per metre of altitude, (m/s)/m: W(h) = wind_ned + shear h."},
    {.section = "environment",
     .key = "wind_table",
     .kind = K::path,
     .default_value = "none",
     .description = "CSV mean-wind profile over altitude (linear, held beyond its ends); not "
                    "with wind_ned or wind_shear_ned."},
    {.section = "environment",
     .key = "wind_table_scale",
     .default_value = "1",
     .description = "Multiplies every wind of wind_table (how a Monte Carlo batch disperses "
                    "the profile's strength: environment.wind_table_scale = normal 0.1); needs "
                    "wind_table, finite."},

    // [turbulence]
    {.section = "turbulence",
     .key = "model",
     .kind = K::choice,
     .default_value = kRequired,
     .allowed = kTurbulenceModels,
     .description = "dryden, or none to keep the section but switch it off."},
    {.section = "turbulence",
     .key = "intensity",
     .kind = K::choice,
     .default_value = "none",
     .allowed = kIntensities,
     .description = "MIL-F-8785C exceedance 1e-2, 1e-3, 1e-5 aloft and 15, 30, 45 kt at 20 ft; "
                    "this or sigma."},
    {.section = "turbulence",
     .key = "sigma",
     .dimension = D::speed,
     .default_value = "none",
     .description = "One RMS intensity at every altitude, instead of intensity (> 0)."},
    {.section = "turbulence",
     .key = "wind_speed_20ft",
     .dimension = D::speed,
     .default_value = "the intensity's (15, 30, 45 kt)",
     .description = "With intensity: the wind at 20 ft that sets the low-altitude sigma (>= 0)."},
    {.section = "turbulence",
     .key = "scale_length",
     .dimension = D::length,
     .default_value = "MIL-F-8785C's, by altitude",
     .description = "One scale length L_u = L_v = L_w at every altitude (> 0)."},
    {.section = "turbulence",
     .key = "sample_interval",
     .dimension = D::time,
     .default_value = "0.02 s",
     .description = "The white noise is held over this interval, each sample a time event (> 0)."},
    {.section = "turbulence",
     .key = "seed",
     .kind = K::integer,
     .default_value = "0",
     .description = "Noise seed, 0 to 2^64 - 1; one seed gives the same run to the bit."},

    // [planet]
    {.section = "planet",
     .key = "preset",
     .kind = K::choice,
     .default_value = "wgs84",
     .allowed = kPresets,
     .description = "The planet the other keys start from (WGS-84 Earth, IAU Moon, IAU Mars)."},
    {.section = "planet",
     .key = "shape",
     .kind = K::choice,
     .default_value = "the preset's",
     .allowed = kShapes,
     .description = "The reference figure altitude is measured from; flat is the tangent plane "
                    "at the initial point."},
    {.section = "planet",
     .key = "equatorial_radius",
     .dimension = D::length,
     .default_value = "the preset's",
     .description = "Ellipsoid or flat: semi-major axis (> 0)."},
    {.section = "planet",
     .key = "flattening",
     .default_value = "the preset's",
     .description = "Ellipsoid or flat: flattening f in [0, 1)."},
    {.section = "planet",
     .key = "radius",
     .dimension = D::length,
     .default_value = "the preset's (its equatorial radius)",
     .description = "shape = sphere only: the sphere's radius (> 0)."},
    {.section = "planet",
     .key = "rotation_rate",
     .dimension = D::angular_rate,
     .default_value = "the preset's (0 when flat)",
     .description = "Rotation about the polar axis; flat takes only 0."},
    {.section = "planet",
     .key = "gravity",
     .kind = K::choice,
     .default_value = "j2 (uniform when flat)",
     .allowed = kGravity,
     .description = "The gravity model; flat takes only uniform."},
    {.section = "planet",
     .key = "gm",
     .dimension = D::gravitational_parameter,
     .default_value = "the preset's",
     .description = "Gravitational parameter (> 0); not with gravity = uniform."},
    {.section = "planet",
     .key = "j2",
     .default_value = "the preset's",
     .description = "gravity = j2 only: the second zonal harmonic."},
    {.section = "planet",
     .key = "uniform_gravity",
     .dimension = D::acceleration,
     .default_value = "9.80665 m/s2",
     .description = "gravity = uniform only: g along local down (>= 0)."},
    {.section = "planet",
     .key = "zonal",
     .kind = K::numbers,
     .count = 0,
     .default_value = "none (needed with gravity = zonal)",
     .description = "gravity = zonal only: the zonal coefficients J2 J3 ..., unnormalised."},
    {.section = "planet",
     .key = "harmonics_file",
     .kind = K::path,
     .default_value = "none (needed with gravity = harmonics)",
     .description = "gravity = harmonics only: an ICGEM .gfc file of the field."},
    {.section = "planet",
     .key = "harmonics_degree",
     .kind = K::integer,
     .default_value = "none (needed with gravity = harmonics)",
     .description = "gravity = harmonics only: the degree and order kept, 0 to 5000 and at "
                    "most the file's."},
    {.section = "planet",
     .key = "ground_altitude",
     .dimension = D::length,
     .default_value = "0",
     .description = "Where [stop] ground_impact ends the run."},

    // [stop]
    {.section = "stop",
     .key = "when",
     .kind = K::text,
     .default_value = "none",
     .repeatable = true,
     .format = "COLUMN below|above VALUE",
     .description = "Stops when an output column (NASA or SI name, value in its unit) crosses "
                    "VALUE."},
    {.section = "stop",
     .key = "ground_impact",
     .kind = K::choice,
     .default_value = "false",
     .allowed = kTrueFalse,
     .description = "Stops when the altitude reaches [planet] ground_altitude."},

    // [event NAME]
    {.section = "event",
     .key = "time",
     .dimension = D::time,
     .default_value = kRequired,
     .description = "When the event fires."},
};

std::string join(Values v, std::string_view separator) {
  std::string out;
  for (const auto& s : v) {
    if (!out.empty()) out += separator;
    out += s;
  }
  return out;
}

// Whether `written` is key k: the key itself, or for a quantity its base and one of its units.
bool has_unit_of(const KeySchema& k, std::string_view written) {
  if (k.dimension == D::none) return written == k.key;
  if (written.size() <= k.key.size() + 1 || !written.starts_with(k.key) ||
      written[k.key.size()] != '_') {
    return false;
  }
  const std::string_view suffix = written.substr(k.key.size() + 1);
  for (const auto& u : unit_suffixes(k.dimension)) {
    if (suffix == u.suffix) return true;
  }
  return false;
}

// Every way the key may be written (altitude_ft, altitude_m, ...).
std::vector<std::string> written_forms(const KeySchema& k) {
  if (k.dimension == D::none) return {std::string(k.key)};
  std::vector<std::string> out;
  for (const auto& u : unit_suffixes(k.dimension)) {
    out.push_back(std::string(k.key) + "_" + u.suffix);
  }
  return out;
}

std::string or_list(const std::vector<std::string>& forms) {
  std::string out;
  for (std::size_t i = 0; i < forms.size(); ++i) {
    if (i > 0) out += i + 1 == forms.size() ? " or " : ", ";
    out += forms[i];
  }
  return out;
}

// The section's key a misspelling most likely meant, if one is close (two edits, and fewer than
// a third of the key's letters).
std::string closest_key(std::string_view section, std::string_view written) {
  std::string best;
  std::size_t best_distance = 3;
  for (const KeySchema& k : case_keys()) {
    if (k.section != section) continue;
    for (const std::string& form : written_forms(k)) {
      const std::size_t d = edit_distance(written, form);
      if (d < best_distance && 3 * d < written.size()) {
        best = form;
        best_distance = d;
      }
    }
  }
  return best;
}

// The quantity `written` is an attempt at (its base without a unit, or with a unit of another
// dimension), the longest base first.
const KeySchema* quantity_of(std::string_view section, std::string_view written) {
  const KeySchema* best = nullptr;
  for (const KeySchema& k : case_keys()) {
    if (k.section != section || k.dimension == D::none) continue;
    const bool bare = written == k.key;
    const bool other_unit = written.size() > k.key.size() + 1 && written.starts_with(k.key) &&
                            written[k.key.size()] == '_';
    if ((bare || other_unit) && (!best || k.key.size() > best->key.size())) best = &k;
  }
  return best;
}

std::string section_header(const CaseEntry& e) {
  return "[" + e.section + (e.section_name.empty() ? "" : " " + e.section_name) + "]";
}

[[noreturn]] void refuse_unknown(const CaseFile& cf, const CaseEntry& e) {
  if (const KeySchema* q = quantity_of(e.section, e.key)) {
    const std::string forms = or_list(written_forms(*q));
    if (e.key == q->key) cf.fail(e, "needs a unit: " + forms);
    cf.fail(e, "\"" + e.key.substr(q->key.size() + 1) + "\" is not a unit of " +
                   std::string(q->key) + " (" + forms + ")");
  }
  const std::string near = closest_key(e.section, e.key);
  if (!near.empty()) {
    cf.fail(e, "unknown key in " + section_header(e) + "; did you mean " + near + "?");
  }
  cf.fail(e, "unknown key in " + section_header(e) + " (gnomon help case-file lists the keys)");
}

// The value the condition's key has in this case: as written, else its default; nullopt when
// it is required and missing (its reader reports that).
std::optional<std::string> condition_value(const CaseFile& cf, const Applies& a) {
  for (const CaseEntry& e : cf.entries()) {
    if (e.section == a.section && e.section_name.empty() && e.key == a.key) return e.value;
  }
  const KeySchema* k = find_key(a.section, a.key);
  if (!k || k->default_value == kRequired) return std::nullopt;
  return std::string(k->default_value);
}

// Empty when the key or section applies to this case, else why not.
std::string not_applicable(const CaseFile& cf, const Applies& a) {
  if (a.key.empty()) return {};
  const auto value = condition_value(cf, a);
  if (!value || std::find(a.values.begin(), a.values.end(), *value) != a.values.end()) return {};
  // A condition on a value that is itself wrong (type = glider) is that key's error.
  const KeySchema* owner = find_key(a.section, a.key);
  if (owner &&
      std::find(owner->allowed.begin(), owner->allowed.end(), *value) == owner->allowed.end()) {
    return {};
  }
  return "only with " + std::string(a.key) + " = " + join(a.values, " or ") + " (this case has " +
         *value + ")";
}

void check_numbers(const CaseFile& cf, const CaseEntry& e, const KeySchema& k) {
  std::istringstream in(e.value);
  std::size_t n = 0;
  for (std::string token; in >> token; ++n) {
    if (!parse_number(token)) cf.fail(e, "\"" + token + "\" is not a finite number");
  }
  const auto want = static_cast<std::size_t>(k.count);
  if (want > 0 && n != want) {
    cf.fail(e, "expected " + std::to_string(want) + (want == 1 ? " number" : " numbers") +
                   ", got " + std::to_string(n));
  }
}

void check_value(const CaseFile& cf, const CaseEntry& e, const KeySchema& k) {
  switch (k.kind) {
    case K::number:
      if (!parse_number(e.value)) cf.fail(e, "\"" + e.value + "\" is not a finite number");
      return;
    case K::numbers:
      check_numbers(cf, e, k);
      return;
    case K::integer: {
      const auto x = parse_number(e.value);
      if (!x || *x != std::floor(*x)) cf.fail(e, "\"" + e.value + "\" is not a whole number");
      return;
    }
    case K::choice:
      if (std::find(k.allowed.begin(), k.allowed.end(), e.value) == k.allowed.end()) {
        cf.fail(e, "\"" + e.value + "\" is not one of " + join(k.allowed, ", "));
      }
      return;
    case K::text:
    case K::path:
      return;
  }
}

// A section an override added has no header line: the override is named instead.
[[noreturn]] void fail_section(const CaseFile& cf, const CaseSection& s, const std::string& why) {
  if (s.line == 0) {
    for (const CaseEntry* e : cf.entries_in(s.section, s.name)) {
      cf.fail(*e, "[" + s.section + (s.name.empty() ? "" : " " + s.name) + "]: " + why);
    }
  }
  cf.fail(s, why);
}

void check_section(const CaseFile& cf, const CaseSection& s) {
  const SectionSchema* schema = find_section(s.section);
  if (!schema) {
    std::vector<std::string> names;
    for (const auto& known : case_sections()) {
      names.push_back(known.named ? std::string(known.name) + " NAME" : std::string(known.name));
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "[" : ", [") + n + "]";
    fail_section(cf, s, "unknown section (known: " + list + ")");
  }
  if (schema->named && s.name.empty()) {
    fail_section(cf, s, "needs a name: [" + s.section + " NAME]");
  }
  if (!schema->named && !s.name.empty()) {
    fail_section(cf, s, "[" + s.section + "] takes no name");
  }
  if (const std::string why = not_applicable(cf, schema->applies); !why.empty()) {
    fail_section(cf, s, why);
  }
}

bool vehicle_from_file(const CaseFile& cf) {
  return condition_value(cf, type_is(kFile)).value_or("") == "file";
}

void check_entry(const CaseFile& cf, const SectionSchema& section, const CaseEntry& e) {
  // The keys beside [vehicle] file depend on the vehicle file; its reader checks them.
  if (e.section == "vehicle" && e.key != "type" && e.key != "file" && vehicle_from_file(cf)) {
    return;
  }
  const KeySchema* k = find_key(e.section, e.key);
  if (!k) {
    if (!section.other_keys.empty() && !quantity_of(e.section, e.key)) return;
    refuse_unknown(cf, e);
  }
  if (const std::string why = not_applicable(cf, k->applies); !why.empty()) cf.fail(e, why);
  check_value(cf, e, *k);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::span<const SectionSchema> case_sections() {
  return kSections;
}
std::span<const KeySchema> case_keys() {
  return kKeys;
}

const SectionSchema* find_section(std::string_view section) {
  for (const auto& s : kSections) {
    if (s.name == section) return &s;
  }
  return nullptr;
}

const KeySchema* find_key(std::string_view section, std::string_view written_key) {
  for (const auto& k : kKeys) {
    if (k.section == section && has_unit_of(k, written_key)) return &k;
  }
  return nullptr;
}

std::string key_pattern(const KeySchema& k) {
  if (k.dimension == D::none) return std::string(k.key);
  return std::string(k.key) + "_UNIT";
}

std::string unit_list(const KeySchema& k) {
  if (k.dimension == D::none) return k.unit.empty() ? "-" : std::string(k.unit);
  std::string out;
  for (const auto& u : unit_suffixes(k.dimension)) {
    out += (out.empty() ? "" : ", ") + std::string(u.suffix);
  }
  return out;
}

void check_case_schema(const CaseFile& cf) {
  // Section by section is file order: a section appears once, and overrides come last.
  for (const CaseSection& s : cf.sections()) {
    check_section(cf, s);
    const SectionSchema& schema = *find_section(s.section);
    for (const CaseEntry* e : cf.entries_in(s.section, s.name)) check_entry(cf, schema, *e);
  }
}

}  // namespace gnomon::runner
