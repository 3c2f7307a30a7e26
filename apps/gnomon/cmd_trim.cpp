// gnomon trim CASE: the F-16 level-flight trim at the case's initial point (the compiled F-16's,
// or a vehicle file's [trim] equations = level), with the controls it implies and the
// participants' initial pitch beside it; for another vehicle-file vehicle the steady-flight
// trim its [trim] asks for (steady_trim_report.hpp).
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <variant>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "apps/gnomon/steady_trim_report.hpp"
#include "core/units.hpp"
#include "models/trim/level_flight.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"
#include "validation/reference.hpp"
#include "validation/table.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {
namespace {

void print_trim(const simulator::Scenario& c, const trim::LevelFlightTrim& t) {
  const auto& ic = c.initial;
  std::printf("%s: %s\n", c.id.c_str(), c.title.c_str());
  std::printf("  point        lat %.8f deg  lon %.8f deg  altitude %.3f ft  heading %.4f deg\n",
              ic.latitude_rad / units::deg, ic.longitude_rad / units::deg,
              ic.altitude_m / units::ft, ic.euler_rad[0] / units::deg);
  std::printf("  air data     %.4f KTAS  %.4f KEAS  mach %.6f  alpha %.6f deg\n",
              t.true_airspeed_m_s / units::knot, t.equivalent_airspeed_m_s / units::knot, t.mach,
              t.alpha_rad / units::deg);
  // The level trim's two controls by their parameter names, SI.
  std::printf("  unknowns     pitch %.6f deg  %s %.8f  %s %.8f\n", t.pitch_rad / units::deg,
              t.control_names.at(0).c_str(), t.controls.at(0), t.control_names.at(1).c_str(),
              t.controls.at(1));
  std::printf("  thrust       %.2f lbf (%.2f N)\n", t.thrust_N / units::lbf, t.thrust_N);
  std::printf("  residual     u' %.3e m/s2  w' %.3e m/s2  q' %.3e rad/s2  (%d Newton iterations)\n",
              t.residual[0], t.residual[1], t.residual[2], t.iterations);
}

// The t = 0 pitch of every participant of the reference set, against ours.
void print_participants(const std::string& reference_id, double pitch_rad) {
  std::vector<std::string> files;
  try {
    files = validation::participant_files(reference_id);
  } catch (const std::exception&) {
    std::printf("  participants (none bundled for %s)\n", reference_id.c_str());
    return;
  }
  for (const auto& f : files) {
    const validation::Table p = validation::read_csv(f);
    const auto* pitch = p.find("eulerAngle_deg_Pitch");
    const std::string name = std::filesystem::path(f).stem().string();
    if (!pitch || pitch->empty()) {
      std::printf("  %-16s (no pitch column)\n", name.c_str());
      continue;
    }
    std::printf("  %-16s t = 0 pitch %.6f deg  ours - theirs %+.6f deg\n", name.c_str(),
                pitch->front(), pitch_rad / units::deg - pitch->front());
  }
}

}  // namespace

int cmd_trim(const std::vector<std::string>& args) {
  po::options_description desc("usage: gnomon trim CASE [options]");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "reference", po::value<std::string>(),
      "participant data set for the pitch comparison (default: the case's)")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "SECTION.KEY=VALUE: a case-file value, checked as the file's own (repeatable)");
  int status = 0;
  const auto parsed = parse_case_command("trim", args, desc, status);
  if (!parsed) return status;
  const po::variables_map& vm = *parsed;
  simulator::Scenario c;
  try {
    const runner::CaseSpec spec =
        runner::parse_case(vm["case"].as<std::string>(), read_overrides(vm));
    // A vehicle file that declares the level trim (docs/trim-general.md, the F-16's) is
    // reported here; the others by their steady-flight trim.
    const auto* file = std::get_if<runner::FileVehicleSpec>(&spec.vehicle);
    if (file && file->config.trim.equations.source != "level") {
      return trim_vehicle_file_case(spec);
    }
    // A case with [trim] is trimmed while it loads; a trim failure is its error.
    c = runner::build_scenario(spec);
  } catch (const std::exception& e) {
    std::cerr << "gnomon trim: " << e.what() << "\n";
    return 2;
  }
  if (!c.vehicle->trim_declaration().level) {
    std::cerr << "gnomon trim: " << c.path << ": vehicle " << c.vehicle->name()
              << " has no trim (a vehicle file's [trim] declares one)\n";
    return 2;
  }
  trim::LevelFlightTrim t;
  try {
    // From scratch (pitch 0, the controls' initial values), so the iteration count means
    // something even when building the scenario already trimmed it.
    eom::InitialCondition ic = c.initial;
    ic.euler_rad[1] = 0.0;
    t = trim::trim_level_flight(c.environment, *c.vehicle, c.vehicle->initial_parameters(), ic);
  } catch (const trim::TrimError& e) {
    std::cerr << "gnomon trim: " << c.path << ": " << e.what() << "\n";
    return 1;
  }
  print_trim(c, t);
  try {
    print_participants(vm.count("reference") ? vm["reference"].as<std::string>() : c.reference_id,
                       t.pitch_rad);
  } catch (const std::exception& e) {
    std::cerr << "gnomon trim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace gnomon::cli
