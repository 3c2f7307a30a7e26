#include <cmath>
#include <stdexcept>

#include "models/dml/impl.hpp"

namespace gnomon::dml {

Model Model::load(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  detail::load_into(*impl, path);
  return Model(std::move(impl));
}

Model Model::load_from_memory(std::string_view text, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  detail::load_into_from_memory(*impl, text, name);
  return Model(std::move(impl));
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

const std::string& Model::path() const {
  return impl_->path;
}
const FileHeader& Model::header() const {
  return impl_->header;
}
const std::vector<VariableInfo>& Model::variables() const {
  return impl_->variables;
}
const std::vector<TableInfo>& Model::tables() const {
  return impl_->tables;
}

std::size_t Model::index(std::string_view var_id) const {
  const auto it = impl_->by_id.find(var_id);
  if (it == impl_->by_id.end()) {
    throw std::out_of_range(impl_->path + ": no variable '" + std::string(var_id) + "'");
  }
  return it->second;
}

double Model::table_point(std::size_t table, std::size_t flat) const {
  return impl_->program.data[detail::table_point_index(*impl_, table, flat)];
}

std::size_t detail::table_point_index(const Model::Impl& m, std::size_t table, std::size_t flat) {
  if (table >= m.tables.size())
    throw std::out_of_range(m.path + ": no table index " + std::to_string(table));
  std::size_t points = 1;
  for (const std::size_t d : m.tables[table].dims) points *= d;
  if (flat >= points) {
    throw std::out_of_range(m.path + ": table '" + m.tables[table].id + "' has " +
                            std::to_string(points) + " points, not " + std::to_string(flat + 1));
  }
  return m.program.tables[table].data_begin + flat;
}

bool Model::has(std::string_view var_id) const {
  return impl_->by_id.contains(var_id);
}

std::vector<std::size_t> Model::declared_inputs() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < impl_->variables.size(); ++i) {
    if (impl_->variables[i].declared_input) out.push_back(i);
  }
  return out;
}

std::vector<std::size_t> Model::outputs() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < impl_->variables.size(); ++i) {
    if (impl_->variables[i].is_output) out.push_back(i);
  }
  return out;
}

std::size_t Model::check_case_count() const {
  return impl_->shots.size();
}

namespace {

// |found - expected| / tol, infinite when either is NaN so that NaN always fails.
double ratio_of(double found, double expected, double tol) {
  const double deviation = std::abs(found - expected);
  return deviation <= tol ? deviation / tol : (std::isnan(deviation) ? INFINITY : deviation / tol);
}

}  // namespace

std::vector<CheckShot> Model::run_check_cases() const {
  std::vector<CheckShot> results;
  for (const detail::StaticShot& shot : impl_->shots) {
    std::vector<double> v = initial_values<double>();
    for (const detail::ShotInput& in : shot.inputs) v[in.var] = in.value;
    evaluate(v);
    CheckShot r;
    r.name = shot.name;
    r.passed = true;
    const auto compare = [&](const detail::ShotOutput& out, bool& failed, CheckMismatch& first) {
      const double found = v[out.var];
      const double ratio = ratio_of(found, out.expected, out.tol);
      const std::string& id = impl_->variables[out.var].var_id;
      if (!(std::abs(found - out.expected) <= out.tol)) {
        r.passed = false;
        if (!failed) first = {id, out.expected, found, out.tol};
        failed = true;
      }
      if (r.worst_var.empty() || ratio > r.worst_ratio) {
        r.worst_ratio = ratio;
        r.worst_var = id;
        r.worst_deviation = std::abs(found - out.expected);
        r.worst_tol = out.tol;
      }
    };
    for (const detail::ShotOutput& out : shot.internals) {
      compare(out, r.internal_failed, r.first_bad_internal);
    }
    for (const detail::ShotOutput& out : shot.outputs) {
      compare(out, r.output_failed, r.first_bad_output);
    }
    r.internal_checked = shot.internals.size();
    r.outputs_checked = shot.outputs.size();
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace gnomon::dml
