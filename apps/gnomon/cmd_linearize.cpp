// gnomon linearize CASE: A, B, C, D about the trim (or a point on the trajectory) and the modes;
// with --response, a perturbation flown by the nonlinear simulation and the linear model.
#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <sstream>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "linearize/linear_output.hpp"
#include "linearize/response.hpp"
#include "simulator/output_file.hpp"
#include "studies/csv_writer.hpp"
#include "studies/format.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {
namespace {

std::vector<std::string> split_list(const po::variables_map& vm, const char* option) {
  std::vector<std::string> out;
  if (!vm.count(option)) return out;
  std::stringstream ss(vm[option].as<std::string>());
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) {
      throw std::invalid_argument(std::string("--") + option + ": empty name in \"" +
                                  vm[option].as<std::string>() + "\"");
    }
    out.push_back(item);
  }
  if (out.empty()) throw std::invalid_argument(std::string("--") + option + ": empty list");
  return out;
}

std::string response_csv(const linearize::LinearModel& m, const linearize::Response& r) {
  std::vector<std::string> header = {"time_s"};
  for (const auto& s : m.states) {
    header.push_back(s.name + "_nonlinear");
    header.push_back(s.name + "_linear");
  }
  harness::CsvWriter w(header);
  for (std::size_t k = 0; k < r.times_s.size(); ++k) {
    std::vector<std::string> cells = {harness::exact(r.times_s[k])};
    const auto row = static_cast<Eigen::Index>(k);
    for (Eigen::Index i = 0; i < r.nonlinear.cols(); ++i) {
      cells.push_back(harness::exact(r.nonlinear(row, i)));
      cells.push_back(harness::exact(r.linear(row, i)));
    }
    w.row(cells);
  }
  return w.text();
}

struct Request {
  simulator::Scenario scenario;
  double at_s = 0.0;
  linearize::Selection selection;
  std::string format = "json";
  std::vector<std::string> response;
  double duration_s = 10.0;
};

Request read_request(const po::variables_map& vm) {
  Request q;
  q.scenario = with_solver_options(vm, load_case_with_overrides(vm, vm["case"].as<std::string>()));
  if (vm.count("at")) q.at_s = vm["at"].as<double>();
  q.selection.states = split_list(vm, "states");
  q.selection.inputs = split_list(vm, "inputs");
  q.selection.outputs = split_list(vm, "outputs");
  if (vm.count("format")) q.format = vm["format"].as<std::string>();
  if (q.format != "json" && q.format != "csv" && q.format != "text") {
    throw std::invalid_argument("--format: \"" + q.format + "\" is not json, csv or text");
  }
  q.response = split_list(vm, "response");
  if (vm.count("duration")) {
    q.duration_s = vm["duration"].as<double>();
    if (!(q.duration_s > 0.0) || !std::isfinite(q.duration_s)) {
      throw std::invalid_argument("--duration must be a positive number of seconds");
    }
    if (q.response.empty()) throw std::invalid_argument("--duration: needs --response");
  }
  return q;
}

std::string make_output(const Request& q) {
  const linearize::OperatingPoint point = linearize::operating_point(q.scenario, q.at_s);
  const linearize::FlightModel model(q.scenario.environment, q.scenario.vehicle, point.t_s,
                                     point.parameters, q.scenario.dml_perturbations);
  if (!q.response.empty()) {
    linearize::Selection all;
    const linearize::LinearModel full = linearize::linearize(model, point, all);
    const Eigen::VectorXd dx = linearize::perturbation(full, q.response);
    return response_csv(full, linearize::response(q.scenario, point, full, dx, q.duration_s));
  }
  const linearize::LinearModel lm = linearize::linearize(model, point, q.selection);
  const linearize::ModeAnalysis modes =
      linearize::analyse_modes(lm, !q.scenario.vehicle->linear_inputs().empty());
  if (q.format == "csv") return linearize::to_csv(lm, modes);
  if (q.format == "text") return linearize::modes_table(q.scenario.id, lm, modes);
  return linearize::to_json(q.scenario.id, lm, modes);
}

}  // namespace

int cmd_linearize(const std::vector<std::string>& args) {
  po::options_description desc(
      "usage: gnomon linearize CASE [--at TIME] [--states LIST] [--inputs LIST] [--outputs LIST]\n"
      "                             [--format json|csv|text] [--output FILE]\n"
      "       gnomon linearize CASE --response STATE=DELTA,... [--duration S] [--output FILE]\n"
      "A, B, C, D about the trim (or the state at --at TIME on the trajectory) and the modes; "
      "docs/linearize.md");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "at", po::value<double>(), "linearise about the state at this time [s] (default 0)")(
      "states", po::value<std::string>(), "comma-separated states to keep (default all)")(
      "inputs", po::value<std::string>(), "comma-separated inputs to keep (default all)")(
      "outputs", po::value<std::string>(),
      "comma-separated outputs: state names or output columns (default the states)")(
      "format", po::value<std::string>(), "json (default), csv or text (the modes)")(
      "output", po::value<std::string>(), "write to FILE instead of standard output")(
      "response", po::value<std::string>(),
      "STATE=DELTA,...: fly this perturbation nonlinearly and linearly; CSV of both")(
      "duration", po::value<double>(), "length of the --response runs [s] (default 10)");
  add_solver_options(desc);
  int status = 0;
  const auto parsed = parse_case_command("linearize", args, desc, status);
  if (!parsed) return status;
  const po::variables_map& vm = *parsed;
  return report_failures("linearize", [&] {
    const std::string text = make_output(read_request(vm));
    if (vm.count("output")) {
      harness::write_file_atomically(vm["output"].as<std::string>(), text);
    } else {
      std::cout << text;
    }
    return 0;
  });
}

}  // namespace gnomon::cli
