// The parse phase: a case file becomes a CaseSpec.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "scenario/case_file.hpp"
#include "scenario/case_schema.hpp"
#include "scenario/case_spec.hpp"

#include "core/figure.hpp"
#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"
#include "core/wgs84.hpp"
#include "scenario/environment_reader.hpp"
#include "scenario/planet_section.hpp"
#include "scenario/vehicle_builders.hpp"

#ifndef GNOMON_SOURCE_DIR
#error "GNOMON_SOURCE_DIR must be defined by the build"
#endif

namespace gnomon::runner {
namespace fs = std::filesystem;

std::string data_dir() {
  if (const char* d = std::getenv("GNOMON_DATA_DIR"); d && *d) return d;
  return GNOMON_SOURCE_DIR;
}

std::string resolve_case_path(const std::string& id_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(id_or_path, ec)) return id_or_path;
  const bool looks_like_path =
      id_or_path.find('/') != std::string::npos || id_or_path.ends_with(".case");
  if (!looks_like_path) {
    // Check cases first, then the examples (cases beyond NASA's, with no participants).
    for (const char* sub : {"cases", "cases/examples"}) {
      const fs::path bundled = fs::path(data_dir()) / sub / (id_or_path + ".case");
      if (fs::is_regular_file(bundled, ec)) return bundled.string();
    }
    throw CaseError(id_or_path +
                    ": no bundled case of that name and no such file (see `gnomon list`)");
  }
  throw CaseError(id_or_path + ": no such case file");
}

namespace {

std::vector<std::pair<std::string, std::string>> cases_in(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".case") continue;
    std::string title;
    try {
      title = CaseFile::load(entry.path().string()).text("case", "title").value_or("");
    } catch (const CaseError& e) {
      title = std::string("(unreadable: ") + e.what() + ")";
    }
    out.emplace_back(entry.path().stem().string(), title);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> bundled_cases() {
  return cases_in(fs::path(data_dir()) / "cases");
}

std::vector<std::pair<std::string, std::string>> example_cases() {
  return cases_in(fs::path(data_dir()) / "cases" / "examples");
}

namespace {

eom::InitialCondition read_initial(const CaseFile& cf) {
  eom::InitialCondition ic;
  ic.latitude_rad = cf.required_quantity("initial", "latitude", Dimension::angle);
  ic.longitude_rad = cf.required_quantity("initial", "longitude", Dimension::angle);
  ic.altitude_m = cf.required_quantity("initial", "altitude", Dimension::length);
  if (std::abs(ic.latitude_rad) > units::pi / 2) {
    throw CaseError(cf.path() + ": [initial]: latitude must be within +-90 deg");
  }
  if (auto v = cf.quantity_list("initial", "velocity_ned", Dimension::speed, 3)) {
    ic.velocity_ned_m_s = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }
  if (auto e = cf.quantity_list("initial", "euler", Dimension::angle, 3)) {
    ic.euler_rad = Eigen::Vector3d((*e)[0], (*e)[1], (*e)[2]);
  }
  if (auto w = cf.quantity_list("initial", "body_rate", Dimension::angular_rate, 3)) {
    ic.body_rate_rad_s = Eigen::Vector3d((*w)[0], (*w)[1], (*w)[2]);
  }
  const std::string frame = cf.text("initial", "body_rate_frame").value_or("eci");
  if (frame == "eci") {
    ic.body_rate_frame = eom::InitialCondition::RateFrame::eci;
  } else if (frame == "ecef") {
    ic.body_rate_frame = eom::InitialCondition::RateFrame::ecef;
  } else if (frame == "ned") {
    ic.body_rate_frame = eom::InitialCondition::RateFrame::ned;
  } else if (frame == "wander_azimuth") {
    ic.body_rate_frame = eom::InitialCondition::RateFrame::wander_azimuth;
  } else {
    for (const auto* e : cf.all("initial", "body_rate_frame")) {
      cf.fail(*e, "\"" + frame + "\" is not one of eci, ecef, ned, wander_azimuth");
    }
  }
  return ic;
}

// Default tolerances: tight enough that the integration error is far below the participants'
// spread (the dropped sphere needs rtol about 1e-12 to hold its altitude to 1e-4 ft). The
// absolute tolerance only matters for components near zero (quaternion parts, rates, small
// velocities); at 1e-12 there BDF chases round-off through the F-16 autopilot's saturations
// (330k steps on case 16 against 4.6k at 1e-10, with the same trajectory to 1e-6 of the spread).
constexpr double kDefaultRtol = 1e-12;
constexpr double kDefaultAtol = 1e-10;

void read_solver(const CaseFile& cf, solvers::IntegratorOptions& o) {
  o.rtol = kDefaultRtol;
  o.atol = kDefaultAtol;
  if (auto m = cf.text("solver", "method")) {
    try {
      o.method = solvers::parse_method(*m);
    } catch (const std::exception&) {
      for (const auto* e : cf.all("solver", "method")) cf.fail(*e, "unknown method \"" + *m + "\"");
    }
  }
  if (auto r = cf.number("solver", "rtol")) o.rtol = *r;
  if (auto a = cf.number("solver", "atol")) o.atol = *a;
  if (auto h = cf.quantity("solver", "max_step", Dimension::time)) o.max_step_s = *h;
  if (o.rtol <= 0 || o.atol <= 0) {
    throw CaseError(cf.path() + ": [solver]: rtol and atol must be positive");
  }
}

// The changes of every [event NAME]; which parameter each key sets is resolved against the
// vehicle when the scenario is built.
std::vector<EventSpec> read_events(const CaseFile& cf) {
  std::vector<EventSpec> out;
  for (const auto& name : cf.section_names("event")) {
    EventSpec ev;
    ev.name = name;
    ev.t_s = cf.required_quantity("event", "time", Dimension::time, name);
    for (const CaseEntry* e : cf.entries_in("event", name)) {
      if (e->used) continue;
      auto x = parse_number(e->value);
      if (!x) cf.fail(*e, "\"" + e->value + "\" is not a finite number");
      e->used = true;
      ev.assignments.push_back(EventAssignment{e->key, *x, e->line});
    }
    if (ev.assignments.empty()) {
      throw CaseError(cf.path() + ": [event " + name + "]: changes nothing");
    }
    out.push_back(std::move(ev));
  }
  return out;
}

}  // namespace

CaseSpec parse_case(const std::string& id_or_path, const std::vector<Override>& overrides) {
  CaseSpec c;
  c.path = resolve_case_path(id_or_path);
  CaseFile cf = CaseFile::load(c.path);
  for (const Override& o : overrides) {
    if (is_dml_parameter(o.parameter)) {
      const auto x = parse_number(o.value);
      if (!x) {
        throw CaseError(c.path + ": " + o.parameter + " = " + o.value + ": \"" + o.value +
                        "\" is not a finite number");
      }
      c.dml_settings.push_back(DmlSetting{o.parameter, *x});
      continue;
    }
    cf.set(o.parameter, o.value, o.parameter + " = " + o.value);
  }
  // The schema first, so a misspelt key or value gets its message before any reader trips over
  // what is missing; check_all_used() below stays as the guard for a key a reader forgot.
  refuse_removed_vehicle_type(cf);
  check_case_schema(cf);
  c.id = fs::path(c.path).stem().string();
  c.title = cf.required_text("case", "title");
  cf.text("case", "description");
  c.reference_id = cf.text("case", "reference").value_or(c.id);
  c.end_time_s = cf.required_quantity("case", "end_time", Dimension::time);
  if (!(c.end_time_s > 0.0)) throw CaseError(c.path + ": [case]: end_time must be positive");
  if (auto dt = cf.quantity("case", "output_interval", Dimension::time)) c.output_interval_s = *dt;
  if (!(c.output_interval_s > 0.0)) {
    throw CaseError(c.path + ": [case]: output_interval must be positive");
  }
  c.environment = read_environment(cf);
  c.environment.planet = read_planet(cf, c.notes);
  c.initial = read_initial(cf);
  // The flat figure is the tangent plane at the initial point.
  c.environment.planet.figure.origin_latitude_rad = c.initial.latitude_rad;
  c.environment.planet.figure.origin_longitude_rad = c.initial.longitude_rad;
  // The position state is measured from the initial point (models/eom/rigid_body.hpp); at
  // t = 0 ECI coincides with the planet-fixed frame.
  c.environment.position_origin_eci_m =
      fixed_from_position(c.environment.planet.figure, c.initial.latitude_rad,
                          c.initial.longitude_rad, c.initial.altitude_m);
  read_solver(cf, c.solver);
  c.vehicle = read_vehicle(cf, c.id, c.initial);
  c.events = read_events(cf);
  c.stops = read_stop(cf);
  cf.check_all_used();
  return c;
}

}  // namespace gnomon::runner
