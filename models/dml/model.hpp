#pragma once
// A DAVE-ML (AIAA S-119) model, parsed once into a flat compiled form and evaluated without
// any XML or string lookups. Templated on the scalar (double, gnomon::AD) so Jacobians through
// tables and MathML are exact.
//
// Public API used by the rest of Gnomon (the implementation may add private members):
//   auto m = dml::Model::load("F16_aero.dml");          // throws dml::LoadError
//   std::size_t ia = m.index("angleOfAttack");         // one-time name lookup, throws if absent
//   std::vector<double> v = m.initial_values<double>(); // inputs and constants at initialValue
//   v[ia] = 5.0; m.evaluate(v);                          // computes every non-input variable
//   double cx = v[m.index("aeroBodyForceCoefficient_X")];
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/scalar.hpp"  // gnomon::AD, the second scalar evaluate() is built for

namespace gnomon::dml {

// One line: "FILE:LINE: problem". Exit status 2 at the command line.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VariableInfo {
  std::string var_id;
  std::string name;
  std::string units;
  std::string description;
  double initial_value = 0.0;
  bool is_input = false;   // no calculation and no function feeds it
  bool is_output = false;  // <isOutput/>
  bool is_std_aiaa = false;
  bool is_state = false;        // <isState/>
  bool is_state_deriv = false;  // <isStateDeriv/>
  // <isInput/>, <isControl/> or <isDisturbance/>: is_input and meant to be fed by the caller
  bool declared_input = false;
  bool is_control = false;      // <isControl/>: a control input (DAVE-ML 2.0)
  bool is_disturbance = false;  // <isDisturbance/>: a disturbance input (DAVE-ML 2.0)
  // minValue/maxValue: DAVE-ML saturation limits, applied whenever the variable is evaluated.
  double min_value = -std::numeric_limits<double>::infinity();
  double max_value = std::numeric_limits<double>::infinity();
  int line = 0;  // of the variableDef, for messages
};

struct Reference {  // fileHeader/reference
  std::string ref_id, author, title, date, accession, href;
};

struct ModificationRecord {  // fileHeader/modificationRecord
  std::string mod_id, ref_id, author, description;
};

struct FileHeader {
  std::string name;
  std::string file_version;
  std::string creation_date;
  std::string description;
  std::vector<std::string> authors;  // "name, org"
  std::vector<Reference> references;
  std::vector<ModificationRecord> modifications;
};

// A <provenance> (or a <provenanceRef> to one) and what it is attached to.
struct Provenance {
  std::string prov_id;
  std::string owner;  // "variable 'x'", "function 'f'", "table 'T'", "checkData", "fileHeader"
  std::string author, creation_date, description;
  std::vector<std::string> document_refs;      // refIDs
  std::vector<std::string> modification_refs;  // modIDs
};

// One quantity a Monte Carlo study may perturb: a variable, or one point of a table.
// name: "MODEL:varID" or "MODEL:tableID[i;j]" (indices from 0, one per dimension; an ungridded
// table has one, its dataPoint), MODEL being the file's stem.
struct UncertainParameter {
  enum class Pdf { kNormal, kUniform };
  // How a sample s becomes the value (DAVE-ML 2.0 uncertainty@effect): additive nominal + s,
  // multiplicative nominal * s, percentage nominal * (1 + s / 100), absolute s.
  enum class Effect { kAdditive, kMultiplicative, kPercentage, kAbsolute };
  std::string name;
  std::string target;              // varID or table id
  std::vector<std::size_t> point;  // empty for a variable
  Pdf pdf = Pdf::kNormal;
  Effect effect = Effect::kAdditive;
  double nominal = 0.0;     // the value in the file (a variable's initialValue; 0 if computed)
  double num_sigmas = 1.0;  // normal: the bounds are this many standard deviations
  // normal: the num_sigmas bound below and above (equal when symmetric), as magnitudes;
  // uniform: the lowest and highest sample.
  double lower = 0.0, upper = 0.0;
  bool symmetric = true;
  std::size_t group = 0;  // index into Model::correlation_groups(): what correlates
  // The sample that leaves the value unchanged: 0 (additive, percentage), 1
  // (multiplicative), the nominal (absolute).
  double neutral_sample() const;
  // The value the model uses for sample s and nominal value v.
  double apply(double v, double s) const;
};

// Correlation between uncertain variables and tables (normalPDF correlatesWith/correlation).
// Every point of a table shares its table's entry: two correlated tables correlate point by
// point.
struct Correlation {
  std::vector<std::string> members;  // "MODEL:varID" or "MODEL:tableID", one per row
  std::vector<double> matrix;        // members^2, row-major, symmetric, unit diagonal, PSD
};

struct TableInfo {
  std::string id;  // gtID, or the function name for an anonymous table
  std::vector<std::size_t> dims;
  std::string output;               // varID the table feeds
  std::vector<std::string> inputs;  // varIDs, one per dimension
  bool ungridded = false;           // then dims holds the point count
};

// One value a check shot compares.
struct CheckMismatch {
  std::string var_id;
  double expected = 0.0;
  double found = 0.0;
  double tol = 0.0;
};

struct CheckShot {
  std::string name;
  bool passed = false;
  // max |found - expected| / tol over the shot's outputs and internal values (infinite for NaN)
  double worst_ratio = 0.0;
  std::string worst_var;
  double worst_deviation = 0.0;  // |found - expected| of worst_var
  double worst_tol = 0.0;
  std::size_t outputs_checked = 0;
  std::size_t internal_checked = 0;
  // The first internal value out of tolerance, in evaluation order (the earliest computed, so
  // the likeliest cause of the others), if any.
  bool internal_failed = false;
  CheckMismatch first_bad_internal;
  bool output_failed = false;
  CheckMismatch first_bad_output;  // in file order
};

class Perturbation;

// Reverse products through a model (adjoint/): an AD evaluation through a Perturbation that has
// a tap gives each variable marked in `seeded` a derivative direction of its own as it is
// computed (where an offset of add_to_variable would go: before its minValue/maxValue), and
// records, for a tabulated variable, the points its lookup read and their weights (value =
// sum of weight * point). A caller holding d(result)/d(direction) then has the derivative by
// every variable and table point the evaluation touched, at the cost of the touched points.
// Seeds are numbered in evaluation order over every evaluation through any perturbation
// sharing the tap; seed k gets direction first_direction + k - window_begin when
// window_begin <= k < window_begin + window_size (an AD value holds few directions: the caller
// repeats the evaluation with the next window), none otherwise. A double evaluation records
// its computed seeded variables and their points too (which points a trajectory reads). Per run,
// never shared between threads; clear() keeps the capacity, so a right-hand side that clears it
// allocates nothing once the vectors have grown.
struct AdjointTap {
  struct Seed {
    std::uint32_t owner = 0;  // the Perturbation's tap owner (a caller's model slot)
    std::uint32_t var = 0;
    std::uint32_t table = 0xffffffffu;  // Model::tables() index of a tabulated variable
    std::uint32_t point_begin = 0;      // into points and weights
    std::uint32_t point_count = 0;
  };
  // Chain mode (the adjoint's backward pass: the Jacobian and the seeds' products in one AD
  // pass). The chain rule at the model's boundary, d(result)/d(seed) = sum over outputs o of
  // d(result)/d(o) d(o)/d(seed), keeps the seeds' directions inside the model: a tapped AD
  // evaluation first runs on a value-only copy of its inputs with one direction per seeded
  // variable (the seeds are recorded there, local direction k - block seed_begin), which gives
  // d(o)/d(seed) for every <isOutput/> variable o (rows, output by output, only for the outputs
  // some seed reaches at this evaluation), then runs as usual without seeds and adds direction
  // `output_direction` (then the next ones) to those outputs, so that the caller's AD result
  // carries d(result)/d(o). A model with more than kMaxDerivatives seeded variables, or
  // outputs past the caller's width, sets `overflow`.
  struct Block {
    std::uint32_t seed_begin = 0, seed_count = 0;  // into seeds
    std::uint32_t direction = 0;                   // of its first output
    std::uint32_t output_count = 0;
    std::uint32_t row_begin = 0;  // into rows: output_count rows of seed_count
  };
  bool recording = false;  // off: the tap neither seeds nor records (the solver's Jacobian passes)
  std::uint32_t first_direction = 0, window_begin = 0, window_size = 0;
  bool chain = false;
  bool overflow = false;
  std::uint32_t output_direction = 0;
  std::vector<Seed> seeds;
  std::vector<std::uint32_t> points;  // flat index in the table, last index fastest
  std::vector<double> weights;
  std::vector<Block> blocks;
  std::vector<double> rows;
  std::vector<AD> scratch;  // the value-only copy of a chained evaluation
  void clear() {
    seeds.clear();
    points.clear();
    weights.clear();
    blocks.clear();
    rows.clear();
    overflow = false;
  }
};

// Forward sensitivities' seeds (sensitivity/tangent.cpp): the offsets an AD pass differentiates
// by, each in a derivative direction of its own. Where the offset goes (a computed variable
// before its minValue/maxValue, an input or constant as it is read), an AD evaluation through a
// Perturbation holding these adds 1 to that direction of the variable or, for a table point, the
// point's interpolation weight at the lookup to the table's output. So one pass whose state
// carries the sensitivities gives J s + df/dp with every branch the model takes shared, which
// differences between offset models cannot give where the state sits on a kink the offset moves
// (a stage's fuel used held at the capacity after burnout). Only directions in [first, first +
// width) are applied, shifted by -first (the caller's slice of parameters), and only while
// `active` (the solver's own Jacobian passes through the same run must not see them).
struct ForwardSeeds {
  struct Seed {
    std::uint32_t var = 0;
    std::uint32_t table = 0xffffffffu;  // Model::tables() index of a table point's table
    std::uint32_t flat = 0;             // the point, last index fastest
    std::uint32_t direction = 0;
  };
  std::vector<Seed> seeds;
  std::vector<std::uint8_t> seeded;  // per variable: some seed names it (or its table's output)
  std::uint32_t first = 0, width = 0;
  bool active = false;
};

class Model {
 public:
  static Model load(const std::string& path);
  // The same for a document already in memory (the fuzz target, tests); `name` stands in for
  // the path in LoadError messages.
  static Model load_from_memory(std::string_view text, const std::string& name);

  const std::string& path() const;
  const FileHeader& header() const;
  const std::vector<VariableInfo>& variables() const;
  const std::vector<TableInfo>& tables() const;

  std::size_t index(std::string_view var_id) const;  // throws std::out_of_range naming the id
  // Point `flat` (last index fastest) of tables()[table] as loaded; std::out_of_range past
  // the table.
  double table_point(std::size_t table, std::size_t flat) const;
  bool has(std::string_view var_id) const;

  template <class T>
  std::vector<T> initial_values() const;

  // values.size() == variables().size(). Reads inputs from `values`, writes every computed
  // variable in dependency order. Allocates nothing for T = double. An input with
  // minValue/maxValue is saturated in place (F16_aero's vt >= 0.1). For AD, every value gets
  // the longest derivative length found among `values`; a value without derivatives counts as
  // a constant.
  template <class T>
  void evaluate(std::vector<T>& values) const;

  // Uncertain parameters, for a caller (the Monte Carlo study) to perturb through a
  // Perturbation; the model itself never changes.
  const std::vector<UncertainParameter>& uncertain_parameters() const;
  const Correlation& correlation() const;
  std::size_t parameter_index(std::string_view name) const;  // throws std::out_of_range
  const std::vector<Provenance>& provenances() const;
  // "F16_aero": the file's stem, the MODEL of parameter names.
  const std::string& model_name() const;

  // Runs every checkData/staticShot in the file.
  std::vector<CheckShot> run_check_cases() const;
  std::size_t check_case_count() const;

  // Indices of the variables flagged <isInput/> (or isControl, isDisturbance) and
  // <isOutput/>, in file order.
  std::vector<std::size_t> declared_inputs() const;
  std::vector<std::size_t> outputs() const;

  // Same as evaluate(values), with the perturbation's samples applied: tables read the
  // perturbation's copy of the data, perturbed variables are changed as they are computed. A
  // perturbed constant takes its perturbed initialValue; a perturbed declared input is
  // overwritten by the perturbed value of what the caller passed, so set inputs before every
  // call. `perturbation` must come from this model.
  template <class T>
  void evaluate(std::vector<T>& values, const Perturbation& perturbation) const;

  // Implementation detail, kept opaque to users.
  struct Impl;

  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;
  ~Model();

 private:
  friend class Perturbation;
  explicit Model(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Per-run state for evaluating a perturbed model: one per thread or Monte Carlo sample. It
// holds a copy of the model's table data (a few hundred KB at most) and one sample per
// uncertain parameter; the Model stays const and shared.
class Perturbation {
 public:
  explicit Perturbation(const Model& model);  // every parameter at its neutral sample
  void set(std::size_t parameter, double sample);
  double sample(std::size_t parameter) const { return samples_.at(parameter); }
  // Adds `delta` to any variable (by index), uncertain or not: a computed variable as it is
  // computed (before its minValue/maxValue), a declared input to what the caller passes, a
  // constant to its value in `start` (the caller's start values, which may carry its own
  // overrides; empty: the file's initialValue). Applied after set()'s sample of the same
  // variable. Offsets of one variable add up.
  void add_to_variable(std::size_t var, double delta, const std::vector<double>& start = {});
  // Adds `delta` to point `flat` (last index fastest, as in dataTable) of Model::tables()[table].
  // Call after set() of the same point, which would overwrite it.
  void add_to_table_point(std::size_t table, std::size_t flat, double delta);
  void reset();  // back to neutral, no offsets
  // AD evaluations through this perturbation seed the variables marked in `seeded` (one flag
  // per variable) and record them in `tap` as `owner`; null: no tap. Both must outlive it.
  void set_tap(AdjointTap* tap, const std::vector<std::uint8_t>* seeded, std::uint32_t owner) {
    tap_ = tap;
    tap_seeded_ = seeded;
    tap_owner_ = owner;
  }
  // AD evaluations through this perturbation add the seeds' directions (ForwardSeeds); null:
  // none. `seeds` must outlive it and have one `seeded` flag per variable.
  void set_forward_seeds(const ForwardSeeds* seeds) { forward_ = seeds; }

 private:
  friend class Model;
  const Model::Impl* impl_;  // the Impl, not the Model: a moved Model keeps its Impl
  std::vector<double> samples_;
  std::vector<double> data_;  // the model's table data with perturbed points applied
  // add_to_variable: per variable, the offset of a computed one (empty while there is none);
  // inputs and constants as (variable, offset) and (variable, absolute value).
  std::vector<double> step_offsets_;
  std::vector<std::pair<std::uint32_t, double>> input_offsets_, constant_values_;
  AdjointTap* tap_ = nullptr;
  const std::vector<std::uint8_t>* tap_seeded_ = nullptr;
  std::uint32_t tap_owner_ = 0;
  const ForwardSeeds* forward_ = nullptr;
};

}  // namespace gnomon::dml
