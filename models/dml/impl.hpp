#pragma once
// Model::Impl: what a loaded file becomes. Shared by the loader, the evaluator and the check
// runner; not part of the public API.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "models/dml/model.hpp"
#include "models/dml/program.hpp"

namespace gnomon::dml {

namespace detail {

struct ShotInput {
  std::uint32_t var = 0;
  double value = 0.0;
};

struct ShotOutput {
  std::uint32_t var = 0;
  double expected = 0.0;
  double tol = 0.0;
};

struct StaticShot {
  std::string name;
  std::vector<ShotInput> inputs;
  std::vector<ShotOutput> outputs;
  std::vector<ShotOutput> internals;  // sorted by evaluation order
};

}  // namespace detail

struct Model::Impl {
  std::string path;
  FileHeader header;
  std::vector<VariableInfo> variables;
  std::vector<TableInfo> tables;
  std::map<std::string, std::size_t, std::less<>> by_id;
  detail::Program program;
  std::vector<detail::StaticShot> shots;
  std::vector<std::uint32_t> eval_rank;
  std::string model_name;
  std::vector<UncertainParameter> parameters;
  std::map<std::string, std::size_t, std::less<>> parameter_by_name;
  Correlation correlation;
  std::vector<Provenance> provenances;
  // Per parameter: the variable it perturbs (kNone for a table point) or the data index.
  std::vector<std::uint32_t> parameter_var;
  std::vector<std::uint32_t> parameter_data;
  // Per variable: its parameter, or kNone.
  std::vector<std::uint32_t> var_parameter;  // per variable: inputs 0, then 1 + step index
};

namespace detail {
// The index in the program's data of point `flat` of table `table` (Model::tables()); throws
// std::out_of_range naming the file past the tables or the table's points.
std::size_t table_point_index(const Model::Impl& m, std::size_t table, std::size_t flat);

// Reads, checks and compiles one DAVE-ML file; throws LoadError.
void load_into(Model::Impl& impl, const std::string& path);
void load_into_from_memory(Model::Impl& impl, std::string_view text, const std::string& name);
}  // namespace detail

}  // namespace gnomon::dml
