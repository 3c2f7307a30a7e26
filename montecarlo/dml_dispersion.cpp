// The DAVE-ML half of a batch's dispersions: MODEL:ID parameters checked against the vehicle's
// models, and dml_uncertainty expanded into the <uncertainty> elements it selects, sampled as
// their files define them, with the files' correlations (docs/montecarlo.md).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

#include "montecarlo/dispersion.hpp"
#include "scenario/dml_parameters.hpp"

namespace gnomon::montecarlo {
namespace {

using runner::CaseError;

[[noreturn]] void fail(const DispersionSpec& spec, int line, const std::string& message) {
  throw CaseError(spec.source + ":" + std::to_string(line) + ": " + message);
}

// Does a dml_uncertainty word select p: all, its model, its name, or its variable or table?
bool selected(const std::vector<std::string>& words, const std::string& model,
              const dml::UncertainParameter& p, std::vector<bool>& used) {
  bool any = false;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "all" || w == model || w == p.name || w == model + ":" + p.target) {
      used[i] = true;
      any = true;
    }
  }
  return any;
}

Dispersion from_file(const dml::UncertainParameter& p, std::size_t slot, int line) {
  Dispersion d;
  d.parameter = p.name;
  d.distribution = Distribution::dml_file;
  d.line = line;
  d.nominal = p.neutral_sample();
  d.file_uniform = p.pdf == dml::UncertainParameter::Pdf::kUniform;
  if (d.file_uniform) {
    d.low = p.lower;
    d.high = p.upper;
  } else {
    d.sigma_below = p.lower / p.num_sigmas;
    d.sigma_above = p.upper / p.num_sigmas;
  }
  d.dml_slot = slot;
  d.dml_group = p.group;
  d.dml_point = p.point;
  return d;
}

// The files' correlation between two sampled <uncertainty> parameters. Points of one table are
// independent; two correlated tables correlate point by point (models/dml/README.md).
double file_correlation(const DispersionSpec& spec, const models::Vehicle& vehicle,
                        const Dispersion& a, const Dispersion& b) {
  if (a.dml_slot != b.dml_slot || a.dml_group == b.dml_group) return 0.0;
  const dml::Correlation& c = vehicle.dml_models()[a.dml_slot].model->correlation();
  const double rho = c.matrix[a.dml_group * c.members.size() + b.dml_group];
  if (rho == 0.0) return 0.0;
  if (a.dml_point.empty() != b.dml_point.empty()) {
    fail(spec, a.line,
         a.parameter + " and " + b.parameter +
             ": a correlation between a variable and a table cannot be sampled point by point");
  }
  return a.dml_point == b.dml_point ? rho : 0.0;
}

// L with L L^T = C: Cholesky, or from the eigen decomposition when C is only semidefinite (a
// file may correlate two uncertainties fully).
void factorise(DispersionSpec& spec) {
  const Eigen::LLT<Eigen::MatrixXd> llt(spec.correlation);
  if (llt.info() == Eigen::Success) {
    spec.cholesky = llt.matrixL();
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(spec.correlation);
  if (es.eigenvalues().minCoeff() < -1e-12) {
    throw CaseError(spec.source +
                    ": the correlation matrix of [correlation] and the DAVE-ML files' "
                    "correlations is not positive semidefinite");
  }
  spec.cholesky = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

void resolve_explicit(DispersionSpec& spec, const models::Vehicle& vehicle) {
  for (Dispersion& d : spec.parameters) {
    if (!runner::is_dml_parameter(d.parameter)) continue;
    runner::DmlTarget t;
    try {
      t = runner::find_dml_parameter(vehicle, d.parameter);
    } catch (const std::invalid_argument& e) {
      fail(spec, d.line, e.what());
    }
    d.nominal = t.uncertain ? t.uncertain->neutral_sample() : 0.0;
    if (d.distribution == Distribution::truncnormal &&
        !(d.low <= d.nominal && d.nominal <= d.high)) {
      fail(
          spec, d.line,
          d.parameter + ": the nominal value " + exact_text(d.nominal) + " is outside [LOW, HIGH]");
    }
  }
}

bool listed(const DispersionSpec& spec, std::size_t count, const std::string& name) {
  return std::any_of(spec.parameters.begin(), spec.parameters.begin() + static_cast<long>(count),
                     [&](const Dispersion& d) { return d.parameter == name; });
}

}  // namespace

bool has_dml(const DispersionSpec& spec) {
  return !spec.dml_uncertainty.empty() ||
         std::any_of(spec.parameters.begin(), spec.parameters.end(),
                     [](const Dispersion& d) { return runner::is_dml_parameter(d.parameter); });
}

void resolve_dml(DispersionSpec& spec, const models::Vehicle& vehicle) {
  resolve_explicit(spec, vehicle);
  if (spec.dml_uncertainty.empty()) return;
  const std::size_t given = spec.parameters.size();
  std::vector<bool> used(spec.dml_uncertainty.size(), false);
  const auto refs = vehicle.dml_models();
  std::string models;
  for (std::size_t slot = 0; slot < refs.size(); ++slot) {
    const dml::Model& m = *refs[slot].model;
    models += (models.empty() ? "" : ", ") + m.model_name();
    for (const dml::UncertainParameter& p : m.uncertain_parameters()) {
      if (!selected(spec.dml_uncertainty, m.model_name(), p, used)) continue;
      if (listed(spec, given, p.name)) continue;  // its own line in [dispersion] wins
      spec.parameters.push_back(from_file(p, slot, spec.dml_uncertainty_line));
    }
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) {
      fail(spec, spec.dml_uncertainty_line,
           "dml_uncertainty: \"" + spec.dml_uncertainty[i] + "\" selects no <uncertainty> of " +
               "vehicle " + vehicle.name() + "'s DAVE-ML models (" +
               (models.empty() ? "it has none that runs can perturb" : models) + ")");
    }
  }
  const auto n = static_cast<Eigen::Index>(spec.parameters.size());
  const auto g = static_cast<Eigen::Index>(given);
  Eigen::MatrixXd c = Eigen::MatrixXd::Identity(n, n);
  c.topLeftCorner(g, g) = spec.correlation;
  for (Eigen::Index i = g; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      c(i, j) = c(j, i) =
          file_correlation(spec, vehicle, spec.parameters[static_cast<std::size_t>(i)],
                           spec.parameters[static_cast<std::size_t>(j)]);
    }
  }
  spec.correlation = c;
  factorise(spec);
}

}  // namespace gnomon::montecarlo
