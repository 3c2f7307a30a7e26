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
#include <optional>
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

// The batch's options, checked before anything is read.
struct BatchOptions {
  std::uint64_t runs = 0;
  std::string traj;
  unsigned threads = 1;
  montecarlo::BatchSettings settings;
};

// What is wrong with the options, or nothing.
std::optional<std::string> read_batch_options(const po::variables_map& vm, BatchOptions& o) {
  if (!vm.count("case")) return "no CASE given (see gnomon list)";
  if (!vm.count("runs")) return "--runs N is required";
  const long long runs_arg = vm["runs"].as<long long>();
  if (runs_arg < 1 || runs_arg > 100000000) return "--runs must be between 1 and 1e8";
  o.runs = static_cast<std::uint64_t>(runs_arg);
  o.traj = vm["trajectories"].as<std::string>();
  o.threads = std::max(1u, std::thread::hardware_concurrency());
  if (vm.count("threads")) {
    o.threads = vm["threads"].as<unsigned>();
    if (o.threads < 1 || o.threads > 1024) return "--threads must be between 1 and 1024";
  }
  o.settings.seed = vm["seed"].as<unsigned long long>();
  try {
    read_trajectory_runs(o.traj, o.runs, o.settings);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return std::nullopt;
}

// The case, its dispersions and the nominal run, read and checked before any run.
struct BatchInput {
  std::string case_path;
  montecarlo::DispersionSpec spec;
  simulator::Scenario nominal;
  montecarlo::ScenarioFactory factory;
  std::vector<std::pair<views::ExportFormat, std::string>> exports;  // --export FORMAT DIR
};

// Throws std::exception with the one-line error.
BatchInput load_batch_input(const po::variables_map& vm, bool keeps_trajectories) {
  BatchInput in;
  in.case_path = runner::resolve_case_path(vm["case"].as<std::string>());
  in.spec = load_batch_dispersions(vm, in.case_path);
  if (in.spec.parameters.empty()) {
    throw std::invalid_argument(in.case_path +
                                ": nothing to disperse: the case has no [dispersion] and no "
                                "--dispersions FILE was given");
  }
  in.factory = scenario_factory(vm, in.case_path);
  in.nominal = in.factory({});
  // Every dispersed key must be one the case reader knows: read it once at its nominal value.
  in.factory(montecarlo::as_overrides(in.spec, montecarlo::sample(in.spec, 0, 0)));
  in.exports = read_mc_exports(vm, in.nominal, keeps_trajectories);
  return in;
}

// --report-outputs (default montecarlo::default_report_outputs()); throws naming a column the
// batch does not have.
std::vector<std::string> read_report_outputs(const po::variables_map& vm,
                                             const montecarlo::BatchLayout& layout,
                                             const std::string& case_id) {
  std::vector<std::string> report_outputs = montecarlo::default_report_outputs();
  if (vm.count("report-outputs")) {
    report_outputs.clear();
    std::stringstream list(vm["report-outputs"].as<std::string>());
    for (std::string name; std::getline(list, name, ',');) report_outputs.push_back(name);
  }
  for (const auto& name : report_outputs) {
    if (std::find(layout.output_names.begin(), layout.output_names.end(), name) ==
        layout.output_names.end()) {
      throw std::invalid_argument("--report-outputs: \"" + name + "\" is not an output column of " +
                                  case_id);
    }
  }
  return report_outputs;
}

// The journal the runs go to: a new one, or with --resume the old one (made with the same
// settings) and the runs it has already.
struct JournalStart {
  std::optional<montecarlo::Journal> journal;
  std::vector<bool> have;
  std::size_t resumed = 0;
};

// Fills j; throws std::exception with the one-line error.
void open_journal(const po::variables_map& vm, const std::string& journal_path,
                  const std::string& settings_text, std::uint64_t runs, JournalStart& j) {
  j.have.assign(runs, false);
  if (vm.count("resume")) {
    const montecarlo::JournalContents old = montecarlo::read_journal(journal_path);
    if (old.settings != settings_text) {
      throw std::invalid_argument("--resume: " + journal_path + " was made with other settings (" +
                                  first_difference(old.settings, settings_text) + " differs)");
    }
    for (const auto& r : old.runs) {
      if (r.run < runs && !j.have[r.run]) {
        j.have[r.run] = true;
        ++j.resumed;
      }
    }
    j.journal.emplace(montecarlo::Journal::append_to(journal_path, old.valid_bytes));
  } else {
    j.journal.emplace(montecarlo::Journal::create(journal_path, settings_text));
  }
}

// Every run of the batch, from the journal (each once, in order); throws when one is missing.
std::vector<montecarlo::RunRecord> journal_rows(const std::string& journal_path,
                                                std::uint64_t runs) {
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
  }
  return rows;
}

// Where a batch's results go: the HDF5 file, the CSV beside it, the journal.
struct BatchPaths {
  std::string out, csv, journal;
};

// What write_results wrote: the failed runs, and the run exports (--export).
struct ResultCounts {
  std::size_t failed = 0, exported = 0;
};

// The HDF5 file, the CSV, the kept runs' exports and (with --report) the report, from the
// journal's records; throws std::exception.
ResultCounts write_results(const po::variables_map& vm, const BatchInput& input,
                           const montecarlo::BatchLayout& layout, const BatchPaths& paths,
                           std::uint64_t runs,
                           const std::vector<std::pair<std::string, std::string>>& attributes,
                           bool keep_trajectories, const std::vector<std::string>& report_outputs) {
  const std::vector<montecarlo::RunRecord> rows = journal_rows(paths.journal, runs);
  ResultCounts counts;
  for (const auto& r : rows) counts.failed += montecarlo::ok(r) ? 0 : 1;
  montecarlo::write_hdf5(paths.out, layout, rows, attributes, keep_trajectories);
  montecarlo::write_summary_csv(paths.csv, layout, rows);
  counts.exported = write_mc_exports(input.exports, input.nominal, layout, rows);
  if (vm.count("report")) {
    const std::string note =
        montecarlo::write_report(vm["report"].as<std::string>(), input.nominal.id + ": Monte Carlo",
                                 layout, rows, report_outputs);
    if (!note.empty()) std::cerr << "gnomon mc: --report: " << note << "\n";
  }
  return counts;
}

// The runs of `todo` on this process's threads (and, under MPI, the other ranks), each
// record appended to the journal as it comes. Returns the wall time; a failure of the batch
// itself (not of a run) ends every rank, with the journal kept for --resume.
double run_todo(const MpiSession& mpi, const BatchInput& input,
                const montecarlo::BatchLayout& layout, const BatchOptions& options,
                const std::vector<std::uint64_t>& todo, montecarlo::Journal& journal,
                const std::string& journal_path, bool show_progress) {
  const montecarlo::DispersionSpec& spec = input.spec;
  const montecarlo::ScenarioFactory& factory = input.factory;
  const montecarlo::BatchSettings& settings = options.settings;
  const unsigned threads = options.threads;
  Progress progress(todo.size(), show_progress);
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  try {
    const auto consume = [&](std::vector<montecarlo::RunRecord>&& batch) {
      journal.append(batch);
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
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

#ifdef GNOMON_HAVE_MPI
// A rank other than 0: runs what rank 0 hands out until it says stop.
int run_as_worker(const MpiSession& mpi, const BatchInput& input,
                  const montecarlo::BatchLayout& layout,
                  const montecarlo::BatchSettings& settings) {
  // Rank 0 says whether its journal checks passed before any rank starts.
  if (const int go = mpi.broadcast(0); go != 0) return go;
  try {
    montecarlo::run_batch_worker(mpi, input.spec, layout, input.factory, settings);
  } catch (const std::exception&) {
    mpi.abort(1);
  }
  return mpi.broadcast(0);
}
#endif

std::vector<std::uint64_t> missing_runs(const std::vector<bool>& have, std::uint64_t runs) {
  std::vector<std::uint64_t> todo;
  for (std::uint64_t k = 0; k < runs; ++k) {
    if (!have[k]) todo.push_back(k);
  }
  return todo;
}

void print_summary(const MpiSession& mpi, const std::string& id, std::uint64_t runs,
                   std::size_t computed, std::size_t resumed, std::size_t failed, double wall,
                   unsigned threads, const std::string& out, const std::string& csv_path,
                   std::size_t exported) {
  std::printf(
      "%s: %llu runs (%zu computed, %zu from the journal), %zu failed; %.3f s, %.0f runs/s on %u "
      "threads",
      id.c_str(), static_cast<unsigned long long>(runs), computed, resumed, failed, wall,
      wall > 0 ? static_cast<double>(computed) / wall : 0.0, threads);
  if (mpi.active()) std::printf(" and %d more MPI ranks", mpi.size() - 1);
  std::printf("\n  wrote %s and %s\n", out.c_str(), csv_path.c_str());
  if (exported) std::printf("  wrote %zu run exports\n", exported);
}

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
  BatchOptions options;
  if (const auto problem = read_batch_options(vm, options)) return bad(*problem);
  const std::uint64_t runs = options.runs;
  const std::string& traj = options.traj;
  const unsigned threads = options.threads;
  const montecarlo::BatchSettings& settings = options.settings;

  BatchInput input;
  try {
    input = load_batch_input(vm, settings.keep_trajectories);
  } catch (const std::exception& e) {
    return bad(e.what());
  }
  const std::string& case_path = input.case_path;
  const montecarlo::DispersionSpec& spec = input.spec;
  const simulator::Scenario& nominal = input.nominal;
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
  std::vector<std::string> report_outputs;
  try {
    report_outputs = read_report_outputs(vm, layout, nominal.id);
  } catch (const std::exception& e) {
    return bad(e.what());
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
  if (!root) return run_as_worker(mpi, input, layout, settings);
#endif
  JournalStart started;
  try {
    // The summary CSV's target checks (and creates) the output folder before any run.
    runner::AtomicOutputFile probe(csv_path);
    open_journal(vm, journal_path, settings_text.str(), runs, started);
  } catch (const std::exception& e) {
    return mpi.broadcast(bad(e.what()));
  }
  const std::vector<bool>& have = started.have;
  std::optional<montecarlo::Journal>& journal = started.journal;
  const std::size_t resumed = started.resumed;
  mpi.broadcast(0);
  const std::vector<std::uint64_t> todo = missing_runs(have, runs);
  const double wall =
      run_todo(mpi, input, layout, options, todo, *journal, journal_path, !vm.count("quiet"));
  journal.reset();

  // The result files are built from the journal alone, so a resumed batch gives the same.
  ResultCounts counts;
  try {
    const std::vector<std::pair<std::string, std::string>> attributes{
        {"case_id", nominal.id},
        {"case_path", case_path},
        {"case_text", case_text},
        {"set", set_text},
        {"dispersion_spec", spec.canonical()},
        {"dispersion_source", spec.source},
        {"gnomon_version", GNOMON_VERSION},
        {"solver_settings", solver},
        {"seed", std::to_string(settings.seed)},
        {"trajectories", traj}};
    counts = write_results(vm, input, layout, {out, csv_path, journal_path}, runs, attributes,
                           settings.keep_trajectories, report_outputs);
  } catch (const std::exception& e) {
    std::cerr << "gnomon mc: " << e.what() << "\n";
    return mpi.broadcast(1);
  }
  const std::size_t failed = counts.failed;
  if (!vm.count("quiet")) {
    print_summary(mpi, nominal.id, runs, todo.size(), resumed, failed, wall, threads, out, csv_path,
                  counts.exported);
  }
  return mpi.broadcast(failed ? 1 : 0);
}

}  // namespace gnomon::cli
