#include "models/dml/uncertainty.hpp"

#include <cmath>
#include <functional>

namespace gnomon::dml::detail {

namespace {

using Constant = std::function<double(const std::string&, const xmlNode*)>;

UncertainParameter::Effect read_effect(const xmlNode* node, const Reporter& report) {
  using E = UncertainParameter::Effect;
  const std::string effect = trimmed(attribute(node, "effect").value_or("additive"));
  if (effect == "additive") return E::kAdditive;
  if (effect == "multiplicative") return E::kMultiplicative;
  if (effect == "percentage") return E::kPercentage;
  if (effect == "absolute") return E::kAbsolute;
  report.fail(node,
              "uncertainty effect must be additive, multiplicative, percentage or "
              "absolute, not '" +
                  effect + "'");
}

void read_bounds(const xmlNode* c, const Reporter& report, const Constant& constant,
                 UncertaintySpec& u) {
  if (u.bounds.size() == 2) report.fail(c, "at most two <bounds> (lower, upper)");
  u.bound_lines.push_back(line_of(c));
  if (const xmlNode* table = find_child(c, "dataTable")) {
    u.bounds.push_back(report.number_list(table));
  } else if (const xmlNode* ref = find_child(c, "variableRef")) {
    u.bounds.push_back({constant(report.required_attribute(ref, "varID"), ref)});
  } else {
    u.bounds.push_back({report.number(trimmed(own_text(c)), line_of(c), "<bounds>")});
  }
}

void read_link(const xmlNode* c, std::string_view name, const Reporter& report,
               UncertaintySpec& u) {
  if (u.pdf != UncertainParameter::Pdf::kNormal) {
    report.fail(c, "<" + std::string(name) + "> is only allowed in a <normalPDF>");
  }
  UncertaintySpec::Link link;
  link.id = report.required_attribute(c, "varID");
  link.line = line_of(c);
  if (name == "correlation") {
    const auto coef = report.optional_number_attribute(c, "corrCoef");
    if (!coef) report.fail(c, "<correlation> needs corrCoef");
    if (!(std::abs(*coef) <= 1.0)) report.fail(c, "corrCoef must be within [-1, 1]");
    link.coefficient = *coef;
    link.has_coefficient = true;
  }
  u.links.push_back(link);
}

}  // namespace

UncertaintySpec read_uncertainty(const xmlNode* node, const Reporter& report,
                                 const Constant& constant) {
  UncertaintySpec u;
  u.line = line_of(node);
  u.effect = read_effect(node, report);
  const xmlNode* pdf = first_element(node);
  if (!pdf || (!is(pdf, "normalPDF") && !is(pdf, "uniformPDF"))) {
    report.fail(node, "<uncertainty> needs a <normalPDF> or a <uniformPDF>");
  }
  u.pdf =
      is(pdf, "normalPDF") ? UncertainParameter::Pdf::kNormal : UncertainParameter::Pdf::kUniform;
  if (u.pdf == UncertainParameter::Pdf::kNormal) {
    const auto sigmas = report.optional_number_attribute(pdf, "numSigmas");
    if (!sigmas) report.fail(pdf, "<normalPDF> needs numSigmas");
    if (!(*sigmas > 0.0)) report.fail(pdf, "numSigmas must be positive");
    u.num_sigmas = *sigmas;
  }
  for (const xmlNode* c = first_element(pdf); c; c = next_element(c)) {
    const std::string_view name = local_name(c);
    if (name == "bounds") {
      read_bounds(c, report, constant, u);
    } else if (name == "correlatesWith" || name == "correlation") {
      read_link(c, name, report, u);
    } else {
      report.fail(c, "unsupported element <" + std::string(name) + "> in <" +
                         std::string(local_name(pdf)) + ">");
    }
  }
  if (u.bounds.empty()) report.fail(pdf, "<" + std::string(local_name(pdf)) + "> has no <bounds>");
  return u;
}

void set_bounds(UncertainParameter& p, const std::vector<double>& b, const Reporter& report,
                int line) {
  const double neutral = p.neutral_sample();
  p.symmetric = b.size() == 1;
  if (p.pdf == UncertainParameter::Pdf::kNormal) {
    // A sigma bound is a spread: -x/+y or +-x, read as magnitudes.
    p.lower = std::abs(b.front());
    p.upper = std::abs(b.back());
    if (!(p.lower > 0.0) || !(p.upper > 0.0)) report.fail(line, "normalPDF bounds must be nonzero");
    return;
  }
  if (b.size() == 1) {
    const double half = std::abs(b.front());
    p.lower = neutral - half;
    p.upper = neutral + half;
  } else {
    p.lower = b[0];
    p.upper = b[1];
  }
  if (!(p.lower <= neutral && neutral <= p.upper)) {
    report.fail(line, "uniformPDF bounds [" + std::to_string(p.lower) + ", " +
                          std::to_string(p.upper) + "] of '" + p.name +
                          "' must bracket the nominal sample " + std::to_string(neutral));
  }
}

}  // namespace gnomon::dml::detail
