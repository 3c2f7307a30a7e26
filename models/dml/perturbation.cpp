#include <stdexcept>

#include "models/dml/impl.hpp"

namespace gnomon::dml {

double UncertainParameter::neutral_sample() const {
  switch (effect) {
    case Effect::kMultiplicative:
      return 1.0;
    case Effect::kAbsolute:
      return nominal;
    case Effect::kAdditive:
    case Effect::kPercentage:
      break;
  }
  return 0.0;
}

double UncertainParameter::apply(double v, double s) const {
  switch (effect) {
    case Effect::kAdditive:
      return v + s;
    case Effect::kMultiplicative:
      return v * s;
    case Effect::kPercentage:
      return v * (1.0 + s / 100.0);
    case Effect::kAbsolute:
      return s;
  }
  return v;
}

Perturbation::Perturbation(const Model& model) : impl_(model.impl_.get()) {
  const auto& params = impl_->parameters;
  samples_.reserve(params.size());
  for (const UncertainParameter& p : params) samples_.push_back(p.neutral_sample());
  data_ = impl_->program.data;
}

void Perturbation::set(std::size_t parameter, double sample) {
  const UncertainParameter& p = impl_->parameters.at(parameter);
  samples_[parameter] = sample;
  const std::uint32_t at = impl_->parameter_data[parameter];
  if (at != detail::kNone) data_[at] = p.apply(impl_->program.data[at], sample);
}

void Perturbation::add_to_variable(std::size_t var, double delta,
                                   const std::vector<double>& start) {
  const auto& vars = impl_->variables;
  if (var >= vars.size())
    throw std::out_of_range(impl_->path + ": no variable index " + std::to_string(var));
  const VariableInfo& v = vars[var];
  const auto at = static_cast<std::uint32_t>(var);
  if (!v.is_input) {
    if (step_offsets_.empty()) step_offsets_.assign(vars.size(), 0.0);
    step_offsets_[var] += delta;
  } else if (v.declared_input) {
    input_offsets_.emplace_back(at, delta);
  } else {
    for (auto& [i, value] : constant_values_) {
      if (i == at) {
        value += delta;
        return;
      }
    }
    const double base = start.size() == vars.size() ? start[var] : v.initial_value;
    constant_values_.emplace_back(at, base + delta);
  }
}

void Perturbation::add_to_table_point(std::size_t table, std::size_t flat, double delta) {
  data_[detail::table_point_index(*impl_, table, flat)] += delta;
}

void Perturbation::reset() {
  const auto& params = impl_->parameters;
  for (std::size_t i = 0; i < params.size(); ++i) samples_[i] = params[i].neutral_sample();
  data_ = impl_->program.data;
  step_offsets_.clear();
  input_offsets_.clear();
  constant_values_.clear();
}

const std::vector<UncertainParameter>& Model::uncertain_parameters() const {
  return impl_->parameters;
}
const Correlation& Model::correlation() const {
  return impl_->correlation;
}
const std::vector<Provenance>& Model::provenances() const {
  return impl_->provenances;
}
const std::string& Model::model_name() const {
  return impl_->model_name;
}
std::size_t Model::parameter_index(std::string_view name) const {
  const auto it = impl_->parameter_by_name.find(name);
  if (it == impl_->parameter_by_name.end()) {
    throw std::out_of_range(impl_->path + ": no uncertain parameter '" + std::string(name) + "'");
  }
  return it->second;
}

}  // namespace gnomon::dml
