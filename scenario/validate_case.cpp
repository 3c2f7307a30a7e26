#include "scenario/validate_case.hpp"

#include "simulator/output_columns.hpp"
#include "validation/reference.hpp"

namespace gnomon::runner {

validation::Table run_to_table(const simulator::Scenario& c, simulator::RunSummary* summary,
                               const std::function<void()>& on_row) {
  validation::Table t;
  t.source = "gnomon " + c.id + " (" + solvers::method_name(c.solver.method) + ")";
  t.names = column_names(UnitSystem::nasa, c.vehicle->extra_column_names());
  t.columns.resize(t.names.size());
  auto s = simulator::run(c, [&](std::span<const double> row) {
    if (on_row) on_row();
    for (std::size_t i = 0; i < row.size(); ++i) {
      t.columns[i].push_back(row[i] * to_output_units(i, UnitSystem::nasa));
    }
  });
  if (summary) *summary = s;
  return t;
}

std::vector<validation::Table> participants(const std::string& reference_id) {
  std::vector<validation::Table> out;
  for (const auto& f : validation::participant_files(reference_id)) {
    out.push_back(validation::read_csv(f));
  }
  return out;
}

validation::Report validate_case(const simulator::Scenario& c, const std::string& reference_id) {
  const std::string ref = reference_id.empty() ? c.reference_id : reference_id;
  const auto parts = participants(ref);
  return validation::compare(ref, run_to_table(c), parts);
}

}  // namespace gnomon::runner
