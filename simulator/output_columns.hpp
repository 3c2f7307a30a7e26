#pragma once
// The output columns: NASA's names, order and units by default, SI on request. Values are
// computed in SI from the same snapshot the equations of motion used, and converted only here.
#include <span>
#include <string>
#include <vector>

#include "models/eom/rigid_body.hpp"

namespace gnomon::runner {

enum class UnitSystem { nasa, si };

struct ColumnDef {
  std::string nasa_name;
  std::string si_name;
  double si_per_nasa;  // SI value = NASA value * si_per_nasa
};

// NASA's columns, in NASA's order (time first).
const std::vector<ColumnDef>& nasa_columns();

// Fills `si_values` (nasa_columns().size() entries) from the snapshot at time t.
void fill_nasa_columns(double t, const eom::Snapshot<double>& s, std::span<double> si_values);

// Column names in the chosen units for the NASA columns followed by the vehicle's extras.
std::vector<std::string> column_names(UnitSystem units, const std::vector<std::string>& extra_si);

// The factor that converts an SI value of column i to the chosen units (extras stay SI).
double to_output_units(std::size_t column, UnitSystem units);

}  // namespace gnomon::runner
