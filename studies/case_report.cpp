#include "studies/case_report.hpp"

#include "scenario/validate_case.hpp"

namespace gnomon::harness {

CaseReport run_case_report(const std::string& id, const TrajectoryUse& use) {
  CaseReport out;
  out.id = id;
  try {
    simulator::Scenario c = runner::load_case(id);
    out.title = c.title;
    out.solver = solvers::method_name(c.solver.method);
    out.rtol = c.solver.rtol;
    out.atol = c.solver.atol;
    const auto parts = runner::participants(c.reference_id);
    const validation::Table ours = runner::run_to_table(c, &out.summary);
    out.report = validation::compare(c.reference_id, ours, parts);
    out.ran = true;
    if (!use) return out;
    try {
      use(out, ours, parts);
    } catch (const std::exception& e) {
      out.plot_error = e.what();
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

ExampleReport run_example_report(const std::string& id, const ExampleTrajectoryUse& use) {
  ExampleReport out;
  out.id = id;
  try {
    const simulator::Scenario c = runner::load_case(id);
    out.title = c.title;
    out.solver = solvers::method_name(c.solver.method);
    out.rtol = c.solver.rtol;
    out.atol = c.solver.atol;
    const validation::Table ours = runner::run_to_table(c, &out.summary);
    out.ran = true;
    if (!use) return out;
    try {
      use(out, ours);
    } catch (const std::exception& e) {
      out.plot_error = e.what();
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace gnomon::harness
