// gnomon gradient CASE --objective COLUMN@TIME --params LIST: the gradient of one output at one
// time by many parameters, with the CVODES adjoint (docs/adjoint.md).
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "adjoint/gradient.hpp"
#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "scenario/case_file.hpp"
#include "simulator/output_file.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {
namespace {

// --params A,B --params C: every name, in order.
std::vector<std::string> split_params(const std::vector<std::string>& lists) {
  std::vector<std::string> names;
  for (const std::string& list : lists) {
    std::size_t pos = 0;
    while (pos <= list.size()) {
      std::size_t end = list.find(',', pos);
      if (end == std::string::npos) end = list.size();
      const std::string name = list.substr(pos, end - pos);
      if (name.empty()) throw std::invalid_argument("--params " + list + ": an empty name");
      names.push_back(name);
      pos = end + 1;
    }
  }
  return names;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int run(const po::variables_map& vm) {
  const std::string u = vm["units"].as<std::string>();
  if (u != "nasa" && u != "si")
    throw std::invalid_argument("--units: \"" + u + "\" is not nasa or si");
  const runner::UnitSystem units = u == "si" ? runner::UnitSystem::si : runner::UnitSystem::nasa;
  if (!vm.count("objective")) throw std::invalid_argument("--objective: give COLUMN@TIME");
  if (!vm.count("params")) throw std::invalid_argument("--params: give at least one parameter");
  const std::string case_path = runner::resolve_case_path(vm["case"].as<std::string>());
  const adjoint::GradientProblem problem = adjoint::make_problem(
      case_path, read_overrides(vm), vm["objective"].as<std::string>(),
      split_params(vm["params"].as<std::vector<std::string>>()), units, vm.count("hold-trim") > 0,
      [&vm](simulator::Scenario built) { return with_solver_options(vm, built); });
  const std::string path = vm.count("output") ? vm["output"].as<std::string>()
                                              : "out/" + problem.nominal.id + "_gradient.csv";
  runner::AtomicOutputFile file(path);
  const adjoint::GradientResult g = adjoint::gradient(problem);
  const std::string d =
      "d(" + problem.objective.column_name + "@" +
      (problem.objective.at_stop ? std::string("stop") : number(problem.objective.time_s)) +
      ")/d(parameter)";
  std::string text = "parameter," + d + "\n";
  for (std::size_t j = 0; j < problem.names.size(); ++j) {
    text += problem.names[j] + "," + number(g.gradient[j]) + "\n";
  }
  file.write(text);
  file.commit();
  std::cout << problem.nominal.id << ": " << problem.objective.column_name << " = "
            << number(g.value) << " at t = " << problem.objective.time_s << " s"
            << (problem.objective.at_stop ? " (the stop), " : ", ") << problem.names.size()
            << " parameter(s) (" << g.integrated << " integrated), " << g.segments
            << " segment(s), " << g.forward_steps << " forward and " << g.backward_steps
            << " backward steps, wall time " << g.wall_time_s << " s -> " << path << "\n";
  return 0;
}

}  // namespace

int cmd_gradient(const std::vector<std::string>& args) {
  po::options_description desc(
      "usage: gnomon gradient CASE --objective COLUMN@TIME --params LIST [--output FILE]\n"
      "The gradient of one column of gnomon run at one time with respect to every parameter\n"
      "(SECTION.KEY, MODEL:varID, MODEL:tableID[i;j], MODEL:* for every table point), by the\n"
      "CVODES adjoint; docs/adjoint.md");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "objective", po::value<std::string>(),
      "COLUMN@TIME, e.g. altitudeMsl_ft@20, or COLUMN@stop at the time a [stop] ends the run "
      "(longitude_deg@stop, time@stop)")("params", po::value<std::vector<std::string>>(),
                                         "comma-separated parameters (repeatable)")(
      "output,o", po::value<std::string>(), "CSV to write (default out/CASE_gradient.csv)")(
      "units", po::value<std::string>()->default_value("nasa"), "nasa or si (column names)")(
      "hold-trim",
      "a trimmed case: DAVE-ML parameters hold the trimmed state and controls (default: the "
      "trim re-solves, as in gnomon sensitivity)");
  add_solver_options(desc);
  int status = 0;
  const auto parsed = parse_case_command("gradient", args, desc, status);
  if (!parsed) return status;
  return report_failures("gradient", [&] { return run(*parsed); });
}

}  // namespace gnomon::cli
