#include "models/vehicles/dml_port.hpp"

#include <stdexcept>

#include "models/vehicles/dml_units.hpp"

namespace gnomon::models {

std::optional<std::size_t> find_variable(const dml::Model& model, std::string_view name) {
  const auto& vars = model.variables();
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < vars.size(); ++i) {
      if ((pass == 0 ? vars[i].name : vars[i].var_id) == name) return i;
    }
  }
  return std::nullopt;
}

std::optional<DmlPort> find_port(const dml::Model& model, std::string_view name) {
  const auto i = find_variable(model, name);
  if (!i) return std::nullopt;
  const auto& v = model.variables()[*i];
  try {
    return DmlPort{*i, si_factor(v.units)};
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(model.path() + ": variable " + v.var_id + ": " + e.what());
  }
}

DmlPort require_port(const dml::Model& model, std::string_view name) {
  auto p = find_port(model, name);
  if (!p) {
    throw std::runtime_error(model.path() + ": model has no variable \"" + std::string(name) +
                             "\"");
  }
  return *p;
}

void override_constant(const dml::Model& model, std::vector<double>& values, const std::string& var,
                       double value) {
  auto p = find_port(model, var);
  if (!p) {
    throw std::runtime_error(model.path() + ": cannot override \"" + var + "\": no such variable");
  }
  if (!model.variables()[p->index].is_input) {
    throw std::runtime_error(model.path() + ": cannot override \"" + var +
                             "\": it is computed by the model");
  }
  values[p->index] = value;
}

}  // namespace gnomon::models
