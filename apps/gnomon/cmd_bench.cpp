// gnomon bench: wall time, work and accuracy of every case x solver x tolerance, and
// work-precision diagrams.
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "simulator/output_file.hpp"
#include "solvers/registry.hpp"
#include "studies/bench_loop.hpp"
#include "studies/bench_output.hpp"
#include "studies/format.hpp"
#include "studies/gnuplot.hpp"
#include "studies/number_list.hpp"
#include "studies/progress.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

namespace {

std::vector<std::string> all_case_ids() {
  std::vector<std::string> ids;
  for (const auto& [id, title] : runner::bundled_cases()) ids.push_back(id);
  return ids;
}

// A case that is not there at all is bad input; one that exists but does not load (a model
// still being written) is a result, recorded by the loop.
void check_cases_exist(const std::vector<std::string>& ids) {
  for (const auto& id : ids) runner::resolve_case_path(id);
}

harness::BenchSpec read_spec(const po::variables_map& vm) {
  harness::BenchSpec spec;
  // The suite is a single pass unless asked otherwise.
  spec.repeat = vm.count("suite") && vm["repeat"].defaulted() ? 1 : vm["repeat"].as<int>();
  if (spec.repeat < 1) throw std::invalid_argument("--repeat must be 1 or more");
  // The linear solver and Jacobian go through the shared option parser, for the same checks
  // and messages as `gnomon run`.
  po::variables_map solver_vm;
  for (const char* name : {"linear-solver", "jacobian"}) {
    if (vm.count(name)) solver_vm.insert({name, vm[name]});
  }
  const simulator::Scenario probe = with_solver_options(solver_vm, simulator::Scenario{});
  if (vm.count("linear-solver")) spec.linear_solver = probe.solver.linear_solver;
  if (vm.count("jacobian")) spec.jacobian = probe.solver.jacobian;

  if (vm.count("suite")) {
    for (const char* name : {"cases", "solvers", "rtols"}) {
      if (vm.count(name) && !vm[name].defaulted()) {
        throw std::invalid_argument(std::string("--suite runs every case at its defaults; it takes "
                                                "no --") +
                                    name);
      }
    }
    spec.cases = all_case_ids();
    return spec;
  }
  const std::string cases = vm["cases"].as<std::string>();
  spec.cases = cases == "all" ? all_case_ids() : harness::parse_name_list("cases", cases);
  check_cases_exist(spec.cases);
  const std::string solvers = vm["solvers"].as<std::string>();
  for (const auto& name : harness::parse_name_list(
           "solvers", solvers == "all" ? solvers::method_names(",") : solvers)) {
    spec.methods.push_back(solvers::parse_method(name));
  }
  const std::string rtols = vm["rtols"].as<std::string>();
  if (rtols != "default") spec.rtols = harness::parse_positive_list("rtols", rtols);
  return spec;
}

// One line on stderr per failed run; returns their number.
std::size_t report_failures(const std::vector<harness::BenchRecord>& records) {
  std::size_t failed = 0;
  for (const auto& r : records) {
    if (r.ok) continue;
    ++failed;
    std::cerr << "gnomon bench: " << r.case_id << " " << r.solver << ": failed: " << r.error
              << "\n";
  }
  return failed;
}

// DIR/CASE_work_precision.png for every case with a plottable run.
void plot_work_precision(const std::filesystem::path& dir,
                         const std::vector<harness::BenchRecord>& records, bool quiet) {
  const harness::Gnuplot gnuplot;
  if (!gnuplot.available()) {
    std::cerr << harness::kGnuplotMissing << "\n";
    return;
  }
  for (const auto& id : harness::bench_cases(records)) {
    harness::PlotScript script;
    const std::string png = (dir / (id + "_work_precision.png")).string();
    if (!harness::add_work_precision_plot(script, png, id, records)) continue;
    std::string error;
    if (!gnuplot.render(script, &error)) {
      std::cerr << "gnomon bench: " << id << ": " << error << "\n";
    } else if (!quiet) {
      std::cout << "wrote " << png << "\n";
    }
  }
}

}  // namespace

int cmd_bench(const std::vector<std::string>& args) {
  po::options_description desc("usage: gnomon bench [options]");
  static const std::string kSolversHelp =
      "solvers, comma-separated, or all (" + solvers::method_names(", ") + ")";
  desc.add_options()("help,h", "this text")("cases", po::value<std::string>()->default_value("all"),
                                            "case ids, comma-separated, or all")(
      "solvers", po::value<std::string>()->default_value("all"), kSolversHelp.c_str())(
      "rtols", po::value<std::string>()->default_value("1e-6,1e-8,1e-10,1e-12"),
      "tolerances (atol = rtol), comma-separated, or default (each case's own)")(
      "repeat", po::value<int>()->default_value(3), "runs per combination (min and median kept)")(
      "linear-solver", po::value<std::string>(), "dense | klu (implicit methods)")(
      "jacobian", po::value<std::string>(), "ad | fd (implicit methods)")(
      "out", po::value<std::string>()->default_value("out/bench"),
      "folder for bench.json, bench.csv and CASE_work_precision.png")(
      "quiet,q", "no progress line and no table")(
      "suite", "every bundled case once at its validated defaults; prints the total time");
  po::variables_map vm;
  harness::BenchSpec spec;
  try {
    vm = parse_command(args, desc, nullptr);
    if (vm.count("help")) {
      std::cout << desc;
      return 0;
    }
    spec = read_spec(vm);
  } catch (const po::error& e) {
    std::cerr << "gnomon bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gnomon bench: " << e.what() << "\n";
    return 2;
  }
  const bool quiet = vm.count("quiet") > 0;
  const bool suite = vm.count("suite") > 0;
  const std::filesystem::path dir(vm["out"].as<std::string>());

  const auto start = std::chrono::steady_clock::now();
  std::vector<harness::BenchRecord> records;
  {
    harness::ProgressLine progress(!quiet);
    records = harness::run_bench(spec, [&](std::size_t i, std::size_t n, const std::string& label) {
      progress.show(i, n, label);
    });
  }
  harness::BenchMeta meta;
  meta.version = GNOMON_VERSION;
  meta.repeat = spec.repeat;
  meta.suite = suite;
  meta.total_run_time_s = harness::total_run_time(records);
  meta.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::size_t failed = report_failures(records);
  if (!quiet) harness::print_bench_table(std::cout, records);
  try {
    harness::write_bench_json((dir / "bench.json").string(), records, meta);
    harness::write_bench_csv((dir / "bench.csv").string(), records);
  } catch (const runner::OutputError& e) {
    std::cerr << "gnomon bench: " << e.what() << "\n";
    return 2;
  }
  if (!quiet) std::cout << "wrote " << (dir / "bench.json").string() << " and bench.csv\n";

  if (!suite) plot_work_precision(dir, records, quiet);
  std::cout << (suite ? "suite: " : "bench: ") << records.size() - failed << " of "
            << records.size() << " runs ok; total run time "
            << harness::fmt("%.3f", meta.total_run_time_s) << " s (sum of the fastest of "
            << spec.repeat << " per run); elapsed " << harness::fmt("%.2f", meta.elapsed_s)
            << " s\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace gnomon::cli
