#include "apps/gnomon/run_support.hpp"
#include "simulator/output_columns.hpp"

#include "views/track.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ostream>

#include "core/units.hpp"
#include "simulator/output_file.hpp"
#include "studies/stats_json.hpp"
#include "views/time_format.hpp"

namespace gnomon::cli {
namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) {
  g_interrupted = true;
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_sigint);
}
bool interrupted() {
  return g_interrupted.load();
}

void print_summary(std::ostream& os, const simulator::Scenario& c, const simulator::RunSummary& s,
                   std::span<const double> row) {
  // Column positions in nasa_columns(): time 0, alt 13, lon 14, lat 15, TAS 36.
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s\n"
                "  t = %.3f s  altitude %.4f ft (%.4f m)  lat %.9f deg  lon %.9f deg\n"
                "  true airspeed %.4f kt (%.4f m/s)  mach %.5f\n"
                "  %s: %ld steps, %ld rhs evaluations, %ld events, %zu rows, wall time %.3f s\n",
                c.id.c_str(), c.title.c_str(), row[0], row[13] / units::ft, row[13],
                row[15] / units::deg, row[14] / units::deg, row[36] / units::knot, row[36], row[34],
                solvers::method_name(c.solver.method).c_str(), s.result.stats.steps,
                s.result.stats.rhs_evals, s.result.num_events, s.rows, s.wall_time_s);
  os << buf;
  if (s.result.stopped) {
    std::snprintf(buf, sizeof buf, "  stopped at t = %.9f s: %s\n", s.result.t_final,
                  s.result.stop_reason.c_str());
    os << buf;
  }
}

void print_stats_json(std::ostream& os, const simulator::Scenario& c,
                      const simulator::RunSummary& s) {
  harness::JsonWriter j;
  j.begin_object();
  j.key("case");
  j.value(c.id);
  j.key("solver");
  j.value(solvers::method_name(c.solver.method));
  j.key("rtol");
  j.value(c.solver.rtol);
  j.key("atol");
  j.value(c.solver.atol);
  harness::write_integrator_stats(j, s.result.stats);
  j.key("events");
  j.value(s.result.num_events);
  j.key("wall_time_s");
  j.value(s.wall_time_s);
  j.end_object();
  os << j.str() << "\n";
}

void print_solver_warnings(std::ostream& os, const simulator::Scenario& c,
                           const simulator::RunSummary& s) {
  const auto& st = s.result.stats;
  if (st.solver_warnings == 0) return;
  os << "gnomon run: " << c.id << ": warning: " << solvers::method_name(c.solver.method)
     << " reported " << st.solver_warnings << " warning" << (st.solver_warnings == 1 ? "" : "s")
     << ", the first: " << st.first_solver_warning << "\n";
}

namespace {
std::string line(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}
}  // namespace

std::vector<std::string> trim_notes(const simulator::TrimResult& t) {
  // The iteration count is an int: it must not go through line()'s doubles.
  std::vector<std::string> out = {line("trim: pitch %.6f deg (alpha %.6f deg), ",
                                       t.pitch_rad / units::deg, t.alpha_rad / units::deg) +
                                  std::to_string(t.iterations) + " Newton iterations"};
  // The level trim's controls, by the vehicle file's parameter names (SI).
  std::string controls = "trim:";
  for (std::size_t i = 0; i < t.control_names.size() && i < t.controls.size(); ++i) {
    controls += " " + t.control_names[i] + line(" %.8g,", t.controls[i]);
  }
  out.push_back(controls + line(" thrust %.1f lbf", t.thrust_N / units::lbf));
  out.push_back(line("trim: %.4f KEAS, %.4f KTAS, mach %.5f",
                     t.equivalent_airspeed_m_s / units::knot, t.true_airspeed_m_s / units::knot,
                     t.mach));
  out.push_back(line("trim: residual u' %.2e, w' %.2e m/s2, q' %.2e rad/s2", t.residual[0],
                     t.residual[1], t.residual[2]));
  return out;
}

void write_event_log(runner::AtomicOutputFile& f, const simulator::RunSummary& s) {
  f.write("time_s,event,change\n");
  char buf[64];
  for (const auto& e : s.result.log) {
    std::snprintf(buf, sizeof buf, "%.12f", e.t);
    f.write(std::string(buf) + "," + e.name + ",\"" + e.note + "\"\n");
  }
  f.commit();
}

namespace po = boost::program_options;

void add_view_options(po::options_description& desc) {
  desc.add_options()("export", po::value<std::vector<std::string>>()->multitoken()->composing(),
                     "--export FORMAT FILE: also write the run as kml or acmi (repeatable)")(
      "flightgear", po::value<std::string>(),
      "HOST:PORT: stream FlightGear native-FDM packets over UDP, one per row")(
      "realtime", po::value<std::string>(),
      "FACTOR: pace the run at FACTOR simulated seconds per wall second")(
      "epoch", po::value<std::string>()->default_value(views::kDefaultEpoch),
      "UTC time of t = 0 for the views (YYYY-MM-DDTHH:MM:SSZ)");
}

ViewOptions read_view_options(const po::variables_map& vm) {
  ViewOptions o;
  if (vm.count("export")) {
    const auto& v = vm["export"].as<std::vector<std::string>>();
    if (v.size() % 2 != 0) {
      throw views::ExportError("--export takes FORMAT FILE (kml or acmi, then a path)");
    }
    for (std::size_t i = 0; i < v.size(); i += 2) {
      try {
        o.exports.emplace_back(views::parse_export_format(v[i]), v[i + 1]);
      } catch (const views::ExportError& e) {
        throw views::ExportError(std::string("--export: ") + e.what());
      }
    }
  }
  if (vm.count("flightgear")) {
    try {
      o.flightgear = views::parse_host_port(vm["flightgear"].as<std::string>());
    } catch (const views::ExportError& e) {
      throw views::ExportError(std::string("--flightgear: ") + e.what());
    }
  }
  if (vm.count("realtime")) {
    const std::string text = vm["realtime"].as<std::string>();
    std::size_t used = 0;
    double f = 0.0;
    try {
      f = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(f) || !(f > 0.0)) {
      throw views::ExportError("--realtime: \"" + text +
                               "\" is not a positive number of simulated seconds per second");
    }
    if (!o.flightgear) throw views::ExportError("--realtime paces --flightgear; give both");
    o.realtime_factor = f;
  }
  const std::string epoch = vm["epoch"].as<std::string>();
  const auto e = views::parse_utc_seconds(epoch);
  if (!e) throw views::ExportError("--epoch: \"" + epoch + "\" is not YYYY-MM-DDTHH:MM:SSZ");
  o.epoch_unix_s = *e;
  return o;
}

views::CentralBody central_body(const simulator::Scenario& c) {
  const environment::Planet& p = c.environment.planet;
  // KML's coordinates are WGS-84's: only an Earth drawn on that ellipsoid matches them.
  if (p.preset == "wgs84" && p.figure.shape == Shape::ellipsoid) return views::CentralBody{};
  const char* shape = p.figure.shape == Shape::flat     ? "flat"
                      : p.figure.shape == Shape::sphere ? "sphere"
                                                        : "ellipsoid";
  return views::CentralBody{p.preset + " (" + shape + ")", false};
}

RunViews::RunViews(const ViewOptions& options, const simulator::Scenario& c,
                   std::vector<std::string> si_columns, std::ostream& warn) {
  record_.name = c.id;
  record_.title = c.title;
  record_.columns = std::move(si_columns);
  record_.epoch_unix_s = options.epoch_unix_s;
  const views::CentralBody body = central_body(c);
  for (const auto& [format, path] : options.exports) {
    views::require_format_supports_body(format, body);
    files_.emplace_back(format, std::make_unique<runner::AtomicOutputFile>(path));
  }
  // Column names are checked now, not at the first row.
  if (!files_.empty()) views::TrackColumns check(record_.columns);
  if (options.flightgear) {
    stream_ = std::make_unique<views::FlightGearStream>(
        *options.flightgear, record_.columns, options.epoch_unix_s, options.realtime_factor, warn,
        c.id, interrupted);
  }
}

void RunViews::add_row(std::span<const double> row_si) {
  if (!files_.empty()) record_.rows.emplace_back(row_si.begin(), row_si.end());
  if (stream_) stream_->send_row(row_si);
}

void RunViews::finish(const simulator::RunSummary& summary) {
  if (files_.empty()) return;
  for (const auto& e : summary.result.log) record_.events.push_back({e.t, e.name, e.note});
  for (auto& [format, file] : files_) {
    file->write(views::export_document(format, record_));
    file->commit();
  }
}

}  // namespace gnomon::cli
