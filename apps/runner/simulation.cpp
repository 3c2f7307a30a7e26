#include "apps/runner/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "apps/runner/environment_reader.hpp"
#include "apps/runner/planet_section.hpp"
#include "apps/runner/vehicle_builders.hpp"
#include "core/geodesy.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"
#include "core/wgs84.hpp"
#include "events/piecewise_noise.hpp"
#include "solvers/registry.hpp"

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

std::vector<CaseTimeEvent> read_events(const CaseFile& cf, const models::Vehicle& vehicle) {
  std::vector<CaseTimeEvent> out;
  const auto params = vehicle.parameter_names();
  for (const auto& name : cf.section_names("event")) {
    CaseTimeEvent ev;
    ev.name = name;
    ev.t_s = cf.required_quantity("event", "time", Dimension::time, name);
    for (const CaseEntry* e : cf.entries_in("event", name)) {
      if (e->used) continue;
      std::string key = e->key;
      ParameterChange ch;
      if (key.starts_with("delta_")) {
        ch.increment = true;
        key = key.substr(6);
      }
      double factor = 0.0;
      bool found = false;
      for (const auto& p : params) {
        if (match_parameter(key, p, factor)) {
          ch.parameter = p;
          found = true;
          break;
        }
      }
      if (!found) {
        std::string list;
        for (const auto& p : params) list += (list.empty() ? "" : ", ") + p;
        cf.fail(*e, "not a parameter of vehicle " + vehicle.name() + " with a known unit" +
                        (list.empty() ? " (it has none)" : " (parameters: " + list + ")"));
      }
      auto x = parse_number(e->value);
      if (!x) cf.fail(*e, "\"" + e->value + "\" is not a finite number");
      e->used = true;
      ch.value_si = *x * factor;
      ev.changes.push_back(ch);
    }
    if (ev.changes.empty()) {
      throw CaseError(cf.path() + ": [event " + name + "]: changes nothing");
    }
    out.push_back(std::move(ev));
  }
  return out;
}

}  // namespace

Case load_case(const std::string& id_or_path) {
  Case c;
  c.path = resolve_case_path(id_or_path);
  const CaseFile cf = CaseFile::load(c.path);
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
  read_solver(cf, c.solver);
  c.vehicle = build_vehicle(cf, c);
  c.time_events = read_events(cf, *c.vehicle);
  c.stops = read_stop(cf, *c.vehicle, c.environment.planet);
  cf.check_all_used();
  return c;
}

solvers::OdeSystem make_system(const eom::Environment& env,
                               std::shared_ptr<const models::Vehicle> vehicle) {
  solvers::OdeSystem sys;
  const std::size_t turbulence_states =
      env.turbulence.active() ? environment::kTurbulenceStates : 0;
  const std::size_t n = eom::kRigidBodyStates + vehicle->num_vehicle_states() + turbulence_states;
  const std::size_t held_noise = n - turbulence_states + environment::kGustNoise;
  sys.size = n;
  sys.quaternion_offset = static_cast<int>(eom::kQuaternion);
  sys.rhs = [env, vehicle](double t, std::span<const double> y, std::span<double> ydot) {
    eom::Snapshot<double> s;
    eom::derivatives(env, *vehicle, t, y, ydot, s);
    return 0;
  };
  // Columns in slices of at most kMaxDerivatives (one slice for every bundled vehicle).
  sys.jacobian = [env, vehicle, n](double t, std::span<const double> y, Eigen::MatrixXd& jac) {
    const auto size = static_cast<Eigen::Index>(n);
    jac.resize(size, size);
    std::vector<AD> ya(n), yd(n);
    eom::Snapshot<AD> s;
    for (Eigen::Index first = 0; first < size; first += kMaxDerivatives) {
      const Eigen::Index width = std::min<Eigen::Index>(kMaxDerivatives, size - first);
      for (Eigen::Index i = 0; i < size; ++i) {
        const auto k = static_cast<std::size_t>(i);
        ya[k] = i >= first && i < first + width
                    ? AD(y[k], static_cast<int>(width), static_cast<int>(i - first))  // <= 32
                    : ad_constant(y[k], width);
      }
      eom::derivatives<AD>(env, *vehicle, t, ya, yd, s);
      for (Eigen::Index i = 0; i < size; ++i) {
        const auto& d = yd[static_cast<std::size_t>(i)].derivatives();
        if (d.size() == 0) {
          jac.block(i, first, 1, width).setZero();
        } else {
          jac.block(i, first, 1, width) = d.transpose();
        }
      }
    }
    return 0;
  };
  // Structure: r' = v (and, for a CM moving through the body, - C'(w x d): attitude, rates and
  // the vehicle's states); q' depends on q and omega; the held turbulence noise is constant
  // between samples; everything else may depend on everything.
  const bool cm_moves = vehicle->cm_moves_in_body();
  for (std::size_t row = 0; row < n; ++row) {
    for (std::size_t col = 0; col < n; ++col) {
      bool nz = true;
      if (row < eom::kVelocity) {
        nz = (col >= eom::kVelocity && col < eom::kVelocity + 3) ||
             (cm_moves && col >= eom::kQuaternion);
      } else if (row >= eom::kQuaternion && row < eom::kOmega) {
        nz = col >= eom::kQuaternion && col < eom::kRigidBodyStates;
      } else if (turbulence_states != 0 && row >= held_noise) {
        nz = false;
      }
      if (nz || row == col) sys.sparsity.emplace_back(static_cast<int>(row), static_cast<int>(col));
    }
  }
  return sys;
}

std::size_t num_output_columns(const models::Vehicle& vehicle) {
  return nasa_columns().size() + vehicle.extra_column_names().size();
}

void output_row(const eom::Environment& env, const models::Vehicle& vehicle, double t,
                std::span<const double> y, std::span<double> row_si) {
  std::vector<double> ydot(y.size());
  eom::Snapshot<double> s;
  eom::derivatives(env, vehicle, t, y, std::span<double>(ydot), s);
  fill_nasa_columns(t, s, row_si);
  vehicle.extra_columns(s.condition, row_si.subspan(nasa_columns().size()));
}

namespace {

// The vehicle's own events through the event layer: state events by root finding, and the
// events they schedule as exact time events. Each handler holds a copy of this (a loop pointer
// and the shared event list), so a handler can make the handler of the event it schedules
// without any object owning itself.
struct VehicleEventHandlers {
  events::RunLoop* loop;
  std::shared_ptr<const std::vector<models::VehicleEvent>> all;
  std::size_t nv;

  events::EventHandler make(std::size_t i) const {
    return [self = *this, i](events::EventContext& ctx) {
      const auto& ev = (*self.all)[i];
      ctx.note = ev.apply(ctx.t, ctx.y.subspan(eom::kRigidBodyStates, self.nv));
      if (ev.then.empty()) return;
      for (std::size_t j = 0; j < self.all->size(); ++j) {
        if ((*self.all)[j].name == ev.then) {
          self.loop->schedule_time_event(
              events::TimeEvent{ev.then, ctx.t + ev.then_delay_s, self.make(j)});
          return;
        }
      }
      throw std::logic_error("vehicle event " + ev.name + " schedules unknown event " + ev.then);
    };
  }
};

void add_vehicle_events(events::RunLoop& loop, const std::shared_ptr<models::Vehicle>& vehicle) {
  const VehicleEventHandlers handlers{
      &loop, std::make_shared<const std::vector<models::VehicleEvent>>(vehicle->vehicle_events()),
      vehicle->num_vehicle_states()};
  const std::size_t nv = handlers.nv;
  for (std::size_t i = 0; i < handlers.all->size(); ++i) {
    const auto& ev = (*handlers.all)[i];
    if (!ev.g) continue;
    events::StateEvent se;
    se.name = ev.name;
    se.direction = ev.direction;
    se.once = true;
    se.g = [g = ev.g, nv](double t, std::span<const double> y) {
      return g(t, y.subspan(eom::kRigidBodyStates, nv));
    };
    se.apply = handlers.make(i);
    loop.add_state_event(std::move(se));
  }
}

// Each stop condition is a state event on its output column, found by root finding like every
// other; its handler ends the run. A condition that already holds at t = 0 stops the run there.
void add_stop_events(events::RunLoop& loop, const Case& c) {
  if (c.stops.empty()) return;
  // One row buffer for all conditions; the run loop evaluates them one after another.
  struct Work {
    std::vector<double> row;
    std::vector<double> ydot;
  };
  auto work = std::make_shared<Work>();
  work->row.resize(num_output_columns(*c.vehicle));
  const eom::Environment env = c.environment;
  const std::shared_ptr<const models::Vehicle> vehicle = c.vehicle;
  for (const StopCondition& stop : c.stops) {
    events::StateEvent se;
    se.name = "stop";
    se.direction = stop.direction;
    se.once = true;
    se.fire_if_past_at_start = true;
    se.g = [work, env, vehicle, stop](double t, std::span<const double> y) {
      work->ydot.resize(y.size());
      eom::Snapshot<double> s;
      eom::derivatives(env, *vehicle, t, y, std::span<double>(work->ydot), s);
      fill_nasa_columns(t, s, work->row);
      vehicle->extra_columns(s.condition,
                             std::span<double>(work->row).subspan(nasa_columns().size()));
      return work->row[stop.column] - stop.threshold_si;
    };
    se.apply = [reason = stop.reason](events::EventContext& ctx) {
      ctx.note = reason;
      ctx.stop = true;
    };
    loop.add_state_event(std::move(se));
  }
}

}  // namespace

RunSummary run_case(Case& c, const RowSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> y0 = eom::initial_state(c.initial, *c.vehicle, c.environment.planet);
  const environment::Turbulence& turbulence = c.environment.turbulence;
  const std::size_t turbulence_offset = y0.size();
  if (turbulence.active()) {
    const auto x0 = environment::dryden_initial_states(turbulence);
    y0.insert(y0.end(), x0.begin(), x0.end());
  }
  // The method's default step limit (Radau IIA: 0.1 s, for its low-order dense output) is the
  // registry's, and does not depend on the rows kept.
  const solvers::IntegratorOptions options = solvers::with_output_policy(c.solver);
  events::RunLoop loop(options, make_system(c.environment, c.vehicle));
  for (const auto& ev : c.time_events) {
    events::TimeEvent te;
    te.name = ev.name;
    te.t = ev.t_s;
    auto vehicle = c.vehicle;
    auto changes = ev.changes;
    te.apply = [vehicle, changes](events::EventContext& ctx) {
      for (const auto& ch : changes) {
        const double before = vehicle->parameter(ch.parameter);
        const double after = ch.increment ? before + ch.value_si : ch.value_si;
        vehicle->set_parameter(ch.parameter, after);
        if (!ctx.note.empty()) ctx.note += "; ";
        ctx.note +=
            ch.parameter + " " + std::to_string(before) + " -> " + std::to_string(after) + " (SI)";
      }
    };
    loop.add_time_event(std::move(te));
  }
  add_vehicle_events(loop, c.vehicle);
  add_stop_events(loop, c);
  if (turbulence.active()) {
    events::PiecewiseNoise noise;
    noise.name = "turbulence_sample";
    noise.interval_s = turbulence.sample_interval_s;
    noise.offset = turbulence_offset + environment::kGustNoise;
    noise.count = 3;
    noise.sample = [turbulence](std::uint64_t k, std::span<double> out) {
      environment::dryden_noise_sample(turbulence, k, out);
    };
    events::add_piecewise_noise(loop, std::move(noise));
  }
  events::RunOptions ro;
  ro.t0 = 0.0;
  ro.t_end = c.end_time_s;
  ro.output_interval = c.output_interval_s;
  std::vector<double> row(num_output_columns(*c.vehicle));
  RunSummary summary;
  summary.result = loop.run(ro, y0, [&](double t, std::span<const double> y, bool is_event) {
    if (is_event) return;
    output_row(c.environment, *c.vehicle, t, y, row);
    sink(row);
    ++summary.rows;
  });
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace gnomon::runner
