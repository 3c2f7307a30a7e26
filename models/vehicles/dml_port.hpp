#pragma once
// One-time binding of a DAVE-ML variable, found by its AIAA standard name (or varID), to its
// index in the compiled model and the factor that converts its units to SI. After binding, the
// right-hand side reads and writes by index only.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/dml/model.hpp"

namespace gnomon::models {

struct DmlPort {
  std::size_t index = 0;
  double si_factor = 1.0;  // SI = model value * si_factor

  template <class T>
  T si(const std::vector<T>& values) const {
    return values[index] * si_factor;
  }
  template <class T>
  void set_si(std::vector<T>& values, const T& x_si) const {
    values[index] = x_si / si_factor;
  }
};

// The index of a variable by its name attribute first (AIAA standard names), then by varID.
// Needs nothing of its units: an override in the model's own units is found here.
std::optional<std::size_t> find_variable(const dml::Model& model, std::string_view name);

// As find_variable, with the factor to SI; a variable whose units have no known conversion is
// an error naming the model file, the variable and the units.
std::optional<DmlPort> find_port(const dml::Model& model, std::string_view name);
// As find_port, but a missing variable is an error naming the model file and the variable.
DmlPort require_port(const dml::Model& model, std::string_view name);

// Sets a constant (a variable no calculation feeds) to a value in the model's own units, before
// any evaluation; the case file's inline overrides go through here.
void override_constant(const dml::Model& model, std::vector<double>& values, const std::string& var,
                       double value);

}  // namespace gnomon::models
