// gnomon sensitivity CASE --param NAME ...: the run's rows with, beside each column, its
// derivatives with respect to the parameters (CVODES / IDAS forward sensitivities).
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "scenario/case_file.hpp"
#include "sensitivity/covariance.hpp"
#include "sensitivity/run.hpp"
#include "simulator/output_file.hpp"
#include "solvers/registry.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {
namespace {

struct Request {
  sensitivity::Problem problem;
  runner::UnitSystem units = runner::UnitSystem::nasa;
  std::string path;
  std::optional<sensitivity::LinearCovariance> covariance;
  std::string covariance_path;
};

// --param's names, then the dispersion file's that --param did not name.
std::vector<std::string> parameter_names(const po::variables_map& vm,
                                         const sensitivity::InputDispersion* inputs) {
  std::vector<std::string> names;
  if (vm.count("param")) names = vm["param"].as<std::vector<std::string>>();
  if (inputs) {
    for (const auto& n : inputs->names) {
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    }
  }
  if (names.empty()) throw std::invalid_argument("--param: give at least one parameter");
  return names;
}

std::vector<std::size_t> indices_of(const std::vector<std::string>& names,
                                    const std::vector<std::string>& in) {
  std::vector<std::size_t> index;
  for (const auto& n : in) {
    index.push_back(
        static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin()));
  }
  return index;
}

Request read_request(const po::variables_map& vm) {
  Request q;
  const std::string u = vm["units"].as<std::string>();
  if (u != "nasa" && u != "si")
    throw std::invalid_argument("--units: \"" + u + "\" is not nasa or si");
  q.units = u == "si" ? runner::UnitSystem::si : runner::UnitSystem::nasa;
  const std::string case_path = runner::resolve_case_path(vm["case"].as<std::string>());
  std::optional<sensitivity::InputDispersion> inputs;
  if (vm.count("covariance")) {
    inputs = sensitivity::load_input_dispersion(vm["covariance"].as<std::string>(), case_path,
                                                read_overrides(vm));
  }
  const std::vector<std::string> names = parameter_names(vm, inputs ? &*inputs : nullptr);
  q.problem = sensitivity::make_problem(
      case_path, read_overrides(vm), names,
      [&vm](simulator::Scenario built) { return with_solver_options(vm, built); });
  if (inputs) {
    const std::vector<std::size_t> index = indices_of(names, inputs->names);
    q.covariance.emplace(std::move(*inputs), index);
  }
  const solvers::MethodInfo& method = solvers::method_info(q.problem.nominal.solver.method);
  if (!method.sensitivities) {
    throw std::invalid_argument(
        std::string("--solver ") + method.name +
        ": no forward sensitivities; methods that have them: " +
        solvers::method_names(", ", [](const solvers::MethodInfo& m) { return m.sensitivities; }));
  }
  q.path = vm.count("output") ? vm["output"].as<std::string>()
                              : "out/" + q.problem.nominal.id + "_sensitivity.csv";
  q.covariance_path = vm.count("covariance-output")
                          ? vm["covariance-output"].as<std::string>()
                          : "out/" + q.problem.nominal.id + "_covariance.csv";
  if (vm.count("covariance-output") && !q.covariance) {
    throw std::invalid_argument("--covariance-output: needs --covariance SPEC");
  }
  return q;
}

// time, then mean(COLUMN) and sigma(COLUMN) of every column, in the chosen units.
std::vector<std::string> covariance_header(const Request& q) {
  const auto base = runner::column_names(q.units, q.problem.nominal.vehicle->extra_column_names());
  std::vector<std::string> h;
  for (const auto& c : base) {
    h.push_back("mean(" + c + ")");
    h.push_back("sigma(" + c + ")");
  }
  return h;
}

void append_moments(const Request& q, std::span<const double> row, std::span<const double> d,
                    std::string& text) {
  std::vector<double> mean(row.size()), sigma(row.size()), out;
  q.covariance->moments(row, d, mean, sigma);
  for (std::size_t c = 0; c < row.size(); ++c) {
    const double f = runner::to_output_units(c, q.units);
    out.push_back(mean[c] * f);
    out.push_back(sigma[c] * std::abs(f));
  }
  runner::append_csv_row(text, out);
}

// The CSV appears whole or not at all.
void write(const Request& q) {
  runner::AtomicOutputFile file(q.path);
  std::optional<runner::AtomicOutputFile> moments_file;
  if (q.covariance) moments_file.emplace(q.covariance_path);
  std::string text, moments;
  runner::append_csv_header(text, sensitivity::column_names(q.problem, q.units));
  if (q.covariance) runner::append_csv_header(moments, covariance_header(q));
  std::vector<double> out(sensitivity::column_names(q.problem, q.units).size());
  const sensitivity::SensitivitySummary s =
      sensitivity::run(q.problem, [&](std::span<const double> row, std::span<const double> d) {
        sensitivity::output_row(q.problem, q.units, row, d, out);
        runner::append_csv_row(text, out);
        if (q.covariance) append_moments(q, row, d, moments);
      });
  file.write(text);
  if (moments_file) moments_file->write(moments);
  file.commit();
  if (moments_file) moments_file->commit();
  std::cout << q.problem.nominal.id << ": " << s.run.rows << " rows, "
            << q.problem.parameters.size() << " parameter(s), t_final = " << s.run.result.t_final
            << " s, " << s.run.result.stats.steps << " steps, " << s.run.result.stats.rhs_evals
            << " rhs evaluations, wall time " << s.run.wall_time_s << " s -> " << q.path << "\n";
  for (const auto& [name, dtau] : s.event_time_derivatives) {
    std::cout << "  d(t_" << name << ")/dp:";
    for (double d : dtau) std::cout << " " << d;
    std::cout << "\n";
  }
}

}  // namespace

int cmd_sensitivity(const std::vector<std::string>& args) {
  po::options_description desc(
      "usage: gnomon sensitivity CASE --param NAME [--param NAME ...] [--output FILE]\n"
      "                               [--covariance SPEC [--covariance-output FILE]]\n"
      "The run's output columns, each followed by its derivative with respect to every\n"
      "parameter (SECTION.KEY, MODEL:varID, MODEL:tableID[i;j]); docs/sensitivity.md");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "param,p", po::value<std::vector<std::string>>(), "a parameter to differentiate by (repeat)")(
      "output,o", po::value<std::string>(), "CSV to write (default out/CASE_sensitivity.csv)")(
      "units", po::value<std::string>()->default_value("nasa"), "nasa or si")(
      "covariance", po::value<std::string>(),
      "dispersion file ([dispersion], as gnomon mc): first-order mean and sigma of every column")(
      "covariance-output", po::value<std::string>(),
      "CSV of those moments (default out/CASE_covariance.csv)");
  add_solver_options(desc);
  int status = 0;
  const auto parsed = parse_case_command("sensitivity", args, desc, status);
  if (!parsed) return status;
  const po::variables_map& vm = *parsed;
  return report_failures("sensitivity", [&] {
    write(read_request(vm));
    return 0;
  });
}

}  // namespace gnomon::cli
