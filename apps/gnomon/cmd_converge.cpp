// gnomon converge: one case at a list of fixed steps or tolerances, against the finest run and
// against NASA's participant median.
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "simulator/output_file.hpp"
#include "studies/convergence.hpp"
#include "studies/convergence_output.hpp"
#include "studies/format.hpp"
#include "studies/gnuplot.hpp"
#include "studies/number_list.hpp"
#include "studies/progress.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

namespace {

// The shared solver options that a sweep does not set itself. --rtol and --dt become lists
// here, and the 0.1 s comparison grid fixes the output interval.
bool passes_through(const std::string& name) {
  return name != "rtol" && name != "dt" && name != "output-interval";
}

// What to sweep, read and checked before any run.
struct ConvergeRequest {
  harness::Sweep sweep = harness::Sweep::fixed_step;
  std::vector<double> values;
  std::vector<std::string> columns;
  simulator::Scenario first;
};

// Throws std::exception naming the option and what is wrong.
ConvergeRequest read_request(const po::variables_map& vm, const po::variables_map& solver_vm) {
  ConvergeRequest r;
  if (!vm.count("case")) throw std::invalid_argument("no CASE given (see gnomon list)");
  if (!vm.count("solver")) throw std::invalid_argument("--solver is required");
  if (vm.count("dt") == vm.count("rtol")) {
    throw std::invalid_argument("give exactly one of --dt LIST and --rtol LIST");
  }
  r.sweep = vm.count("dt") ? harness::Sweep::fixed_step : harness::Sweep::tolerance;
  if (r.sweep == harness::Sweep::tolerance && vm.count("atol")) {
    throw std::invalid_argument("--atol cannot be combined with --rtol LIST (atol = rtol)");
  }
  const char* list_option = r.sweep == harness::Sweep::fixed_step ? "dt" : "rtol";
  r.values = harness::parse_positive_list(list_option, vm[list_option].as<std::string>());
  if (r.values.size() < 2) {
    throw std::invalid_argument(std::string("--") + list_option + " needs two or more values");
  }
  if (vm.count("columns")) {
    r.columns = harness::parse_name_list("columns", vm["columns"].as<std::string>());
  }
  const std::string case_id = vm["case"].as<std::string>();
  // Loaded once up front so a bad case or option is reported before any run starts.
  r.first = with_solver_options(solver_vm, load_case_with_overrides(solver_vm, case_id));
  return r;
}

void plot_convergence(const std::string& png, const harness::ConvergenceStudy& study) {
  const harness::Gnuplot gnuplot;
  harness::PlotScript script;
  if (!gnuplot.available()) {
    std::cerr << harness::kGnuplotMissing << "\n";
  } else if (harness::add_convergence_plot(script, png, study)) {
    std::string error;
    if (gnuplot.render(script, &error)) {
      std::cout << "wrote " << png << "\n";
    } else {
      std::cerr << "gnomon converge: " << error << "\n";
    }
  } else {
    std::cout << "no plot: no run coarser than the finest differs from it\n";
  }
}

}  // namespace

int cmd_converge(const std::vector<std::string>& args) {
  po::options_description desc(
      "usage: gnomon converge CASE --solver S (--dt LIST | --rtol LIST) [options]");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "dt", po::value<std::string>(), "fixed steps [s], comma-separated (e.g. 0.4,0.2,0.1)")(
      "rtol", po::value<std::string>(), "tolerances, comma-separated; atol = rtol")(
      "columns", po::value<std::string>(), "NASA columns to study (default: the key columns)")(
      "out", po::value<std::string>(),
      "folder for converge.csv and converge.png "
      "(default out/converge/CASE_SOLVER)")("quiet,q", "no progress line");
  po::options_description shared;
  add_solver_options(shared);
  for (const auto& opt : shared.options()) {
    if (passes_through(opt->long_name())) desc.add(opt);
  }
  po::variables_map vm;
  try {
    vm = parse_command(args, desc, "case");
  } catch (const po::error& e) {
    std::cerr << "gnomon converge: " << e.what() << "\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc << "\n" << harness::kConvergenceDefinitions << "\n";
    return 0;
  }
  po::variables_map solver_vm;
  for (const auto& [name, value] : vm) {
    if (passes_through(name)) solver_vm.insert({name, value});
  }

  ConvergeRequest request;
  try {
    request = read_request(vm, solver_vm);
  } catch (const std::exception& e) {
    std::cerr << "gnomon converge: " << e.what() << "\n";
    return 2;
  }
  const harness::Sweep sweep = request.sweep;
  const simulator::Scenario& first = request.first;
  const std::string dir = vm.count("out") ? vm["out"].as<std::string>()
                                          : "out/converge/" + first.id + "_" +
                                                solvers::method_name(first.solver.method);

  harness::ProgressLine progress(!vm.count("quiet"));
  harness::ConvergenceStudy study;
  try {
    study = harness::run_convergence(
        first, sweep, request.values, request.columns, [&](std::size_t i, std::size_t n, double v) {
          progress.show(i, n,
                        first.id + " " + solvers::method_name(first.solver.method) +
                            (sweep == harness::Sweep::fixed_step ? " dt=" : " rtol=") +
                            harness::fmt("%g", v));
        });
    progress.finish();
  } catch (const solvers::SolverError& e) {
    progress.finish();
    std::cerr << "gnomon converge: " << first.id << ": " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "gnomon converge: " << e.what() << "\n";
    return 2;
  }

  harness::print_convergence(std::cout, study);
  const std::string csv = (std::filesystem::path(dir) / "converge.csv").string();
  const std::string png = (std::filesystem::path(dir) / "converge.png").string();
  try {
    harness::write_convergence_csv(csv, study);
  } catch (const runner::OutputError& e) {
    std::cerr << "gnomon converge: " << e.what() << "\n";
    return 2;
  }
  std::cout << "wrote " << csv << "\n";
  plot_convergence(png, study);
  bool failed = false;
  for (const auto& r : study.runs) failed = failed || !r.ok;
  return failed ? 1 : 0;
}

}  // namespace gnomon::cli
