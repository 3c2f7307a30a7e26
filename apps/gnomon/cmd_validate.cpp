#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include "apps/gnomon/commands.hpp"
#include "apps/gnomon/run_support.hpp"
#include "apps/gnomon/solver_options.hpp"
#include "scenario/validate_case.hpp"
#include "simulator/output_file.hpp"
#include "studies/format.hpp"
#include "studies/gnuplot.hpp"
#include "studies/number_list.hpp"
#include "studies/progress.hpp"
#include "studies/validation_report.hpp"
#include "validation/compare.hpp"
#include "validation/reference.hpp"
#include "validation/table.hpp"

namespace po = boost::program_options;

namespace gnomon::cli {

namespace {

const char* verdict_word(validation::Verdict v) {
  switch (v) {
    case validation::Verdict::inside:
      return "INSIDE";
    case validation::Verdict::outside:
      return "OUTSIDE";
    case validation::Verdict::not_decided:
      return "NOT DECIDED";
    case validation::Verdict::incomplete:
      return "INCOMPLETE";
  }
  return "OUTSIDE";
}

// The cases --all runs: --cases, else every bundled case. Throws on a case that is missing.
std::vector<std::string> all_case_ids(const po::variables_map& vm) {
  std::vector<std::string> ids;
  if (vm.count("cases")) {
    ids = harness::parse_name_list("cases", vm["cases"].as<std::string>());
    for (const auto& id : ids) runner::resolve_case_path(id);  // a missing case is bad input
  } else {
    for (const auto& [id, title] : runner::bundled_cases()) ids.push_back(id);
  }
  return ids;
}

// Every case run and compared; with --report, the report written as well. Nothing (after a
// one-line error) when the report cannot be written.
std::optional<std::vector<harness::CaseReport>> run_all(const po::variables_map& vm,
                                                        const harness::ReportOptions& options,
                                                        bool report) {
  const std::vector<std::string>& ids = options.cases;
  std::vector<harness::CaseReport> cases;
  harness::ProgressLine progress(!vm.count("quiet"));
  const auto show = [&](std::size_t i, std::size_t n, const std::string& id) {
    progress.show(i, n, id);
  };
  if (report) {
    const harness::Gnuplot gnuplot;
    if (!gnuplot.available()) std::cerr << harness::kGnuplotMissing << "\n";
    harness::ReportOutcome outcome;
    try {
      outcome = harness::write_validation_report(options, gnuplot, show);
    } catch (const runner::OutputError& e) {
      progress.finish();
      std::cerr << "gnomon validate: " << e.what() << "\n";
      return std::nullopt;
    }
    progress.finish();
    for (const auto& m : outcome.plot_messages) {
      if (m != harness::kGnuplotMissing) std::cerr << "gnomon validate: " << m << "\n";
    }
    cases = std::move(outcome.cases);
  } else {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      show(i, ids.size(), ids[i]);
      cases.push_back(harness::run_case_report(ids[i]));
    }
    progress.finish();
  }
  return cases;
}

// One case's verdict line (a run that failed prints its error).
void print_verdict_line(const harness::CaseReport& c) {
  std::cout << harness::pad_right(c.id, 16);
  if (!c.ran) {
    std::cout << "FAILED       " << c.error << "\n";
    return;
  }
  const auto verdict = c.report.verdict();
  const auto* worst_w = c.report.worst_key_r_w();
  std::cout << harness::pad_right(verdict_word(verdict), 13) << "max key r "
            << harness::pad_left(validation::ratio_text(c.report.max_key_r()), 9)
            << "  max key r_w "
            << harness::pad_left(worst_w ? validation::ratio_text(worst_w->r_w) : std::string("-"),
                                 9)
            << "  " << harness::fmt("%.3f", c.summary.wall_time_s) << " s";
  if (verdict == validation::Verdict::incomplete) {
    std::cout << "  " << validation::verdict_text(c.report);
  }
  std::cout << "\n";
}

// `validate --all [--report DIR]`: every case at its defaults, one verdict line each.
int validate_all(const po::variables_map& vm) {
  harness::ReportOptions options;
  options.cases = all_case_ids(vm);
  // The report shows the examples too (plotted, not judged) unless a case list was given.
  if (!vm.count("cases")) {
    for (const auto& [id, title] : runner::example_cases()) options.examples.push_back(id);
  }
  options.version = GNOMON_VERSION;
  const bool report = vm.count("report") > 0;
  options.dir = report ? vm["report"].as<std::string>() : std::string();

  const auto cases = run_all(vm, options, report);
  if (!cases) return 2;

  // A case whose data set has a single participant (case 17) has no envelope: it is reported,
  // and judged by its own bounds in the rocket tests, but neither passes nor fails here. A run
  // that stops before the participants' common end is INCOMPLETE and fails.
  std::size_t inside = 0, undecided = 0, failed = 0;
  for (const auto& c : *cases) {
    print_verdict_line(c);
    if (!c.ran) {
      ++failed;
      continue;
    }
    const auto verdict = c.report.verdict();
    inside += verdict == validation::Verdict::inside ? 1 : 0;
    undecided += verdict == validation::Verdict::not_decided ? 1 : 0;
  }
  std::cout << inside << " of " << cases->size() - undecided << " cases inside the envelope";
  if (undecided) std::cout << " (" << undecided << " with a single participant not judged)";
  std::cout << "\n";
  if (report) std::cout << "wrote " << options.dir << "/index.html and report.csv\n";
  return failed == 0 && inside + undecided == cases->size() && inside > 0 ? 0 : 1;
}

// --all with an option it does not take: the one-line error's status, else nothing.
std::optional<int> refuse_single_case_options(const po::variables_map& vm) {
  if (!vm.count("all") && !vm.count("cases")) {
    std::cerr << "gnomon validate: --report needs --all\n";
    return 2;
  }
  for (const char* name : {"case", "input", "reference", "solver", "table", "rtol", "atol", "dt",
                           "max-step", "linear-solver", "jacobian", "end", "output-interval"}) {
    if (vm.count(name)) {
      std::cerr << "gnomon validate: --all runs every case at its defaults; "
                << (std::string(name) == "case" ? "it takes no CASE"
                                                : "it takes no --" + std::string(name))
                << "\n";
      return 2;
    }
  }
  return std::nullopt;
}

// `validate CASE`: the case run (or --input read) and compared with its reference.
int validate_one(const po::variables_map& vm) {
  validation::Table ours;
  std::string ref_id;
  std::vector<validation::Table> participants;
  try {
    const simulator::Scenario c =
        with_solver_options(vm, load_case_with_overrides(vm, vm["case"].as<std::string>()));
    ref_id = vm.count("reference") ? vm["reference"].as<std::string>() : c.reference_id;
    participants = runner::participants(ref_id);
    if (vm.count("input")) {
      ours = validation::read_csv(vm["input"].as<std::string>());
    } else {
      install_interrupt_handler();
      try {
        ours = runner::run_to_table(c, nullptr, [] {
          if (interrupted()) throw Interrupted();
        });
      } catch (const std::exception& e) {
        std::cerr << "gnomon validate: " << c.id << ": " << e.what() << "\n";
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "gnomon validate: " << e.what() << "\n";
    return 2;
  }
  try {
    const validation::Report report = validation::compare(ref_id, ours, participants);
    validation::print_report(std::cout, report);
    return report.inside() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "gnomon validate: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int cmd_validate(const std::vector<std::string>& args) {
  po::options_description desc("usage: gnomon validate CASE [options] | --all [--report DIR]");
  desc.add_options()("help,h", "this text")("case", po::value<std::string>(), "case id or file")(
      "input", po::value<std::string>(), "compare this CSV (NASA columns) instead of running")(
      "reference", po::value<std::string>(),
      "reference data set id (default: the case id, e.g. atmos_01)")(
      "all", "every bundled case at its defaults; exit 0 only if all are inside")(
      "report", po::value<std::string>(),
      "with --all: write DIR/index.html (tables and plots), DIR/report.csv, DIR/img/");
  add_solver_options(desc);
  po::options_description hidden;
  // For tests and quick looks: --all restricted to these cases.
  hidden.add_options()("cases", po::value<std::string>(), "")("quiet,q", "");
  po::options_description all_options;
  all_options.add(desc).add(hidden);
  po::variables_map vm;
  try {
    vm = parse_command(args, all_options, "case");
  } catch (const po::error& e) {
    std::cerr << "gnomon validate: " << e.what() << "\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc;
    return 0;
  }
  if (vm.count("all") || vm.count("cases") || vm.count("report")) {
    if (const auto refused = refuse_single_case_options(vm)) return *refused;
    try {
      return validate_all(vm);
    } catch (const std::exception& e) {
      std::cerr << "gnomon validate: " << e.what() << "\n";
      return 2;
    }
  }
  if (!vm.count("case")) {
    std::cerr << "gnomon validate: no CASE given (see gnomon list)\n";
    return 2;
  }
  return validate_one(vm);
}

}  // namespace gnomon::cli
