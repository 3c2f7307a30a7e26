#include "sensitivity/run.hpp"

#include <chrono>

#include "sensitivity/tangent.hpp"

namespace gnomon::sensitivity {

SensitivitySummary run(const Problem& problem, const SensitivitySink& sink) {
  const auto start = std::chrono::steady_clock::now();
  const simulator::Scenario& sc = problem.nominal;
  const models::Vehicle& vehicle = *sc.vehicle;
  models::VehicleRunState state =
      vehicle.make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const std::vector<double> y0 = simulator::initial_state(sc);
  Tangent tangent(problem, state);
  tangent.attach(state);
  const simulator::SensitivityRun sens = tangent.make_run(y0);
  const std::size_t columns = simulator::num_output_columns(vehicle);
  std::vector<double> row(columns), d_row(columns * problem.parameters.size()), ydot;
  SensitivitySummary summary;
  summary.run.result = simulator::run_states(
      sc, 0.0, y0, state,
      [&](double t, std::span<const double> y, const models::VehicleRunState& run_state) {
        simulator::output_row(sc.environment, vehicle, run_state, t, y, row, ydot);
        tangent.row_derivatives(t, y, d_row);
        sink(row, d_row);
        ++summary.run.rows;
      },
      &sens);
  for (const auto& [name, d] : tangent.event_time_derivatives()) {
    summary.event_time_derivatives.emplace_back(name, d);
  }
  summary.run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::vector<std::string> column_names(const Problem& problem, runner::UnitSystem units) {
  const std::vector<std::string> base =
      runner::column_names(units, problem.nominal.vehicle->extra_column_names());
  std::vector<std::string> out;
  for (const std::string& c : base) {
    out.push_back(c);
    for (const Parameter& p : problem.parameters) out.push_back("d(" + c + ")/d(" + p.name + ")");
  }
  return out;
}

void output_row(const Problem& problem, runner::UnitSystem units, std::span<const double> row_si,
                std::span<const double> d_row_si, std::span<double> out) {
  const std::size_t np = problem.parameters.size();
  const std::size_t columns = row_si.size();
  std::size_t i = 0;
  for (std::size_t c = 0; c < columns; ++c) {
    const double f = runner::to_output_units(c, units);
    out[i++] = row_si[c] * f;
    for (std::size_t j = 0; j < np; ++j) out[i++] = d_row_si[j * columns + c] * f;
  }
}

Table run_table(const Problem& problem, runner::UnitSystem units) {
  Table t;
  t.names = column_names(problem, units);
  run(problem, [&](std::span<const double> row, std::span<const double> d_row) {
    std::vector<double> out(t.names.size());
    output_row(problem, units, row, d_row, out);
    t.rows.push_back(std::move(out));
  });
  return t;
}

}  // namespace gnomon::sensitivity
