// Reads a DAVE-ML file into Model::Impl: variables, breakpoints, gridded tables, functions and
// check data, then compiles calculations and orders every step by dependency.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models/dml/impl.hpp"
#include "models/dml/mathml.hpp"
#include "models/dml/scatter_build.hpp"
#include "models/dml/spline.hpp"
#include "models/dml/uncertainty.hpp"

#include <Eigen/Dense>
#include <filesystem>
#include "models/dml/xml.hpp"

namespace gnomon::dml::detail {

namespace {

constexpr std::uint32_t kMaxAxes = 32;  // interpolate() walks 2^n corners with a fixed buffer

struct Breakpoints {
  std::vector<double> values;
  int line = 0;
};

struct Grid {
  std::string id;
  std::vector<std::string> bp_ids;
  std::vector<double> data;
  const xmlNode* node = nullptr;
  std::uint32_t data_begin = 0;
  bool stored = false;
};

// A table's <uncertainty>, read once the table's data is placed.
struct TableUncertainty {
  std::string id;
  const xmlNode* node = nullptr;
  std::uint32_t data_begin = 0;
  std::vector<std::size_t> dims;  // gridded: breakpoint counts; ungridded: {point count}
};

// An ungridded table: each dataPoint holds the independent values, then the dependent one.
struct Scattered {
  std::string id;
  std::vector<std::vector<double>> rows;
  const xmlNode* node = nullptr;
  std::uint32_t dim = 0;
  std::uint32_t scatter = 0;
  std::uint32_t data_begin = 0;
  bool stored = false;
};

// What feeds a variable, for dependency ordering.
struct Source {
  enum Kind { kNone, kCalculation, kFunction } kind = kNone;
  const xmlNode* node = nullptr;  // <math> or <function>
  std::vector<std::uint32_t> deps;
  int line = 0;
  std::uint32_t step_begin = 0, step_end = 0;  // ops range, or table index in step_begin
  std::uint32_t depth = 0;
};

class Loader {
 public:
  Loader(Model::Impl& impl, const std::string& path) : m_(impl), report_(path) { m_.path = path; }

  // `text`, when given, is the document itself and `path` only names it.
  void run(const std::string_view* text = nullptr) {
    m_.model_name = std::filesystem::path(report_.path()).stem().string();
    doc_ = text ? parse_xml_memory(*text, report_.path()) : parse_xml_file(report_.path());
    const xmlNode* root = xmlDocGetRootElement(doc_.get());
    if (!root || !is(root, "DAVEfunc")) {
      report_.fail(root, "the root element must be <DAVEfunc>");
    }
    std::vector<const xmlNode*> functions, checks;
    for (const xmlNode* c = first_element(root); c; c = next_element(c)) {
      const std::string_view name = local_name(c);
      if (name == "fileHeader") {
        read_header(c);
      } else if (name == "variableDef") {
        read_variable(c);
      } else if (name == "breakpointDef") {
        read_breakpoints(c);
      } else if (name == "griddedTableDef") {
        read_grid(c, true);
      } else if (name == "function") {
        functions.push_back(c);
      } else if (name == "checkData") {
        checks.push_back(c);
      } else if (name == "ungriddedTableDef") {
        read_scattered(c, true);
      } else {
        report_.fail(c, "unsupported DAVE-ML element <" + std::string(name) + ">");
      }
    }
    sources_.resize(m_.variables.size());
    for (const xmlNode* f : functions) read_function(f);
    compile_calculations();
    order_steps();
    assign_bracket_slots(m_.program);
    m_.eval_rank.assign(m_.variables.size(), 0);
    for (std::size_t k = 0; k < m_.program.steps.size(); ++k) {
      if (m_.program.steps[k].kind != StepKind::kLimit) {
        m_.eval_rank[m_.program.steps[k].target] = static_cast<std::uint32_t>(k + 1);
      }
    }
    for (const xmlNode* c : checks) {
      collect_provenance(c, "checkData");
      read_checks(c);
    }
    resolve_provenance_refs();
    read_uncertainties();
  }

  // <provenance> and <provenanceRef> directly under `node`.
  void collect_provenance(const xmlNode* node, const std::string& owner) {
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      if (is(c, "provenance")) {
        Provenance p;
        p.owner = owner;
        p.prov_id = trimmed(attribute(c, "provID").value_or(""));
        for (const xmlNode* k = first_element(c); k; k = next_element(k)) {
          const std::string_view name = local_name(k);
          if (name == "author") {
            p.author = author_text(k);
          } else if (name == "creationDate" || name == "functionCreationDate" ||
                     name == "fileCreationDate") {
            p.creation_date = trimmed(attribute(k, "date").value_or(""));
          } else if (name == "documentRef") {
            p.document_refs.push_back(
                trimmed(attribute(k, "refID").value_or(attribute(k, "docID").value_or(""))));
          } else if (name == "modificationRef") {
            p.modification_refs.push_back(trimmed(attribute(k, "modID").value_or("")));
          } else if (name == "description") {
            p.description = trimmed(own_text(k));
          }
        }
        if (!p.prov_id.empty()) {
          if (!provenance_ids_.emplace(p.prov_id, m_.provenances.size()).second) {
            report_.fail(c, "provenance '" + p.prov_id + "' is defined twice");
          }
        }
        m_.provenances.push_back(std::move(p));
      } else if (is(c, "provenanceRef")) {
        provenance_refs_.push_back({report_.required_attribute(c, "provID"), owner, line_of(c)});
      }
    }
  }

  void resolve_provenance_refs() {
    for (const auto& [id, owner, line] : provenance_refs_) {
      const auto it = provenance_ids_.find(id);
      if (it == provenance_ids_.end()) {
        report_.fail(line,
                     "provenanceRef of " + owner + " names undefined provenance '" + id + "'");
      }
      Provenance copy = m_.provenances[it->second];
      copy.owner = owner;
      m_.provenances.push_back(std::move(copy));
    }
  }

  static std::string author_text(const xmlNode* a) {
    std::string text = trimmed(attribute(a, "name").value_or(""));
    const std::string org = trimmed(attribute(a, "org").value_or(""));
    if (!org.empty()) text += (text.empty() ? "" : ", ") + org;
    return text;
  }

  // The entity (uncertain variable or table) `id` names, for correlations.
  std::optional<std::size_t> entity(const std::string& id) const {
    const auto it = entity_index_.find(id);
    if (it == entity_index_.end()) return std::nullopt;
    return it->second;
  }

  void add_parameter(UncertainParameter p, std::uint32_t var, std::uint32_t data, int line) {
    if (!m_.parameter_by_name.emplace(p.name, m_.parameters.size()).second) {
      report_.fail(line, "uncertain parameter '" + p.name + "' is defined twice");
    }
    m_.parameters.push_back(std::move(p));
    m_.parameter_var.push_back(var);
    m_.parameter_data.push_back(data);
  }

  void read_uncertainties() {
    const std::function<double(const std::string&, const xmlNode*)> constant =
        [&](const std::string& id, const xmlNode* where) { return bound_constant(id, where); };
    m_.var_parameter.assign(m_.variables.size(), kNone);
    std::vector<std::pair<UncertaintySpec, std::size_t>> specs;  // with entity index
    const std::string prefix = m_.model_name + ":";
    for (std::size_t i = 0; i < m_.variables.size(); ++i) {
      if (!uncertainty_nodes_[i]) continue;
      UncertaintySpec u = read_uncertainty(uncertainty_nodes_[i], report_, constant);
      const std::size_t e = add_variable_uncertainty(i, u, prefix);
      specs.emplace_back(std::move(u), e);
    }
    for (const TableUncertainty& t : table_uncertainties_) {
      UncertaintySpec u = read_uncertainty(t.node, report_, constant);
      const std::size_t e = add_table_uncertainty(t, u, prefix);
      specs.emplace_back(std::move(u), e);
    }
    build_correlation(specs);
  }

  // The value of constant variable `id`, which a <variableRef> in <bounds> names.
  double bound_constant(const std::string& id, const xmlNode* where) {
    const std::uint32_t v = variable(id, where, "uncertainty bounds");
    if (sources_[v].kind != Source::kNone || m_.variables[v].declared_input) {
      report_.fail(where, "uncertainty bounds from '" + id + "' need a constant variable");
    }
    return m_.variables[v].initial_value;
  }

  // Variable i's one parameter; returns its entity index.
  std::size_t add_variable_uncertainty(std::size_t i, const UncertaintySpec& u,
                                       const std::string& prefix) {
    const std::size_t e = m_.correlation.members.size();
    m_.correlation.members.push_back(prefix + m_.variables[i].var_id);
    entity_index_[m_.variables[i].var_id] = e;
    UncertainParameter p;
    p.name = prefix + m_.variables[i].var_id;
    p.target = m_.variables[i].var_id;
    p.pdf = u.pdf;
    p.effect = u.effect;
    p.num_sigmas = u.num_sigmas;
    p.nominal = m_.variables[i].initial_value;
    p.group = e;
    std::vector<double> b;
    for (const auto& bound : u.bounds) {
      if (bound.size() != 1) report_.fail(u.bound_lines[0], "a variable's bounds are one value");
      b.push_back(bound[0]);
    }
    set_bounds(p, b, report_, u.bound_lines[0]);
    m_.var_parameter[i] = static_cast<std::uint32_t>(m_.parameters.size());
    add_parameter(std::move(p), static_cast<std::uint32_t>(i), kNone, u.line);
    return e;
  }

  // One parameter per point of table t; returns the table's entity index.
  std::size_t add_table_uncertainty(const TableUncertainty& t, const UncertaintySpec& u,
                                    const std::string& prefix) {
    const std::size_t e = m_.correlation.members.size();
    m_.correlation.members.push_back(prefix + t.id);
    if (entity_index_.count(t.id)) {
      report_.fail(t.node, "table '" + t.id + "' has the same id as an uncertain variable");
    }
    entity_index_[t.id] = e;
    std::size_t points = 1;
    for (const std::size_t d : t.dims) points *= d;
    for (std::size_t k = 0; k < u.bounds.size(); ++k) {
      if (u.bounds[k].size() != 1 && u.bounds[k].size() != points) {
        report_.fail(u.bound_lines[k],
                     "bounds of table '" + t.id + "' have " + std::to_string(u.bounds[k].size()) +
                         " values; give one, or one per point (" + std::to_string(points) + ")");
      }
    }
    for (std::size_t flat = 0; flat < points; ++flat) {
      UncertainParameter p = table_point_parameter(t, u, flat, prefix);
      p.group = e;
      std::vector<double> b;
      for (const auto& bound : u.bounds) b.push_back(bound.size() == 1 ? bound[0] : bound[flat]);
      set_bounds(p, b, report_, u.bound_lines[0]);
      add_parameter(std::move(p), kNone, static_cast<std::uint32_t>(t.data_begin + flat), u.line);
    }
    return e;
  }

  // The parameter of point `flat` (row-major, the last index fastest) of table t, bounds unset.
  UncertainParameter table_point_parameter(const TableUncertainty& t, const UncertaintySpec& u,
                                           std::size_t flat, const std::string& prefix) const {
    UncertainParameter p;
    std::size_t rest = flat;
    p.point.assign(t.dims.size(), 0);
    for (std::size_t k = t.dims.size(); k-- > 0;) {  // the last index varies fastest
      p.point[k] = rest % t.dims[k];
      rest /= t.dims[k];
    }
    p.name = prefix + t.id + "[";
    for (std::size_t k = 0; k < p.point.size(); ++k) {
      p.name += (k ? ";" : "") + std::to_string(p.point[k]);
    }
    p.name += "]";
    p.target = t.id;
    p.pdf = u.pdf;
    p.effect = u.effect;
    p.num_sigmas = u.num_sigmas;
    p.nominal = m_.program.data[t.data_begin + flat];
    return p;
  }

  // The entity a correlation link names; fails when it names none or its own entity e.
  std::size_t linked_entity(const UncertaintySpec::Link& link, std::size_t e) const {
    const auto other = entity(link.id);
    if (!other) {
      const bool exists =
          m_.by_id.count(link.id) || grids_.count(link.id) || scattered_.count(link.id);
      report_.fail(link.line, exists ? "uncertainty correlates with '" + link.id +
                                           "', which has no uncertainty"
                                     : "uncertainty correlates with '" + link.id +
                                           "', which is not a defined variable or table");
    }
    if (*other == e) report_.fail(link.line, "an uncertainty cannot correlate with itself");
    return *other;
  }

  void build_correlation(const std::vector<std::pair<UncertaintySpec, std::size_t>>& specs) {
    const std::size_t n = m_.correlation.members.size();
    Eigen::MatrixXd c =
        Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    Eigen::MatrixXi set =
        Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    int first_line = 0;
    for (const auto& [u, e] : specs) {
      for (const auto& link : u.links) {
        const std::size_t other = linked_entity(link, e);
        if (!link.has_coefficient) continue;
        const auto a = static_cast<Eigen::Index>(e), b = static_cast<Eigen::Index>(other);
        if (set(a, b) && c(a, b) != link.coefficient) {
          report_.fail(link.line, "two different correlation coefficients between '" +
                                      m_.correlation.members[e] + "' and '" + link.id + "'");
        }
        c(a, b) = c(b, a) = link.coefficient;
        set(a, b) = set(b, a) = 1;
        if (!first_line) first_line = link.line;
      }
    }
    if (n > 1 && first_line) check_semidefinite(c, first_line);
    m_.correlation.matrix.assign(c.data(), c.data() + c.size());
  }

  void check_semidefinite(const Eigen::MatrixXd& c, int line) const {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c, Eigen::EigenvaluesOnly);
    const double smallest = eig.eigenvalues().minCoeff();
    if (smallest < -1e-12) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", smallest);
      report_.fail(line, std::string("the correlation matrix is not positive "
                                     "semidefinite (smallest eigenvalue ") +
                             buf + ")");
    }
  }

 private:
  void read_header(const xmlNode* node) {
    m_.header.name = attribute(node, "name").value_or("");
    if (const xmlNode* v = find_child(node, "fileVersion"))
      m_.header.file_version = trimmed(own_text(v));
    if (const xmlNode* d = find_child(node, "creationDate")) {
      m_.header.creation_date = attribute(d, "date").value_or("");
    }
    if (const xmlNode* d = find_child(node, "description"))
      m_.header.description = trimmed(own_text(d));
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      const std::string_view name = local_name(c);
      if (name == "author") {
        m_.header.authors.push_back(author_text(c));
      } else if (name == "fileCreationDate" && m_.header.creation_date.empty()) {
        m_.header.creation_date = trimmed(attribute(c, "date").value_or(""));
      } else if (name == "reference") {
        Reference r;
        r.ref_id = trimmed(attribute(c, "refID").value_or(""));
        r.author = trimmed(attribute(c, "author").value_or(""));
        r.title = trimmed(attribute(c, "title").value_or(""));
        r.date = trimmed(attribute(c, "date").value_or(""));
        r.accession = trimmed(attribute(c, "accession").value_or(""));
        r.href = trimmed(attribute(c, "href").value_or(""));
        m_.header.references.push_back(std::move(r));
      } else if (name == "modificationRecord") {
        ModificationRecord r;
        r.mod_id = trimmed(attribute(c, "modID").value_or(""));
        r.ref_id = trimmed(attribute(c, "refID").value_or(""));
        if (const xmlNode* a = find_child(c, "author")) r.author = author_text(a);
        if (const xmlNode* d = find_child(c, "description")) r.description = trimmed(own_text(d));
        m_.header.modifications.push_back(std::move(r));
      }
    }
    collect_provenance(node, "fileHeader");
  }

  void read_variable(const xmlNode* node) {
    VariableInfo v;
    v.var_id = report_.required_attribute(node, "varID");
    v.name = trimmed(attribute(node, "name").value_or(v.var_id));
    v.units = trimmed(attribute(node, "units").value_or(""));
    v.line = line_of(node);
    if (auto init = attribute(node, "initialValue")) {
      v.initial_value =
          report_.constant_expression(trimmed(*init), v.line, "initialValue of '" + v.var_id + "'");
    }
    if (auto lo = report_.optional_number_attribute(node, "minValue")) v.min_value = *lo;
    if (auto hi = report_.optional_number_attribute(node, "maxValue")) v.max_value = *hi;
    if (v.min_value > v.max_value)
      report_.fail(node, "minValue is above maxValue for '" + v.var_id + "'");
    const xmlNode* math = nullptr;
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      const std::string_view name = local_name(c);
      if (name == "description") {
        v.description = trimmed(own_text(c));
      } else if (name == "isInput" || name == "isControl" || name == "isDisturbance") {
        // The DTD allows one of the three; each marks a signal the caller feeds.
        v.declared_input = true;
        v.is_control = v.is_control || name == "isControl";
        v.is_disturbance = v.is_disturbance || name == "isDisturbance";
      } else if (name == "isOutput") {
        v.is_output = true;
      } else if (name == "isStdAIAA") {
        v.is_std_aiaa = true;
      } else if (name == "calculation") {
        math = find_child(c, "math");
        if (!math) report_.fail(c, "<calculation> of '" + v.var_id + "' has no <math>");
      } else if (name == "isState") {
        v.is_state = true;
      } else if (name == "isStateDeriv") {
        v.is_state_deriv = true;
      } else if (name != "uncertainty" && name != "provenance" && name != "provenanceRef") {
        report_.fail(
            c, "unsupported element <" + std::string(name) + "> in variableDef '" + v.var_id + "'");
      }
    }
    if (!m_.by_id.emplace(v.var_id, m_.variables.size()).second) {
      report_.fail(node, "variable '" + v.var_id + "' is defined twice");
    }
    calc_nodes_.push_back(math);
    uncertainty_nodes_.push_back(find_child(node, "uncertainty"));
    collect_provenance(node, "variable '" + v.var_id + "'");
    m_.variables.push_back(std::move(v));
  }

  void read_breakpoints(const xmlNode* node) {
    const std::string id = report_.required_attribute(node, "bpID");
    const xmlNode* vals = find_child(node, "bpVals");
    if (!vals) report_.fail(node, "breakpointDef '" + id + "' has no <bpVals>");
    Breakpoints bp{report_.number_list(vals), line_of(vals)};
    if (bp.values.empty()) report_.fail(vals, "breakpointDef '" + id + "' has no values");
    for (std::size_t i = 1; i < bp.values.size(); ++i) {
      if (!(bp.values[i] > bp.values[i - 1])) {
        report_.fail(vals, "breakpoints of '" + id + "' must increase strictly");
      }
    }
    if (!breakpoints_.emplace(id, std::move(bp)).second) {
      report_.fail(node, "breakpointDef '" + id + "' is defined twice");
    }
  }

  Scattered& read_scattered(const xmlNode* node, bool needs_id) {
    Scattered t;
    t.node = node;
    t.id = needs_id ? report_.required_attribute(node, "utID")
                    : trimmed(attribute(node, "utID").value_or(""));
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      const std::string_view name = local_name(c);
      if (name == "dataPoint") {
        t.rows.push_back(report_.number_list(c));
        if (t.rows.back().size() < 2) {
          report_.fail(c, "a dataPoint needs the independent values and then the dependent one");
        }
        if (t.rows.back().size() != t.rows.front().size()) {
          report_.fail(c, "dataPoint has " + std::to_string(t.rows.back().size()) +
                              " values but the first one has " +
                              std::to_string(t.rows.front().size()));
        }
      } else if (name != "description" && name != "provenance" && name != "provenanceRef" &&
                 name != "uncertainty" && name != "confidenceBound") {
        report_.fail(c, "unsupported element <" + std::string(name) + "> in ungridded table");
      }
    }
    if (t.rows.empty()) report_.fail(node, "ungridded table '" + t.id + "' has no dataPoint");
    if (t.id.empty()) {
      anonymous_scattered_.push_back(std::move(t));
      return anonymous_scattered_.back();
    }
    auto [it, fresh] = scattered_.emplace(t.id, std::move(t));
    if (!fresh) report_.fail(node, "ungriddedTableDef '" + it->first + "' is defined twice");
    return it->second;
  }

  void store_scattered(Scattered& t, std::size_t dim, const xmlNode* user) {
    if (t.stored) {
      if (t.dim != dim) {
        report_.fail(user, "ungridded table '" + t.id + "' has " + std::to_string(t.dim) +
                               " independent values per point, not " + std::to_string(dim));
      }
      return;
    }
    if (t.rows.front().size() != dim + 1) {
      report_.fail(t.node,
                   "ungridded table '" + t.id + "' has " + std::to_string(t.rows.front().size()) +
                       " values per dataPoint but its function needs " + std::to_string(dim + 1) +
                       " (" + std::to_string(dim) + " independent, 1 dependent)");
    }
    std::vector<double> coords;
    t.data_begin = static_cast<std::uint32_t>(m_.program.data.size());
    for (const auto& row : t.rows) {
      coords.insert(coords.end(), row.begin(), row.end() - 1);
      m_.program.data.push_back(row.back());
    }
    t.dim = static_cast<std::uint32_t>(dim);
    t.scatter = build_scatter(m_.program, report_, line_of(t.node), t.id, t.dim, coords);
    t.stored = true;
    collect_provenance(t.node, "table '" + t.id + "'");
    if (const xmlNode* u = find_child(t.node, "uncertainty")) {
      table_uncertainties_.push_back({t.id, u, t.data_begin, {t.rows.size()}});
    }
  }

  Grid& read_grid(const xmlNode* node, bool needs_id) {
    Grid g;
    g.node = node;
    g.id = needs_id ? report_.required_attribute(node, "gtID")
                    : trimmed(attribute(node, "gtID").value_or(""));
    const xmlNode* refs = find_child(node, "breakpointRefs");
    if (!refs) report_.fail(node, "griddedTableDef '" + g.id + "' has no <breakpointRefs>");
    for (const xmlNode* r = first_element(refs); r; r = next_element(r)) {
      if (!is(r, "bpRef"))
        report_.fail(r, "unexpected <" + std::string(local_name(r)) + "> in breakpointRefs");
      g.bp_ids.push_back(report_.required_attribute(r, "bpID"));
    }
    if (g.bp_ids.empty()) report_.fail(refs, "griddedTableDef '" + g.id + "' has no bpRef");
    if (g.bp_ids.size() > kMaxAxes) report_.fail(refs, "more than 32 table dimensions");
    const xmlNode* table = find_child(node, "dataTable");
    if (!table) report_.fail(node, "griddedTableDef '" + g.id + "' has no <dataTable>");
    g.data = report_.number_list(table);
    if (g.id.empty()) {
      anonymous_.push_back(std::move(g));
      return anonymous_.back();
    }
    auto [it, fresh] = grids_.emplace(g.id, std::move(g));
    if (!fresh) report_.fail(node, "griddedTableDef '" + it->first + "' is defined twice");
    return it->second;
  }

  // Resolves the grid's breakpoints, checks the data count once and stores the data.
  void store_grid(Grid& g) {
    if (g.stored) return;
    std::size_t expected = 1;
    bool too_many = false;
    std::string shape;
    for (const std::string& id : g.bp_ids) {
      const auto bp = breakpoints_.find(id);
      if (bp == breakpoints_.end())
        report_.fail(g.node, "table '" + g.id + "' refers to undefined breakpointDef '" + id + "'");
      // Divided rather than multiplied first: 32 axes of 4 points wrap a 64-bit product to 0.
      const std::size_t n = bp->second.values.size();
      if (expected > kMaxTablePoints / n) too_many = true;
      expected = too_many ? kMaxTablePoints + 1 : expected * n;
      shape += (shape.empty() ? "" : " x ") + std::to_string(n);
    }
    if (too_many) {
      report_.fail(g.node, "table '" + g.id + "' (" + shape + ") has more than " +
                               std::to_string(kMaxTablePoints) + " points, the limit for a table");
    }
    if (g.data.size() != expected) {
      report_.fail(find_child(g.node, "dataTable"),
                   "table '" + g.id + "' has " + std::to_string(g.data.size()) +
                       " values but its breakpoints need " + std::to_string(expected) + " (" +
                       shape + ")");
    }
    g.data_begin = static_cast<std::uint32_t>(m_.program.data.size());
    m_.program.data.insert(m_.program.data.end(), g.data.begin(), g.data.end());
    g.stored = true;
    collect_provenance(g.node, "table '" + g.id + "'");
    if (const xmlNode* u = find_child(g.node, "uncertainty")) {
      std::vector<std::size_t> dims;
      for (const std::string& id : g.bp_ids) dims.push_back(breakpoints_.at(id).values.size());
      table_uncertainties_.push_back({g.id, u, g.data_begin, dims});
    }
  }

  std::uint32_t variable(const std::string& id, const xmlNode* where, const std::string& user) {
    const auto it = m_.by_id.find(id);
    if (it == m_.by_id.end()) {
      report_.fail(where, user + " uses undefined variable '" + id + "'");
    }
    return static_cast<std::uint32_t>(it->second);
  }

  // An input of a function: independentVarRef (or a simple function's independentVarPts).
  struct InputRef {
    std::uint32_t var;
    std::optional<double> min, max;
    bool extrapolate_lo = false, extrapolate_hi = false;
    const xmlNode* node;
    Interp interp = Interp::kLinear;
  };

  // What a <function>'s children name: a table with its inputs and output, or a simple
  // function's points.
  struct FunctionParts {
    std::vector<InputRef> inputs;
    std::optional<std::uint32_t> output;
    Grid* grid = nullptr;
    Scattered* scattered = nullptr;
    std::vector<const xmlNode*> simple_inputs;
    const xmlNode* simple_output = nullptr;
  };

  void read_function(const xmlNode* node) {
    const std::string fname = trimmed(attribute(node, "name").value_or("(unnamed)"));
    const std::string user = "function '" + fname + "'";
    collect_provenance(node, user);
    FunctionParts f;
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      read_function_part(c, fname, user, f);
    }
    if (!f.simple_inputs.empty() || f.simple_output) read_simple_function(node, fname, user, f);
    if (!f.output) report_.fail(node, user + " has no dependentVarRef");
    if (!f.grid && !f.scattered) report_.fail(node, user + " has no functionDefn");
    if (f.scattered) return add_scattered_function(node, user, f);
    add_gridded_function(node, user, f);
  }

  void read_function_part(const xmlNode* c, const std::string& fname, const std::string& user,
                          FunctionParts& f) {
    const std::string_view name = local_name(c);
    if (name == "independentVarRef") {
      InputRef r{variable(report_.required_attribute(c, "varID"), c, user),
                 report_.optional_number_attribute(c, "min"),
                 report_.optional_number_attribute(c, "max"),
                 false,
                 false,
                 c,
                 Interp::kLinear};
      extrapolation(c, r.extrapolate_lo, r.extrapolate_hi);
      r.interp = interpolation(c);
      f.inputs.push_back(r);
    } else if (name == "dependentVarRef") {
      f.output = variable(report_.required_attribute(c, "varID"), c, user);
    } else if (name == "functionDefn") {
      read_function_defn(c, fname, user, f);
    } else if (name == "independentVarPts") {
      f.simple_inputs.push_back(c);
    } else if (name == "dependentVarPts") {
      if (f.simple_output) report_.fail(c, user + " has two dependentVarPts");
      f.simple_output = c;
    } else if (name != "description" && name != "provenance" && name != "provenanceRef") {
      report_.fail(c, "unsupported element <" + std::string(name) + "> in " + user);
    }
  }

  void read_function_defn(const xmlNode* c, const std::string& fname, const std::string& user,
                          FunctionParts& f) {
    const xmlNode* def = first_element(c);
    if (def && (is(def, "griddedTableDef") || is(def, "griddedTable"))) {
      f.grid = &read_grid(def, false);
      if (f.grid->id.empty()) f.grid->id = fname;
    } else if (def && is(def, "griddedTableRef")) {
      const std::string id = report_.required_attribute(def, "gtID");
      const auto it = grids_.find(id);
      if (it == grids_.end())
        report_.fail(def, user + " refers to undefined griddedTableDef '" + id + "'");
      f.grid = &it->second;
    } else if (def && (is(def, "ungriddedTableDef") || is(def, "ungriddedTable"))) {
      f.scattered = &read_scattered(def, false);
      if (f.scattered->id.empty()) f.scattered->id = fname;
    } else if (def && is(def, "ungriddedTableRef")) {
      const std::string id = report_.required_attribute(def, "utID");
      const auto it = scattered_.find(id);
      if (it == scattered_.end())
        report_.fail(def, user + " refers to undefined ungriddedTableDef '" + id + "'");
      f.scattered = &it->second;
    } else {
      report_.fail(c, user +
                          " needs a griddedTableDef, griddedTable, griddedTableRef, "
                          "ungriddedTableDef, ungriddedTable or ungriddedTableRef");
    }
  }

  // A simple function (DAVE-ML 2.0 reference, function, independentVarPts, dependentVarPts):
  // its own breakpoints and values, compiled as an inline gridded table.
  void read_simple_function(const xmlNode* node, const std::string& fname, const std::string& user,
                            FunctionParts& f) {
    if (!f.inputs.empty() || f.output || f.grid || f.scattered) {
      report_.fail(node, user +
                             " mixes independentVarPts/dependentVarPts with "
                             "independentVarRef/dependentVarRef/functionDefn");
    }
    if (f.simple_inputs.empty()) report_.fail(f.simple_output, user + " has no independentVarPts");
    if (!f.simple_output) report_.fail(node, user + " has no dependentVarPts");
    f.grid = &simple_grid(fname, user, f.simple_inputs, f.simple_output);
    for (const xmlNode* c : f.simple_inputs) {
      InputRef r{variable(report_.required_attribute(c, "varID"), c, user),
                 std::nullopt,
                 std::nullopt,
                 false,
                 false,
                 c,
                 interpolation(c)};
      extrapolation(c, r.extrapolate_lo, r.extrapolate_hi);
      check_units(c, r.var, user);
      f.inputs.push_back(r);
    }
    f.output =
        variable(report_.required_attribute(f.simple_output, "varID"), f.simple_output, user);
    check_units(f.simple_output, *f.output, user);
  }

  void add_scattered_function(const xmlNode* node, const std::string& user,
                              const FunctionParts& f) {
    Scattered& scattered = *f.scattered;
    if (f.inputs.empty()) report_.fail(node, user + " has no independentVarRef");
    store_scattered(scattered, f.inputs.size(), node);
    Table t;
    t.kind = TableKind::kScattered;
    t.axis_begin = static_cast<std::uint32_t>(m_.program.axes.size());
    t.axis_count = static_cast<std::uint32_t>(f.inputs.size());
    t.data_begin = scattered.data_begin;
    t.scatter = scattered.scatter;
    TableInfo info{scattered.id, {scattered.rows.size()}, m_.variables[*f.output].var_id, {}};
    info.ungridded = true;
    for (const InputRef& r : f.inputs) {
      Axis a;
      a.var = r.var;
      // min/max limit the input before the lookup; extrapolate has no meaning here.
      a.lo = r.min.value_or(-std::numeric_limits<double>::infinity());
      a.hi = r.max.value_or(std::numeric_limits<double>::infinity());
      if (a.lo > a.hi) report_.fail(r.node, "min is above max");
      m_.program.axes.push_back(a);
      info.inputs.push_back(m_.variables[r.var].var_id);
    }
    m_.program.max_axes = std::max(m_.program.max_axes, t.axis_count);
    add_table_source(node, *f.output, t, std::move(info), f.inputs);
  }

  void add_gridded_function(const xmlNode* node, const std::string& user, const FunctionParts& f) {
    const Grid& grid = *f.grid;
    store_grid(*f.grid);
    if (f.inputs.size() != grid.bp_ids.size()) {
      report_.fail(node, user + " has " + std::to_string(f.inputs.size()) +
                             " independent variables but table '" + grid.id + "' has " +
                             std::to_string(grid.bp_ids.size()) + " dimensions");
    }

    Table t;
    t.axis_begin = static_cast<std::uint32_t>(m_.program.axes.size());
    t.axis_count = static_cast<std::uint32_t>(f.inputs.size());
    t.data_begin = grid.data_begin;
    TableInfo info{grid.id, {}, m_.variables[*f.output].var_id, {}};
    std::uint32_t stride = 1;
    std::vector<Axis> axes(f.inputs.size());
    std::size_t weights = 0;
    for (std::size_t k = f.inputs.size(); k-- > 0;) {
      // The last breakpoint set varies fastest in a DAVE-ML dataTable.
      axes[k] = gridded_axis(breakpoints_.at(grid.bp_ids[k]), f.inputs[k], stride, t, weights);
    }
    if (weights > kMaxGriddedWeights) {
      report_.fail(node, user + ": its spline axes have more than " +
                             std::to_string(kMaxGriddedWeights) + " breakpoints in all");
    }
    for (std::size_t k = 0; k < f.inputs.size(); ++k) {
      info.dims.push_back(axes[k].bp_count);
      info.inputs.push_back(m_.variables[axes[k].var].var_id);
    }
    m_.program.axes.insert(m_.program.axes.end(), axes.begin(), axes.end());
    m_.program.max_axes = std::max(m_.program.max_axes, t.axis_count);
    add_table_source(node, *f.output, t, std::move(info), f.inputs);
  }

  // One axis of a gridded table over breakpoints `bp`; `stride` steps to the next (slower)
  // axis, `t` turns gridded at a non-linear axis, `weights` counts interpolation weights.
  Axis gridded_axis(const Breakpoints& bp, const InputRef& in, std::uint32_t& stride, Table& t,
                    std::size_t& weights) {
    Axis a;
    a.var = in.var;
    a.bp_count = static_cast<std::uint32_t>(bp.values.size());
    a.bp_begin = bp_offset(bp);
    a.stride = stride;
    stride *= a.bp_count;
    const double inf = std::numeric_limits<double>::infinity();
    a.lo = in.extrapolate_lo ? -inf : bp.values.front();
    a.hi = in.extrapolate_hi ? inf : bp.values.back();
    a.interp = in.interp;
    if (a.interp == Interp::kDiscrete || a.interp == Interp::kFloor ||
        a.interp == Interp::kCeiling) {
      // The reference: extrapolate means nothing for the discrete kinds.
      a.lo = bp.values.front();
      a.hi = bp.values.back();
    }
    if (in.min) a.lo = std::max(a.lo, *in.min);
    if (in.max) a.hi = std::min(a.hi, *in.max);
    if (a.lo > a.hi) report_.fail(in.node, "min is above max");
    if (a.interp != Interp::kLinear) t.kind = TableKind::kGridded;
    if (a.interp == Interp::kQuadratic || a.interp == Interp::kCubic) {
      weights += a.bp_count;
      a.spline_begin = static_cast<std::uint32_t>(m_.program.spline.size());
      const std::vector<double> mat = a.interp == Interp::kCubic
                                          ? cubic_spline_matrix(bp.values)
                                          : quadratic_spline_matrix(bp.values);
      m_.program.spline.insert(m_.program.spline.end(), mat.begin(), mat.end());
    } else {
      weights += 2;
    }
    return a;
  }

  template <class Refs>
  void add_table_source(const xmlNode* node, std::uint32_t output, const Table& t, TableInfo info,
                        const Refs& inputs) {
    Source& s = sources_[output];
    if (s.kind != Source::kNone) {
      report_.fail(node, "variable '" + m_.variables[output].var_id + "' is computed twice");
    }
    s.kind = Source::kFunction;
    s.node = node;
    s.line = line_of(node);
    for (const auto& r : inputs) s.deps.push_back(r.var);
    s.step_begin = static_cast<std::uint32_t>(m_.program.tables.size());
    m_.program.tables.push_back(t);
    m_.tables.push_back(std::move(info));
  }

  // A simple function's points as breakpoint sets (keyed by ids no XML ID can take) and an
  // anonymous grid whose dataTable is dependentVarPts, the last independentVarPts varying
  // fastest as in a dataTable.
  Grid& simple_grid(const std::string& fname, const std::string& user,
                    const std::vector<const xmlNode*>& ivs, const xmlNode* dv) {
    if (ivs.size() > kMaxAxes) report_.fail(ivs[kMaxAxes], "more than 32 table dimensions");
    Grid g;
    g.id = fname;
    g.node = dv;  // messages about the values point at dependentVarPts
    std::size_t expected = 1;
    std::string shape;
    for (std::size_t k = 0; k < ivs.size(); ++k) {
      Breakpoints bp{report_.number_list(ivs[k]), line_of(ivs[k])};
      const std::string iv = trimmed(attribute(ivs[k], "varID").value_or(""));
      if (bp.values.empty()) {
        report_.fail(ivs[k], user + ": independentVarPts of '" + iv + "' has no values");
      }
      for (std::size_t i = 1; i < bp.values.size(); ++i) {
        if (!(bp.values[i] > bp.values[i - 1])) {
          char buf[96];
          std::snprintf(buf, sizeof buf, " (%.17g after %.17g, point %zu)", bp.values[i],
                        bp.values[i - 1], i + 1);
          report_.fail(ivs[k],
                       user + ": independentVarPts of '" + iv + "' must increase strictly" + buf);
        }
      }
      const std::size_t n = bp.values.size();
      expected = expected > kMaxTablePoints / n ? kMaxTablePoints + 1 : expected * n;
      shape += (shape.empty() ? "" : " x ") + std::to_string(n);
      const std::string id = " simple " + std::to_string(simple_count_) + " " + std::to_string(k);
      breakpoints_.emplace(id, std::move(bp));
      g.bp_ids.push_back(id);
    }
    ++simple_count_;
    g.data = report_.number_list(dv);
    if (g.data.size() != expected) {
      report_.fail(dv,
                   user + ": dependentVarPts has " + std::to_string(g.data.size()) +
                       " values but its independentVarPts need " +
                       (expected > kMaxTablePoints ? "more than " + std::to_string(kMaxTablePoints)
                                                   : std::to_string(expected)) +
                       " (" + shape + ")");
    }
    anonymous_.push_back(std::move(g));
    return anonymous_.back();
  }

  // independentVarPts/dependentVarPts may state units; they must be the variable's.
  void check_units(const xmlNode* pts, std::uint32_t var, const std::string& user) {
    const auto units = attribute(pts, "units");
    if (!units) return;
    const std::string u = trimmed(*units);
    if (u != m_.variables[var].units) {
      report_.fail(pts, user + ": units '" + u + "' differ from '" + m_.variables[var].var_id +
                            "' units '" + m_.variables[var].units + "'");
    }
  }

  void extrapolation(const xmlNode* ref, bool& lo, bool& hi) {
    const std::string ex = trimmed(attribute(ref, "extrapolate").value_or("neither"));
    if (ex != "neither" && ex != "min" && ex != "max" && ex != "both") {
      report_.fail(ref, "extrapolate must be neither, min, max or both, not '" + ex + "'");
    }
    lo = ex == "min" || ex == "both";
    hi = ex == "max" || ex == "both";
  }

  Interp interpolation(const xmlNode* ref) {
    const std::string v = trimmed(attribute(ref, "interpolate").value_or("linear"));
    if (v == "linear") return Interp::kLinear;
    if (v == "discrete") return Interp::kDiscrete;
    if (v == "floor") return Interp::kFloor;
    if (v == "ceiling") return Interp::kCeiling;
    if (v == "quadraticSpline") return Interp::kQuadratic;
    if (v == "cubicSpline") return Interp::kCubic;
    report_.fail(ref,
                 "interpolate must be discrete, floor, ceiling, linear, quadraticSpline or "
                 "cubicSpline, not '" +
                     v + "'");
  }

  // Identical breakpoint sets (two breakpointDefs, or simple functions over the same points)
  // are stored once, so their tables can share brackets at evaluation.
  std::uint32_t bp_offset(const Breakpoints& bp) {
    const auto it = bp_offsets_.find(bp.values);
    if (it != bp_offsets_.end()) return it->second;
    const auto offset = static_cast<std::uint32_t>(m_.program.breakpoints.size());
    m_.program.breakpoints.insert(m_.program.breakpoints.end(), bp.values.begin(), bp.values.end());
    bp_offsets_.emplace(bp.values, offset);
    return offset;
  }

  void compile_calculations() {
    for (std::size_t i = 0; i < m_.variables.size(); ++i) {
      if (!calc_nodes_[i]) continue;
      Source& s = sources_[i];
      const std::string user = "variable '" + m_.variables[i].var_id + "'";
      if (s.kind == Source::kFunction) {
        report_.fail(calc_nodes_[i], user + " has a calculation and is also a function output");
      }
      s.kind = Source::kCalculation;
      s.node = calc_nodes_[i];
      s.line = m_.variables[i].line;
      s.step_begin = static_cast<std::uint32_t>(m_.program.ops.size());
      const Resolver resolve = [&](const std::string& id, const xmlNode* ci) {
        const std::uint32_t v = variable(id, ci, user);
        s.deps.push_back(v);
        return v;
      };
      s.depth = compile_math(calc_nodes_[i], report_, resolve, m_.program.ops);
      fuse_operands(m_.program.ops, s.step_begin);
      s.step_end = static_cast<std::uint32_t>(m_.program.ops.size());
      m_.program.max_stack = std::max(m_.program.max_stack, s.depth);
    }
    for (std::size_t i = 0; i < m_.variables.size(); ++i) {
      m_.variables[i].is_input = sources_[i].kind == Source::kNone;
      const VariableInfo& v = m_.variables[i];
      if (v.declared_input && !v.is_input) {
        const char* flag = v.is_control       ? "isControl"
                           : v.is_disturbance ? "isDisturbance"
                                              : "isInput";
        report_.fail(v.line, "variable '" + v.var_id + "' is marked " + flag + " but is computed");
      }
    }
  }

  // Depth-first post-order from each variable in file order: stable, and a back edge is a cycle.
  void order_steps() {
    const std::size_t n = m_.variables.size();
    for (std::size_t i = 0; i < n; ++i) {
      const VariableInfo& v = m_.variables[i];
      if (sources_[i].kind == Source::kNone &&
          (std::isfinite(v.min_value) || std::isfinite(v.max_value))) {
        Step st;
        st.kind = StepKind::kLimit;
        st.target = static_cast<std::uint32_t>(i);
        set_limits(st, v);
        m_.program.steps.push_back(st);
      }
    }
    std::vector<int> state(n, 0);  // 0 new, 1 on the current path, 2 done
    std::vector<std::uint32_t> path;
    const std::function<void(std::uint32_t)> visit = [&](std::uint32_t i) {
      if (state[i] == 2) return;
      if (state[i] == 1) {
        const auto from = std::find(path.begin(), path.end(), i);
        std::string cycle;
        for (auto it = from; it != path.end(); ++it)
          cycle += "'" + m_.variables[*it].var_id + "' -> ";
        cycle += "'" + m_.variables[i].var_id + "'";
        const std::uint32_t other = path.back();
        report_.fail(sources_[i].line, "dependency cycle between '" + m_.variables[i].var_id +
                                           "' and '" + m_.variables[other].var_id + "': " + cycle);
      }
      state[i] = 1;
      path.push_back(i);
      for (const std::uint32_t d : sources_[i].deps) visit(d);
      path.pop_back();
      state[i] = 2;
      const Source& s = sources_[i];
      if (s.kind == Source::kNone) return;
      Step st;
      st.kind = s.kind == Source::kFunction ? StepKind::kTable : StepKind::kExpression;
      st.target = i;
      st.begin = s.step_begin;
      st.end = s.step_end;
      set_limits(st, m_.variables[i]);
      m_.program.steps.push_back(st);
    };
    for (std::uint32_t i = 0; i < n; ++i) visit(i);
  }

  static void set_limits(Step& st, const VariableInfo& v) {
    st.limited = std::isfinite(v.min_value) || std::isfinite(v.max_value);
    st.min = v.min_value;
    st.max = v.max_value;
  }

  // checkInputs name variables by their name attribute; accept a varID too.
  // DAVE-ML 1.x files name internal values by <signalID>, the varID under its older name.
  std::uint32_t signal_variable(const xmlNode* signal) {
    const xmlNode* id = find_child(signal, "varID");
    if (!id) id = find_child(signal, "signalID");
    if (id) return variable(trimmed(own_text(id)), id, "check signal");
    const xmlNode* name = find_child(signal, "signalName");
    if (!name) {
      report_.fail(signal, "check signal has none of <signalName>, <varID> or <signalID>");
    }
    const std::string text = trimmed(own_text(name));
    for (std::size_t i = 0; i < m_.variables.size(); ++i) {
      if (m_.variables[i].name == text) return static_cast<std::uint32_t>(i);
    }
    return variable(text, name, "check signal");
  }

  double signal_value(const xmlNode* signal, std::uint32_t var) {
    if (const xmlNode* units = find_child(signal, "signalUnits")) {
      const std::string u = trimmed(own_text(units));
      if (u != m_.variables[var].units) {
        report_.fail(units, "check signal units '" + u + "' differ from '" +
                                m_.variables[var].var_id + "' units '" + m_.variables[var].units +
                                "'");
      }
    }
    const xmlNode* value = find_child(signal, "signalValue");
    if (!value) report_.fail(signal, "check signal has no <signalValue>");
    return report_.number(trimmed(own_text(value)), line_of(value), "<signalValue>");
  }

  void read_checks(const xmlNode* node) {
    for (const xmlNode* shot = first_element(node); shot; shot = next_element(shot)) {
      if (!is(shot, "staticShot")) {
        if (is(shot, "provenance") || is(shot, "provenanceRef")) continue;
        report_.fail(shot,
                     "unsupported element <" + std::string(local_name(shot)) + "> in checkData");
      }
      StaticShot s;
      s.name =
          trimmed(attribute(shot, "name").value_or("shot " + std::to_string(m_.shots.size() + 1)));
      if (const xmlNode* in = find_child(shot, "checkInputs")) read_check_inputs(in, s);
      if (const xmlNode* out = find_child(shot, "checkOutputs")) read_check_outputs(out, s);
      if (const xmlNode* internal = find_child(shot, "internalValues")) {
        read_internal_values(internal, s);
      }
      m_.shots.push_back(std::move(s));
    }
  }

  void read_check_inputs(const xmlNode* in, StaticShot& s) {
    for (const xmlNode* sig = first_element(in); sig; sig = next_element(sig)) {
      const std::uint32_t var = signal_variable(sig);
      if (!m_.variables[var].is_input) {
        report_.fail(sig, "check input '" + m_.variables[var].var_id + "' is a computed variable");
      }
      s.inputs.push_back({var, signal_value(sig, var)});
    }
  }

  void read_check_outputs(const xmlNode* out, StaticShot& s) {
    for (const xmlNode* sig = first_element(out); sig; sig = next_element(sig)) {
      const std::uint32_t var = signal_variable(sig);
      ShotOutput o{var, signal_value(sig, var), 0.0};
      const xmlNode* tol = find_child(sig, "tol");
      // Without a tolerance a rounding-level match is required.
      o.tol = tol ? report_.number(trimmed(own_text(tol)), line_of(tol), "<tol>") : 1e-9;
      if (!(o.tol > 0.0)) report_.fail(tol, "tolerance must be positive");
      s.outputs.push_back(o);
    }
  }

  void read_internal_values(const xmlNode* internal, StaticShot& s) {
    // Without their own tol, internal values are held to the shot's loosest output
    // tolerance (1e-9 when the shot has no outputs): F16_aero's carry none.
    double fallback = 0.0;
    for (const ShotOutput& o : s.outputs) fallback = std::max(fallback, o.tol);
    if (fallback == 0.0) fallback = 1e-9;
    for (const xmlNode* sig = first_element(internal); sig; sig = next_element(sig)) {
      const std::uint32_t var = signal_variable(sig);
      ShotOutput o{var, signal_value(sig, var), fallback};
      if (const xmlNode* tol = find_child(sig, "tol")) {
        o.tol = report_.number(trimmed(own_text(tol)), line_of(tol), "<tol>");
        if (!(o.tol > 0.0)) report_.fail(tol, "tolerance must be positive");
      }
      s.internals.push_back(o);
    }
    std::stable_sort(s.internals.begin(), s.internals.end(),
                     [&](const ShotOutput& x, const ShotOutput& y) {
                       return m_.eval_rank[x.var] < m_.eval_rank[y.var];
                     });
  }

  Model::Impl& m_;
  Reporter report_;
  XmlDocPtr doc_;
  std::vector<const xmlNode*> calc_nodes_;
  std::vector<Source> sources_;
  std::map<std::string, Breakpoints> breakpoints_;
  std::map<std::vector<double>, std::uint32_t> bp_offsets_;
  std::map<std::string, Grid> grids_;
  std::deque<Grid> anonymous_;  // stable addresses
  std::map<std::string, Scattered> scattered_;
  std::vector<const xmlNode*> uncertainty_nodes_;
  std::vector<TableUncertainty> table_uncertainties_;
  std::map<std::string, std::size_t> entity_index_;
  std::map<std::string, std::size_t> provenance_ids_;
  struct PendingRef {
    std::string id, owner;
    int line;
  };
  std::vector<PendingRef> provenance_refs_;
  std::deque<Scattered> anonymous_scattered_;
  std::size_t simple_count_ = 0;
};

}  // namespace

void load_into(Model::Impl& impl, const std::string& path) {
  Loader(impl, path).run();
}

void load_into_from_memory(Model::Impl& impl, std::string_view text, const std::string& name) {
  Loader(impl, name).run(&text);
}

}  // namespace gnomon::dml::detail
