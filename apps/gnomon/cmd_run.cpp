#include <boost/program_options.hpp>
#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/mc_support.hpp"
#include "apps/gnomon/run_support.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "montecarlo/random.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/output_file.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

namespace {

std::optional<runner::UnitSystem> read_units(const po::variables_map& vm) {
  const std::string u = vm["units"].as<std::string>();
  if (u == "nasa") return runner::UnitSystem::nasa;
  if (u == "si") return runner::UnitSystem::si;
  std::cerr << "gnomon run: --units: \"" << u << "\" is not nasa or si\n";
  return std::nullopt;
}

// The scenario exactly as `gnomon mc` builds run K: same sample, same override path. note
// gets the run's sampled values.
simulator::Scenario mc_run_scenario(const po::variables_map& vm, std::string& note) {
  const std::string case_path = runner::resolve_case_path(vm["case"].as<std::string>());
  const montecarlo::DispersionSpec spec = load_batch_dispersions(vm, case_path);
  const auto k = vm["mc-run"].as<unsigned long long>();
  const auto seed = vm.count("mc-seed") ? vm["mc-seed"].as<unsigned long long>() : 1ULL;
  const auto values = montecarlo::sample(spec, montecarlo::run_seed(seed, k), k);
  simulator::Scenario c = scenario_factory(vm, case_path)(
      k == 0 ? std::vector<runner::Override>{} : montecarlo::as_overrides(spec, values));
  note = "mc: run " + std::to_string(k) + " of seed " + std::to_string(seed) + ":";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    note += " " + spec.parameters[i].parameter + " = " + montecarlo::exact_text(values[i]);
  }
  return c;
}

simulator::Scenario load_run_scenario(const po::variables_map& vm, std::string& mc_note) {
  if (vm.count("mc-run")) return mc_run_scenario(vm, mc_note);
  if (vm.count("mc-seed") || vm.count("dispersions")) {
    throw std::invalid_argument("--mc-seed and --dispersions need --mc-run K");
  }
  return with_solver_options(vm, load_case_with_overrides(vm, vm["case"].as<std::string>()));
}

// The files a run writes, all opened before any work so that an unwritable place is found
// before the run.
struct RunOutputs {
  std::string path;
  std::optional<runner::AtomicOutputFile> out, event_log;
  std::optional<RunViews> views;
};

// The run itself: every row to the CSV (in the chosen units) and to the views. Returns the
// exit status; summary and last_row_si are filled for a run that succeeds.
int fly(const simulator::Scenario& c, runner::UnitSystem units, RunOutputs& files,
        simulator::RunSummary& summary, std::vector<double>& last) {
  std::string text;
  runner::append_csv_header(text, runner::column_names(units, c.vehicle->extra_column_names()));
  std::vector<double> converted;
  std::size_t summary_rows = 0;
  const std::string& path = files.path;
  // Every row goes to the CSV and to the views (exports, live stream).
  const simulator::RowSink csv_sink = [&](std::span<const double> row) {
    converted.resize(row.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      converted[i] = row[i] * runner::to_output_units(i, units);
    }
    last.assign(row.begin(), row.end());
    ++summary_rows;
    runner::append_csv_row(text, converted);
    if (text.size() > (1 << 16)) {
      files.out->write(text);
      text.clear();
    }
  };
  try {
    summary = simulator::run(c, [&](std::span<const double> row) {
      if (interrupted()) throw Interrupted();
      csv_sink(row);
      files.views->add_row(row);
    });
    files.out->write(text);
    if (files.event_log) write_event_log(*files.event_log, summary);
    files.views->finish(summary);
    files.out->commit();
  } catch (const Interrupted& e) {
    std::cerr << "gnomon run: " << c.id << ": " << e.what() << "; " << path
              << " was not written (any previous file is untouched)\n";
    return 130;
  } catch (const std::exception& e) {
    if (summary_rows == 0) {
      // Nothing was computed: an impossible request, not a run that got part of the way.
      std::cerr << "gnomon run: " << c.id << ": " << e.what() << "; " << path << " not written\n";
      return 1;
    }
    try {
      files.out->write(text);
    } catch (const std::exception&) {
    }
    const std::string partial = path + ".partial";
    files.out->keep_as(partial);
    std::cerr << "gnomon run: " << c.id << ": " << e.what() << "; " << summary_rows
              << " rows so far kept in " << partial << ", " << path << " not replaced\n";
    return 1;
  }
  return 0;
}

void print_run_report(const po::variables_map& vm, const simulator::Scenario& c,
                      const simulator::RunSummary& summary, std::span<const double> last,
                      const std::string& path, const std::string& mc_note) {
  print_solver_warnings(std::cerr, c, summary);
  if (!vm.count("quiet")) {
    print_summary(std::cout, c, summary, last);
    std::cout << "  wrote " << path << "\n";
    if (c.trim) {
      for (const auto& n : trim_notes(*c.trim)) std::cout << "  " << n << "\n";
    }
    for (const auto& n : c.notes) std::cout << "  " << n << "\n";
    if (!mc_note.empty()) std::cout << "  " << mc_note << "\n";
  }
  if (vm.count("stats")) print_stats_json(std::cout, c, summary);
}

}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  po::options_description desc("usage: gnomon run CASE [options]");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "output,o", po::value<std::string>(), "CSV to write (default out/CASE.csv)")(
      "units", po::value<std::string>()->default_value("nasa"), "nasa | si")(
      "stats", "print solver statistics as JSON")("events", po::value<std::string>(),
                                                  "write the event log to this file")("quiet,q",
                                                                                      "no summary");
  desc.add_options()("mc-run", po::value<unsigned long long>(),
                     "run K of a Monte Carlo batch alone (see gnomon mc)")(
      "mc-seed", po::value<unsigned long long>(), "that batch's --seed (default 1)")(
      "dispersions", po::value<std::string>(), "that batch's --dispersions FILE");
  add_solver_options(desc);
  add_view_options(desc);
  int status = 0;
  const auto parsed = parse_case_command("run", args, desc, status);
  if (!parsed) return status;
  const po::variables_map& vm = *parsed;
  const auto units = read_units(vm);
  if (!units) return 2;
  simulator::Scenario c;
  ViewOptions view_options;
  std::string mc_note;
  try {
    view_options = read_view_options(vm);
    c = load_run_scenario(vm, mc_note);
  } catch (const std::exception& e) {
    std::cerr << "gnomon run: " << e.what() << "\n";
    return 2;
  }
  RunOutputs files;
  files.path = vm.count("output") ? vm["output"].as<std::string>() : "out/" + c.id + ".csv";
  // Ctrl-C from here on unwinds through the files' destructors, which remove their temporaries.
  install_interrupt_handler();
  try {
    files.out.emplace(files.path);
    if (vm.count("events")) files.event_log.emplace(vm["events"].as<std::string>());
    files.views.emplace(
        view_options, c,
        runner::column_names(runner::UnitSystem::si, c.vehicle->extra_column_names()), std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "gnomon run: " << e.what() << "\n";
    return 2;
  }
  simulator::RunSummary summary;
  std::vector<double> last;
  if (const int flown = fly(c, *units, files, summary, last); flown != 0) return flown;
  print_run_report(vm, c, summary, last, files.path, mc_note);
  return 0;
}

int cmd_list(const std::vector<std::string>& args) {
  if (!args.empty()) {
    std::cerr << "gnomon list: takes no arguments\n";
    return 2;
  }
  const auto print = [](const auto& cases) {
    for (const auto& [id, title] : cases) {
      std::cout << id << std::string(id.size() < 16 ? 16 - id.size() : 1, ' ') << title << "\n";
    }
  };
  print(runner::bundled_cases());
  std::cout << "\nexamples (no participant data):\n";
  print(runner::example_cases());
  return 0;
}

}  // namespace gnomon::cli
