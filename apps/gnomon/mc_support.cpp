#include "apps/gnomon/mc_support.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

#include "apps/gnomon/run_support.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "montecarlo/case_batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/case_file.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/output_file.hpp"
#include "views/run_record.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

montecarlo::DispersionSpec load_batch_dispersions(const po::variables_map& vm,
                                                  const std::string& case_path) {
  return montecarlo::load_case_dispersions(
      case_path, read_overrides(vm),
      vm.count("dispersions") ? std::optional(vm["dispersions"].as<std::string>()) : std::nullopt);
}

montecarlo::ScenarioFactory scenario_factory(const po::variables_map& vm,
                                             const std::string& case_path) {
  return montecarlo::case_scenario_factory(
      case_path, read_overrides(vm),
      [&vm](simulator::Scenario built) { return with_solver_options(vm, built); });
}

void read_trajectory_runs(const std::string& text, std::uint64_t runs,
                          montecarlo::BatchSettings& settings) {
  settings.keep_trajectories = text != "none";
  settings.trajectory_runs.clear();
  if (text == "none" || text == "all") return;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    const auto k = runner::parse_number(item);
    if (!k || *k < 0 || *k != static_cast<double>(static_cast<std::uint64_t>(*k)) ||
        *k >= static_cast<double>(runs)) {
      throw std::invalid_argument("--trajectories: \"" + item +
                                  "\" is not none, all or a run number below --runs (0 to " +
                                  std::to_string(runs - 1) + ")");
    }
    settings.trajectory_runs.push_back(static_cast<std::uint64_t>(*k));
  }
  std::sort(settings.trajectory_runs.begin(), settings.trajectory_runs.end());
  settings.trajectory_runs.erase(
      std::unique(settings.trajectory_runs.begin(), settings.trajectory_runs.end()),
      settings.trajectory_runs.end());
}

std::vector<std::pair<views::ExportFormat, std::string>> read_mc_exports(
    const po::variables_map& vm, const simulator::Scenario& nominal, bool keeps_trajectories) {
  std::vector<std::pair<views::ExportFormat, std::string>> out;
  if (!vm.count("export")) return out;
  const auto& v = vm["export"].as<std::vector<std::string>>();
  if (v.size() % 2 != 0) {
    throw views::ExportError("--export takes FORMAT DIR (kml or acmi, then a folder)");
  }
  if (!keeps_trajectories) {
    throw views::ExportError("--export needs the runs' rows: --trajectories all or K,K,...");
  }
  const views::CentralBody body = central_body(nominal);
  for (std::size_t i = 0; i < v.size(); i += 2) {
    try {
      const views::ExportFormat f = views::parse_export_format(v[i]);
      views::require_format_supports_body(f, body);
      out.emplace_back(f, v[i + 1]);
    } catch (const views::ExportError& e) {
      throw views::ExportError(std::string("--export: ") + e.what());
    }
  }
  return out;
}

namespace {

// A kept trajectory (NASA output units, as in the HDF5 file) back in SI for the exporters.
views::RunRecord view_record(const simulator::Scenario& nominal,
                             const montecarlo::BatchLayout& layout,
                             const montecarlo::RunRecord& r) {
  views::RunRecord v;
  v.name = nominal.id + "_run_" + std::to_string(r.run);
  v.title = nominal.title + " (Monte Carlo run " + std::to_string(r.run) + ")";
  v.columns = runner::column_names(runner::UnitSystem::si, nominal.vehicle->extra_column_names());
  const std::size_t width = layout.output_names.size();
  for (std::size_t at = 0; at + width <= r.trajectory.size(); at += width) {
    std::vector<double> row(width);
    for (std::size_t i = 0; i < width; ++i) {
      row[i] = r.trajectory[at + i] / runner::to_output_units(i, runner::UnitSystem::nasa);
    }
    v.rows.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < layout.event_names.size(); ++i) {
    if (std::isnan(r.event_times[i])) continue;
    const std::string& field = layout.event_names[i];  // event.NAME.fired_at_s
    v.events.push_back({r.event_times[i], field.substr(6, field.size() - 6 - 11), ""});
  }
  return v;
}

}  // namespace

std::size_t write_mc_exports(
    const std::vector<std::pair<views::ExportFormat, std::string>>& exports,
    const simulator::Scenario& nominal, const montecarlo::BatchLayout& layout,
    const std::vector<montecarlo::RunRecord>& rows) {
  std::size_t written = 0;
  for (const auto& [format, dir] : exports) {
    std::filesystem::create_directories(dir);
    for (const auto& r : rows) {
      if (r.trajectory.empty()) continue;
      const views::RunRecord v = view_record(nominal, layout, r);
      runner::AtomicOutputFile file(
          (std::filesystem::path(dir) / (v.name + "." + views::format_name(format))).string());
      file.write(views::export_document(format, v));
      file.commit();
      ++written;
    }
  }
  return written;
}

std::string solver_settings(const simulator::Scenario& c) {
  const auto& o = c.solver;
  std::ostringstream ss;
  ss << solvers::method_name(o.method) << " rtol=" << montecarlo::exact_text(o.rtol)
     << " atol=" << montecarlo::exact_text(o.atol);
  if (o.fixed_step_s > 0) ss << " dt=" << montecarlo::exact_text(o.fixed_step_s);
  if (o.max_step_s > 0) ss << " max_step=" << montecarlo::exact_text(o.max_step_s);
  if (!o.arkode.table.empty()) ss << " table=" << o.arkode.table;
  ss << " linear_solver=" << (o.linear_solver == solvers::LinearSolver::dense ? "dense" : "klu")
     << " jacobian=" << (o.jacobian == solvers::JacobianKind::ad ? "ad" : "fd")
     << " end_time_s=" << montecarlo::exact_text(c.end_time_s)
     << " output_interval_s=" << montecarlo::exact_text(c.output_interval_s);
  return ss.str();
}

}  // namespace gnomon::cli
