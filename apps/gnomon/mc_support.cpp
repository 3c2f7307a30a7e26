#include "apps/gnomon/mc_support.hpp"

#include <fstream>
#include <sstream>

#include "apps/gnomon/solver_options.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/case_file.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

montecarlo::DispersionSpec load_batch_dispersions(const po::variables_map& vm,
                                                  const std::string& case_path) {
  montecarlo::DispersionSpec spec;
  if (vm.count("dispersions")) {
    spec = montecarlo::load_dispersions(vm["dispersions"].as<std::string>(), false);
  } else {
    std::ifstream in(case_path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    spec = montecarlo::parse_dispersions(ss.str(), case_path, true);
  }
  const std::vector<runner::Override> overrides = read_overrides(vm);
  montecarlo::resolve_nominals(spec, case_path, overrides);
  if (montecarlo::has_dml(spec)) {
    // The DAVE-ML parameters are the nominal vehicle's: load it once to check and expand them.
    const simulator::Scenario nominal =
        runner::build_scenario(runner::parse_case(case_path, overrides));
    montecarlo::resolve_dml(spec, *nominal.vehicle);
  }
  return spec;
}

montecarlo::ScenarioFactory scenario_factory(const po::variables_map& vm,
                                             const std::string& case_path) {
  const std::vector<runner::Override> base = read_overrides(vm);
  // One cache for every run of the batch: the vehicle is loaded once unless a run disperses it.
  auto cache = std::make_shared<runner::VehicleCache>();
  return [&vm, case_path, base, cache](const std::vector<runner::Override>& dispersed) {
    std::vector<runner::Override> all = base;
    all.insert(all.end(), dispersed.begin(), dispersed.end());
    return with_solver_options(
        vm, runner::build_scenario(runner::parse_case(case_path, all), cache.get()));
  };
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
