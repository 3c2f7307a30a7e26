// `gnomon dml info FILE`: what a DAVE-ML file declares, computes and says about itself.
#include <iostream>
#include <string>
#include <vector>

#include "apps/gnomon/dml_command.hpp"

namespace gnomon::cli::dml_command {

namespace {

void print_variables(const dml::Model& m) {
  std::cout << "  inputs:\n";
  for (const std::size_t i : m.declared_inputs()) {
    const dml::VariableInfo& v = m.variables()[i];
    std::cout << "    " << v.var_id << " (" << v.name << ")" << units_of(v) << ", initial "
              << number(v.initial_value) << (v.is_control ? ", control" : "")
              << (v.is_disturbance ? ", disturbance" : "") << "\n";
  }
  std::cout << "  outputs:\n";
  for (const std::size_t i : m.outputs()) {
    const dml::VariableInfo& v = m.variables()[i];
    std::cout << "    " << v.var_id << " (" << v.name << ")" << units_of(v) << "\n";
  }
  // isState/isStateDeriv mark the variables a linear model is built around.
  const auto flagged = [&](const char* title, bool dml::VariableInfo::*flag) {
    std::string list;
    for (const dml::VariableInfo& v : m.variables()) {
      if (v.*flag) list += " " + v.var_id;
    }
    if (!list.empty()) std::cout << "  " << title << ":" << list << "\n";
  };
  flagged("states", &dml::VariableInfo::is_state);
  flagged("state derivatives", &dml::VariableInfo::is_state_deriv);
  flagged("standard AIAA names", &dml::VariableInfo::is_std_aiaa);
}

void print_tables(const dml::Model& m) {
  std::cout << "  tables: " << m.tables().size() << "\n";
  for (const dml::TableInfo& t : m.tables()) {
    std::cout << "    " << t.output << " = " << t.id << "(";
    for (std::size_t k = 0; k < t.inputs.size(); ++k) {
      std::cout << (k ? ", " : "") << t.inputs[k];
      if (!t.ungridded) std::cout << "[" << t.dims[k] << "]";
    }
    std::cout << ")" << (t.ungridded ? ", ungridded, " + std::to_string(t.dims[0]) + " points" : "")
              << "\n";
  }
}

// The file header's description, authors, references and modification records.
void print_header_records(const dml::FileHeader& h) {
  if (!h.description.empty()) std::cout << "  description: " << h.description << "\n";
  for (const std::string& a : h.authors) std::cout << "  author: " << a << "\n";
  for (const dml::Reference& r : h.references) {
    std::cout << "  reference " << r.ref_id << ": " << r.author << ", \"" << r.title << "\", "
              << r.date << (r.accession.empty() ? "" : ", " + r.accession)
              << (r.href.empty() ? "" : ", " + r.href) << "\n";
  }
  for (const dml::ModificationRecord& r : h.modifications) {
    std::cout << "  modification " << r.mod_id
              << (r.ref_id.empty() ? "" : " (ref " + r.ref_id + ")") << ": " << r.author
              << (r.description.empty() ? "" : ": " + r.description) << "\n";
  }
}

void print_provenances(const dml::Model& m) {
  std::cout << "  provenance: " << m.provenances().size() << "\n";
  for (const dml::Provenance& p : m.provenances()) {
    std::cout << "    " << p.owner << (p.prov_id.empty() ? "" : " [" + p.prov_id + "]") << ": "
              << p.author << (p.creation_date.empty() ? "" : ", " + p.creation_date);
    for (const std::string& d : p.document_refs) std::cout << ", doc " << d;
    for (const std::string& d : p.modification_refs) std::cout << ", mod " << d;
    std::cout << "\n";
  }
}

const char* effect_word(dml::UncertainParameter::Effect effect) {
  using Effect = dml::UncertainParameter::Effect;
  return effect == Effect::kAdditive         ? "additive"
         : effect == Effect::kMultiplicative ? "multiplicative"
         : effect == Effect::kPercentage     ? "percentage"
                                             : "absolute";
}

void print_uncertainty(const dml::Model& m) {
  const auto& params = m.uncertain_parameters();
  std::cout << "  uncertain parameters: " << params.size() << "\n";
  for (const dml::UncertainParameter& p : params) {
    std::cout << "    " << p.name << ": ";
    if (p.pdf == dml::UncertainParameter::Pdf::kNormal) {
      std::cout << "normal, " << number(p.num_sigmas) << " sigma = -" << number(p.lower) << "/+"
                << number(p.upper);
    } else {
      std::cout << "uniform [" << number(p.lower) << ", " << number(p.upper) << "]";
    }
    std::cout << ", " << effect_word(p.effect) << ", nominal " << number(p.nominal) << "\n";
  }
  const dml::Correlation& c = m.correlation();
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    for (std::size_t j = i + 1; j < c.members.size(); ++j) {
      const double r = c.matrix[i * c.members.size() + j];
      if (r != 0.0) {
        std::cout << "    correlation " << c.members[i] << " ~ " << c.members[j] << ": "
                  << number(r) << "\n";
      }
    }
  }
}

}  // namespace

int info(const std::vector<std::string>& args) {
  if (args.size() != 1) return usage_error("info needs exactly one FILE");
  try {
    const dml::Model m = dml::Model::load(args.front());
    const dml::FileHeader& h = m.header();
    std::cout << args.front() << "\n  name: " << h.name << "\n  version: " << h.file_version
              << "\n  created: " << h.creation_date << "\n  variables: " << m.variables().size()
              << ", check cases: " << m.check_case_count() << "\n";
    print_variables(m);
    print_tables(m);
    print_header_records(h);
    print_provenances(m);
    print_uncertainty(m);
    return kOk;
  } catch (const dml::LoadError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace gnomon::cli::dml_command
