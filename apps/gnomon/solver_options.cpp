#include "apps/gnomon/solver_options.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/butcher_tables.hpp"
#include "solvers/registry.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

void add_solver_options(po::options_description& desc) {
  static const std::string kMethods = solvers::method_names();
  static const std::string kFixedStep =
      "fixed step [s] (" +
      solvers::method_names(", ", [](const solvers::MethodInfo& m) { return m.fixed_step; }) + ")";
  desc.add_options()("solver", po::value<std::string>(), kMethods.c_str())(
      "table", po::value<std::string>(), "ARKODE Butcher table by SUNDIALS name")(
      "rtol", po::value<double>(), "relative tolerance")("atol", po::value<double>(),
                                                         "absolute tolerance")(
      "dt", po::value<double>(), kFixedStep.c_str())("max-step", po::value<double>(),
                                                     "largest step the solver may take [s]")(
      "linear-solver", po::value<std::string>(), "dense | klu")(
      "jacobian", po::value<std::string>(), "ad | fd")("end", po::value<double>(),
                                                       "end time [s] instead of the case's")(
      "output-interval", po::value<double>(), "output interval [s] (default 0.1)")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "SECTION.KEY=VALUE: a case-file value, checked as the file's own (repeatable; "
      "e.g. --set initial.altitude_ft=31000)");
}

std::vector<runner::Override> read_overrides(const po::variables_map& vm) {
  std::vector<runner::Override> out;
  if (!vm.count("set")) return out;
  for (const std::string& s : vm["set"].as<std::vector<std::string>>()) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set: \"" + s + "\" is not SECTION.KEY=VALUE");
    }
    out.push_back(runner::Override{s.substr(0, eq), s.substr(eq + 1)});
  }
  return out;
}

simulator::Scenario load_case_with_overrides(const po::variables_map& vm,
                                             const std::string& id_or_path) {
  return runner::build_scenario(runner::parse_case(id_or_path, read_overrides(vm)));
}

namespace {

solvers::LinearSolver read_linear_solver(const po::variables_map& vm) {
  const auto s = vm["linear-solver"].as<std::string>();
  if (s == "dense") return solvers::LinearSolver::dense;
  if (s == "klu") return solvers::LinearSolver::klu;
  throw std::invalid_argument("--linear-solver: \"" + s + "\" is not dense or klu");
}

solvers::JacobianKind read_jacobian(const po::variables_map& vm) {
  const auto s = vm["jacobian"].as<std::string>();
  if (s == "ad") return solvers::JacobianKind::ad;
  if (s == "fd") return solvers::JacobianKind::fd;
  throw std::invalid_argument("--jacobian: \"" + s + "\" is not ad or fd");
}

// Guard against output that would fill a disk before any work starts.
// Likewise a step that could never finish: 1e9 steps is hours even for the sphere.
void check_run_size(const simulator::Scenario& c) {
  constexpr double kMaxSteps = 1e9;
  for (const double h : {c.solver.fixed_step_s, c.solver.max_step_s}) {
    if (h > 0.0 && c.end_time_s / h > kMaxSteps) {
      throw std::invalid_argument("end time / step would take more than 1e9 steps");
    }
  }
  constexpr double kMaxRows = 2e7;
  if (c.end_time_s / c.output_interval_s > kMaxRows) {
    throw std::invalid_argument("end time / output interval would write more than 2e7 rows");
  }
}

}  // namespace

simulator::Scenario with_solver_options(const po::variables_map& vm,
                                        const simulator::Scenario& scenario) {
  simulator::Scenario c = scenario;
  auto& o = c.solver;
  const auto positive = [&](const char* name) {
    const double x = vm[name].as<double>();
    if (!(x > 0.0) || !std::isfinite(x)) {
      throw std::invalid_argument(std::string("--") + name + " must be a positive number");
    }
    return x;
  };
  if (vm.count("solver")) o.method = solvers::parse_method(vm["solver"].as<std::string>());
  const solvers::ButcherTableName* table = nullptr;
  if (vm.count("table")) {
    o.arkode.table = vm["table"].as<std::string>();
    const auto tables = solvers::butcher_tables_of(o.method);
    if (tables.empty()) {
      throw std::invalid_argument("--table: " + solvers::method_name(o.method) +
                                  " takes no Butcher table (arkode-erk, erk-compensated: an "
                                  "explicit one; arkode-esdirk: a DIRK)");
    }
    table = solvers::find_butcher_table(tables, o.arkode.table);
    if (table == nullptr) {
      throw std::invalid_argument("--table: \"" + o.arkode.table + "\" is not a table of " +
                                  solvers::method_name(o.method) +
                                  " (valid: " + solvers::butcher_table_list(tables) + ")");
    }
  }
  if (vm.count("rtol")) o.rtol = positive("rtol");
  if (vm.count("atol")) o.atol = positive("atol");
  if (vm.count("dt")) o.fixed_step_s = positive("dt");
  if (vm.count("max-step")) o.max_step_s = positive("max-step");
  if (o.fixed_step_s > 0.0 && !solvers::method_info(o.method).fixed_step) {
    throw std::invalid_argument(
        "--dt: " + solvers::method_name(o.method) +
        " chooses its own steps; a fixed step needs --solver " +
        solvers::method_names(" or ", [](const solvers::MethodInfo& m) { return m.fixed_step; }));
  }
  // Adaptive steps need the table's error estimate (checked after --dt, which lifts this).
  if (o.method == solvers::Method::erk_compensated && o.fixed_step_s == 0.0 && table != nullptr &&
      !solvers::erk_table_has_embedding(*table)) {
    throw std::invalid_argument("--table: " + o.arkode.table +
                                " has no embedded method: erk-compensated takes it with --dt only");
  }
  if (vm.count("linear-solver")) o.linear_solver = read_linear_solver(vm);
  if (vm.count("jacobian")) o.jacobian = read_jacobian(vm);
  if (vm.count("end")) c.end_time_s = positive("end");
  if (vm.count("output-interval")) c.output_interval_s = positive("output-interval");
  check_run_size(c);
  return c;
}

}  // namespace gnomon::cli
