// gnomon mc: a Monte Carlo batch of one case (docs/montecarlo.md).
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/mc_support.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "montecarlo/journal.hpp"
#ifdef GNOMON_HAVE_MPI
#include "montecarlo/mpi_batch.hpp"
#endif
#include "montecarlo/random.hpp"
#include "montecarlo/report.hpp"
#include "montecarlo/summary_files.hpp"
#include "scenario/case_file.hpp"
#include "simulator/output_file.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {
namespace {

// Case and dispersion texts go into HDF5 attributes, whose compact storage holds 64 KiB.
constexpr std::size_t kMaxAttributeText = 60000;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first line where two settings texts differ, for the --resume error.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb) {
      const std::string key = (ga ? la : lb).substr(0, (ga ? la : lb).find('='));
      return key.substr(0, 60);
    }
  }
}

// "[120/1000] 340 runs/s, ETA 3 s" rewritten in place on a terminal; nothing otherwise.
class Progress {
 public:
  Progress(std::size_t total, bool enabled)
      : total_(total), tty_(enabled && ::isatty(2)), start_(std::chrono::steady_clock::now()) {}
  void update(std::size_t done) {
    if (!tty_) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (s - last_ < 0.2 && done != total_) return;
    last_ = s;
    const double rate = s > 0 ? static_cast<double>(done) / s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r[%zu/%zu] %.0f runs/s, ETA %.0f s   ", done, total_, rate, eta);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  double last_ = -1.0;
};

#ifndef GNOMON_HAVE_MPI
// Without MPI every process is a batch of its own.
struct MpiSession {
  bool active() const { return false; }
  int rank() const { return 0; }
  int size() const { return 1; }
  int broadcast(int value) const { return value; }
  [[noreturn]] void abort(int status) const { std::exit(status); }
};
#else
using montecarlo::MpiSession;
#endif

}  // namespace

int cmd_mc(const std::vector<std::string>& args) {
  po::options_description desc("usage: gnomon mc CASE --runs N [options]");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "runs", po::value<long long>(), "number of runs; run 0 is the nominal")(
      "seed", po::value<unsigned long long>()->default_value(1), "batch seed")(
      "threads", po::value<unsigned>(), "worker threads (default: hardware threads)")(
      "dispersions", po::value<std::string>(),
      "dispersion file (default: the case's [dispersion] and [correlation])")(
      "out", po::value<std::string>(), "HDF5 file (default out/CASE_mc.h5)")(
      "trajectories", po::value<std::string>()->default_value("none"),
      "none | all | K,K,...: also keep the rows of every run, or of these runs")(
      "export", po::value<std::vector<std::string>>()->multitoken()->composing(),
      "FORMAT DIR: also write each kept run as DIR/CASE_run_K.kml or .acmi (repeatable)")(
      "resume", "continue the batch from its journal, computing only the missing runs")(
      "report", po::value<std::string>(),
      "DIR: an HTML page with percentiles, histograms, the footprint and (with --trajectories "
      "all) envelopes")(
      "report-outputs", po::value<std::string>(),
      "comma-separated output columns for --report (default altitudeMsl_ft,trueAirspeed_nmi_h,"
      "latitude_deg,longitude_deg)")("quiet,q", "no summary line");
  add_solver_options(desc);
  // Under mpirun or srun: every rank checks the input alike, rank 0 alone speaks and writes.
  const MpiSession mpi;
  const bool root = mpi.rank() == 0;
  const auto bad = [root](const std::string& m) {
    if (root) std::cerr << "gnomon mc: " << m << "\n";
    return 2;
  };
  po::variables_map vm;
  try {
    vm = parse_command(args, desc, "case");
  } catch (const po::error& e) {
    return bad(e.what());
  }
  if (vm.count("help")) {
    if (root) std::cout << desc;
    return 0;
  }
  if (!vm.count("case")) return bad("no CASE given (see gnomon list)");
  if (!vm.count("runs")) return bad("--runs N is required");
  const long long runs_arg = vm["runs"].as<long long>();
  if (runs_arg < 1 || runs_arg > 100000000) return bad("--runs must be between 1 and 1e8");
  const auto runs = static_cast<std::uint64_t>(runs_arg);
  const std::string traj = vm["trajectories"].as<std::string>();
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  if (vm.count("threads")) {
    threads = vm["threads"].as<unsigned>();
    if (threads < 1 || threads > 1024) return bad("--threads must be between 1 and 1024");
  }
  montecarlo::BatchSettings settings;
  settings.seed = vm["seed"].as<unsigned long long>();
  try {
    read_trajectory_runs(traj, runs, settings);
  } catch (const std::invalid_argument& e) {
    return bad(e.what());
  }

  std::string case_path;
  montecarlo::DispersionSpec spec;
  simulator::Scenario nominal;
  montecarlo::ScenarioFactory factory;
  std::vector<std::pair<views::ExportFormat, std::string>> exports;
  try {
    case_path = runner::resolve_case_path(vm["case"].as<std::string>());
    spec = load_batch_dispersions(vm, case_path);
    if (spec.parameters.empty()) {
      return bad(case_path +
                 ": nothing to disperse: the case has no [dispersion] and no --dispersions "
                 "FILE was given");
    }
    factory = scenario_factory(vm, case_path);
    nominal = factory({});
    // Every dispersed key must be one the case reader knows: read it once at its nominal value.
    factory(montecarlo::as_overrides(spec, montecarlo::sample(spec, 0, 0)));
    exports = read_mc_exports(vm, nominal, settings.keep_trajectories);
  } catch (const std::exception& e) {
    return bad(e.what());
  }
  const std::string case_text = read_text(case_path);
  if (case_text.size() > kMaxAttributeText) {
    return bad(case_path + ": larger than 60 kB, too large to record in the HDF5 attributes");
  }
  const std::string out =
      vm.count("out") ? vm["out"].as<std::string>() : "out/" + nominal.id + "_mc.h5";
  const std::string stem = out.ends_with(".h5") ? out.substr(0, out.size() - 3) : out;
  const std::string csv_path = stem + ".csv";
  const std::string journal_path = out + ".journal";
  const montecarlo::BatchLayout layout = montecarlo::make_layout(nominal, spec);
  std::vector<std::string> report_outputs = montecarlo::default_report_outputs();
  if (vm.count("report-outputs")) {
    report_outputs.clear();
    std::stringstream list(vm["report-outputs"].as<std::string>());
    for (std::string name; std::getline(list, name, ',');) report_outputs.push_back(name);
  }
  for (const auto& name : report_outputs) {
    if (std::find(layout.output_names.begin(), layout.output_names.end(), name) ==
        layout.output_names.end()) {
      return bad("--report-outputs: \"" + name + "\" is not an output column of " + nominal.id);
    }
  }
  const std::string solver = solver_settings(nominal);
  std::string set_text;
  for (const auto& o : read_overrides(vm)) set_text += o.parameter + "=" + o.value + " ";
  std::ostringstream settings_text;
  settings_text << "case=" << case_path << "\nset=" << set_text << "\nseed=" << settings.seed
                << "\nruns=" << runs << "\ntrajectories=" << traj << "\nsolver=" << solver
                << "\nversion=" << GNOMON_VERSION << "\ndispersions=\n"
                << spec.canonical() << "case_text=\n"
                << case_text;

#ifdef GNOMON_HAVE_MPI
  if (!root) {
    // Rank 0 says whether its journal checks passed before any rank starts.
    if (const int go = mpi.broadcast(0); go != 0) return go;
    try {
      montecarlo::run_batch_worker(mpi, spec, layout, factory, settings);
    } catch (const std::exception&) {
      mpi.abort(1);
    }
    return mpi.broadcast(0);
  }
#endif
  std::vector<bool> have(runs, false);
  std::optional<montecarlo::Journal> journal;
  std::size_t resumed = 0;
  try {
    // The summary CSV's target checks (and creates) the output folder before any run.
    runner::AtomicOutputFile probe(csv_path);
    if (vm.count("resume")) {
      const montecarlo::JournalContents old = montecarlo::read_journal(journal_path);
      if (old.settings != settings_text.str()) {
        return mpi.broadcast(bad("--resume: " + journal_path + " was made with other settings (" +
                                 first_difference(old.settings, settings_text.str()) +
                                 " differs)"));
      }
      for (const auto& r : old.runs) {
        if (r.run < runs && !have[r.run]) {
          have[r.run] = true;
          ++resumed;
        }
      }
      journal.emplace(montecarlo::Journal::append_to(journal_path, old.valid_bytes));
    } else {
      journal.emplace(montecarlo::Journal::create(journal_path, settings_text.str()));
    }
  } catch (const std::exception& e) {
    return mpi.broadcast(bad(e.what()));
  }
  mpi.broadcast(0);
  std::vector<std::uint64_t> todo;
  for (std::uint64_t k = 0; k < runs; ++k) {
    if (!have[k]) todo.push_back(k);
  }
  Progress progress(todo.size(), !vm.count("quiet"));
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  try {
    const auto consume = [&](std::vector<montecarlo::RunRecord>&& batch) {
      journal->append(batch);
      done += batch.size();
      progress.update(done);
    };
#ifdef GNOMON_HAVE_MPI
    if (mpi.active()) {
      montecarlo::run_batch_root(mpi, spec, layout, factory, settings, todo, threads, consume);
    } else {
      montecarlo::run_batch(spec, layout, factory, settings, todo, threads, consume);
    }
#else
    montecarlo::run_batch(spec, layout, factory, settings, todo, threads, consume);
#endif
  } catch (const std::exception& e) {
    std::cerr << "gnomon mc: " << e.what() << "; the runs so far are kept in " << journal_path
              << " (rerun with --resume)\n";
    mpi.abort(1);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  journal.reset();

  // The result files are built from the journal alone, so a resumed batch gives the same.
  std::size_t failed = 0, exported = 0;
  try {
    montecarlo::JournalContents all = montecarlo::read_journal(journal_path);
    std::vector<montecarlo::RunRecord> rows(runs);
    std::vector<bool> seen(runs, false);
    for (auto& r : all.runs) {
      if (r.run < runs && !seen[r.run]) {
        seen[r.run] = true;
        rows[r.run] = std::move(r);
      }
    }
    for (std::uint64_t k = 0; k < runs; ++k) {
      if (!seen[k])
        throw std::runtime_error(journal_path + ": run " + std::to_string(k) + " is missing");
      failed += montecarlo::ok(rows[k]) ? 0 : 1;
    }
    montecarlo::write_hdf5(out, layout, rows,
                           {{"case_id", nominal.id},
                            {"case_path", case_path},
                            {"case_text", case_text},
                            {"set", set_text},
                            {"dispersion_spec", spec.canonical()},
                            {"dispersion_source", spec.source},
                            {"gnomon_version", GNOMON_VERSION},
                            {"solver_settings", solver},
                            {"seed", std::to_string(settings.seed)},
                            {"trajectories", traj}},
                           settings.keep_trajectories);
    montecarlo::write_summary_csv(csv_path, layout, rows);
    exported = write_mc_exports(exports, nominal, layout, rows);
    if (vm.count("report")) {
      const std::string note =
          montecarlo::write_report(vm["report"].as<std::string>(), nominal.id + ": Monte Carlo",
                                   layout, rows, report_outputs);
      if (!note.empty()) std::cerr << "gnomon mc: --report: " << note << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "gnomon mc: " << e.what() << "\n";
    return mpi.broadcast(1);
  }
  if (!vm.count("quiet")) {
    std::printf(
        "%s: %llu runs (%zu computed, %zu from the journal), %zu failed; %.3f s, %.0f runs/s on %u "
        "threads",
        nominal.id.c_str(), static_cast<unsigned long long>(runs), todo.size(), resumed, failed,
        wall, wall > 0 ? static_cast<double>(todo.size()) / wall : 0.0, threads);
    if (mpi.active()) std::printf(" and %d more MPI ranks", mpi.size() - 1);
    std::printf("\n  wrote %s and %s\n", out.c_str(), csv_path.c_str());
    if (exported) std::printf("  wrote %zu run exports\n", exported);
  }
  return mpi.broadcast(failed ? 1 : 0);
}

}  // namespace gnomon::cli
