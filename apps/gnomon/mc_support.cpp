#include "apps/gnomon/mc_support.hpp"

#include <optional>
#include <sstream>

#include "apps/gnomon/solver_options.hpp"
#include "montecarlo/case_batch.hpp"
#include "montecarlo/dispersion.hpp"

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
