#include "scenario/dml_parameters.hpp"

#include <memory>
#include <stdexcept>

#include "scenario/case_file.hpp"

namespace gnomon::runner {
namespace {

std::string model_list(const models::Vehicle& vehicle) {
  std::string list;
  for (const auto& ref : vehicle.dml_models()) {
    list += (list.empty() ? "" : ", ") + ref.model->model_name();
  }
  return list.empty() ? "none" : list;
}

// "3;1" -> {3, 1}; false if it is not a list of non-negative integers.
bool parse_indices(const std::string& text, std::vector<std::size_t>& out) {
  out.clear();
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find(';', pos);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(pos, end - pos);
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos ||
        part.size() > 9) {
      return false;
    }
    out.push_back(static_cast<std::size_t>(std::stoul(part)));
    pos = end + 1;
  }
  return true;
}

std::size_t variable_index(const dml::Model& m, const std::string& id) {
  if (m.has(id)) return m.index(id);
  const auto& vars = m.variables();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].name == id) return i;
  }
  return vars.size();
}

DmlTarget table_point(const dml::Model& m, const std::string& name, const std::string& id,
                      const std::string& indices) {
  const auto& tables = m.tables();
  std::size_t t = 0;
  while (t < tables.size() && tables[t].id != id) ++t;
  if (t == tables.size()) {
    throw std::invalid_argument(name + ": " + m.path() + " has no table '" + id + "'");
  }
  const auto& dims = tables[t].dims;
  std::vector<std::size_t> point;
  if (!parse_indices(indices, point) || point.size() != dims.size()) {
    throw std::invalid_argument(name + ": table '" + id + "' has " + std::to_string(dims.size()) +
                                " dimension(s); give one index from 0 per dimension, separated "
                                "by ';'");
  }
  DmlTarget target;
  target.kind = DmlTarget::Kind::table_point;
  target.index = t;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (point[k] >= dims[k]) {
      throw std::invalid_argument(name + ": index " + std::to_string(point[k]) + " is beyond " +
                                  "dimension " + std::to_string(k + 1) + " of table '" + id +
                                  "' (" + std::to_string(dims[k]) + " points)");
    }
    target.flat = target.flat * dims[k] + point[k];
  }
  return target;
}

}  // namespace

bool is_dml_parameter(const std::string& name) {
  return name.find(':') != std::string::npos;
}

double offset_base_value(const models::Vehicle& vehicle, const DmlTarget& target) {
  if (target.kind == DmlTarget::Kind::uncertain) return 0.0;  // a sample, not an offset
  const models::DmlModelRef ref = vehicle.dml_models().at(target.slot);
  if (target.kind == DmlTarget::Kind::table_point) {
    return ref.model->table_point(target.index, target.flat);
  }
  const dml::VariableInfo& info = ref.model->variables().at(target.index);
  if (!ref.start || target.index >= ref.start->size()) return info.initial_value;
  if (info.is_input) return (*ref.start)[target.index];
  // A calculated variable (a fuel capacity as ignition minus burnout mass): the offset adds to
  // what the model computes, here from its start values.
  std::vector<double> values = *ref.start;
  ref.model->evaluate(values);
  return values[target.index];
}

DmlTarget find_dml_parameter(const models::Vehicle& vehicle, const std::string& name) {
  const auto colon = name.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == name.size()) {
    throw std::invalid_argument(name + ": not a DAVE-ML parameter MODEL:ID");
  }
  const std::string model_name = name.substr(0, colon);
  const auto refs = vehicle.dml_models();
  std::size_t slot = 0;
  while (slot < refs.size() && refs[slot].model->model_name() != model_name) ++slot;
  if (slot == refs.size()) {
    throw std::invalid_argument(name + ": vehicle " + vehicle.name() + " has no DAVE-ML model '" +
                                model_name +
                                "' that runs can perturb (models: " + model_list(vehicle) + ")");
  }
  const dml::Model& m = *refs[slot].model;
  std::string id = name.substr(colon + 1);
  const auto bracket = id.find('[');
  DmlTarget target;
  if (bracket != std::string::npos) {
    if (id.back() != ']' || bracket == 0) {
      throw std::invalid_argument(name + ": a table point is MODEL:TABLE[i;j]");
    }
    target = table_point(m, name, id.substr(0, bracket),
                         id.substr(bracket + 1, id.size() - bracket - 2));
  } else {
    const std::size_t var = variable_index(m, id);
    if (var == m.variables().size()) {
      throw std::invalid_argument(name + ": " + m.path() + " has no variable '" + id + "'");
    }
    target.kind = DmlTarget::Kind::variable;
    target.index = var;
    id = m.variables()[var].var_id;
  }
  target.slot = slot;
  // An uncertain variable or table point takes its sample rather than an offset.
  std::string canonical = model_name + ":" + id;
  if (target.kind == DmlTarget::Kind::table_point) {
    canonical = name;
  }
  const auto& params = m.uncertain_parameters();
  for (std::size_t k = 0; k < params.size(); ++k) {
    if (params[k].name == canonical) {
      target.kind = DmlTarget::Kind::uncertain;
      target.index = k;
      target.uncertain = &params[k];
    }
  }
  return target;
}

models::Perturbations with_offset(const models::Vehicle& vehicle, const models::Perturbations& base,
                                  const DmlTarget& target, double offset) {
  const auto refs = vehicle.dml_models();
  models::Perturbations out = base;
  out.resize(refs.size());
  const auto& was = out.at(target.slot);
  auto p = was ? std::make_shared<dml::Perturbation>(*was)
               : std::make_shared<dml::Perturbation>(*refs[target.slot].model);
  if (target.kind == DmlTarget::Kind::table_point) {
    p->add_to_table_point(target.index, target.flat, offset);
  } else if (target.kind == DmlTarget::Kind::variable) {
    p->add_to_variable(target.index, offset, *refs[target.slot].start);
  } else {
    throw std::invalid_argument("an uncertain parameter takes a sample, not an offset");
  }
  out[target.slot] = std::move(p);
  return out;
}

models::Perturbations make_perturbations(const models::Vehicle& vehicle,
                                         const std::vector<DmlSetting>& settings) {
  const auto refs = vehicle.dml_models();
  std::vector<std::shared_ptr<dml::Perturbation>> out(refs.size());
  std::vector<std::pair<DmlTarget, double>> targets;
  for (const DmlSetting& s : settings) {
    targets.emplace_back(find_dml_parameter(vehicle, s.parameter), s.value);
  }
  const auto of = [&](std::size_t slot) -> dml::Perturbation& {
    if (!out[slot]) out[slot] = std::make_shared<dml::Perturbation>(*refs[slot].model);
    return *out[slot];
  };
  // Samples first: set() writes a table point afresh, an offset adds to it.
  for (const auto& [t, value] : targets) {
    if (t.kind == DmlTarget::Kind::uncertain) of(t.slot).set(t.index, value);
  }
  for (const auto& [t, value] : targets) {
    if (t.kind == DmlTarget::Kind::variable) {
      of(t.slot).add_to_variable(t.index, value, *refs[t.slot].start);
    } else if (t.kind == DmlTarget::Kind::table_point) {
      of(t.slot).add_to_table_point(t.index, t.flat, value);
    }
  }
  return models::Perturbations(out.begin(), out.end());
}

}  // namespace gnomon::runner
