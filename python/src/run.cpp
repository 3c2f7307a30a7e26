// gnomon.run(): the scenario run with the GIL released, rows converted to NASA's units the way
// `gnomon run --units nasa` converts them (simulator/output_columns.hpp).
#include "python/src/bindings.hpp"
#include "simulator/output_columns.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::python {

std::shared_ptr<Result> run_case(const Case& c) {
  const simulator::Scenario& s = *c.scenario;
  auto r = std::make_shared<Result>();
  r->case_id = s.id;
  r->columns = runner::column_names(runner::UnitSystem::nasa, s.vehicle->extra_column_names());
  r->solver = solvers::method_name(s.solver.method);
  r->rtol = s.solver.rtol;
  r->atol = s.solver.atol;
  const std::size_t n = r->columns.size();
  std::vector<double> factor(n);
  for (std::size_t i = 0; i < n; ++i)
    factor[i] = runner::to_output_units(i, runner::UnitSystem::nasa);
  // The row count is known from the end time unless a stop condition ends the run early.
  r->values.reserve(n * (static_cast<std::size_t>(s.end_time_s / s.output_interval_s) + 2));
  std::string failure;
  {
    py::gil_scoped_release release;
    try {
      r->summary = simulator::run(s, [&](std::span<const double> row) {
        for (std::size_t i = 0; i < row.size(); ++i) r->values.push_back(row[i] * factor[i]);
        ++r->rows;
      });
    } catch (const solvers::SolverError& e) {
      failure = e.what();
    }
  }
  if (!failure.empty()) {
    r->complete = false;
    raise_solver_error(s.id + ": " + failure, py::cast(r));
  }
  return r;
}

void register_run(py::module_& m) {
  m.def(
      "run", [](const Case& c) { return run_case(c); }, py::arg("case"),
      "run(case) -> Result\n\n"
      "Runs the case from t = 0 to its end time (or a [stop] condition) and returns every\n"
      "output row in NASA's columns and units, as `gnomon run CASE --units nasa` writes them.\n"
      "The GIL is released while the solver runs, so threads can run cases at once. A solver\n"
      "failure raises gnomon.SolverError with the rows so far as .partial.");
}

}  // namespace gnomon::python
