#include "adjoint/trim.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "adjoint/reverse_products.hpp"
#include "scenario/trim_tangent.hpp"

namespace gnomon::adjoint {

namespace {

using runner::TrimForm;

TrimForm form_of(const GradientProblem& p) {
  if (!p.nominal.trim && !p.nominal.steady_trim) {
    throw std::logic_error("adjoint: the trim's term for " + p.nominal.id +
                           ", which does not trim");
  }
  return runner::trim_form(p.nominal);
}

}  // namespace

std::size_t trim_unknowns(const GradientProblem& problem) {
  return static_cast<std::size_t>(form_of(problem).z.size());
}

std::vector<std::uint8_t> read_by_trim(const GradientProblem& problem) {
  const simulator::Scenario& sc = problem.nominal;
  dml::AdjointTap tap;
  const std::vector<std::vector<std::uint8_t>> seeded = tap_seeds(problem);
  const models::Perturbations tapped = tapped_perturbations(sc, seeded, tap);
  const TrimForm form = form_of(problem);
  tap.recording = true;
  form.residual(tapped);
  tap.recording = false;
  // (slot, table) looked up at all, and (slot, table, point) touched.
  std::set<std::pair<std::uint32_t, std::uint32_t>> looked_up;
  std::set<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> touched;
  for (const dml::AdjointTap::Seed& seed : tap.seeds) {
    if (seed.point_count == 0) continue;
    looked_up.emplace(seed.owner, seed.table);
    for (std::uint32_t i = 0; i < seed.point_count; ++i) {
      touched.emplace(seed.owner, seed.table, tap.points[seed.point_begin + i]);
    }
  }
  std::vector<std::uint8_t> out(problem.names.size(), 0);
  for (std::size_t j = 0; j < problem.names.size(); ++j) {
    if (!problem.is_dml[j]) continue;
    const DmlParameter& d = problem.dml[problem.where[j]];
    if (!d.table_point) {
      out[j] = 1;
      continue;
    }
    const auto slot = static_cast<std::uint32_t>(d.slot);
    const auto table = static_cast<std::uint32_t>(d.index);
    out[j] = !looked_up.contains({slot, table}) ||
             touched.contains({slot, table, static_cast<std::uint32_t>(d.flat)});
  }
  return out;
}

GradientProblem with_trim_unknowns(const GradientProblem& problem) {
  GradientProblem ext = problem;
  const simulator::Scenario& sc = problem.nominal;
  const TrimForm form = form_of(problem);
  sensitivity::Problem& cp = ext.case_params;
  if (cp.parameters.empty()) cp.nominal = sc;
  for (Eigen::Index k = 0; k < form.z.size(); ++k) {
    sensitivity::Parameter par;
    par.name = "trim:" + form.names[static_cast<std::size_t>(k)];
    par.nominal = form.z[k];
    par.scale = std::max(std::abs(form.z[k]), 1.0);
    par.step = sensitivity::kRelativeStep * par.scale;
    // The unknowns reach the right-hand side through the run parameters only (the controls,
    // the result parameters), whose derivatives the adjoint's chained AD pass carries.
    par.initial_only = true;
    par.through_parameters = true;
    Eigen::VectorXd plus = form.z, minus = form.z;
    plus[k] += par.step;
    minus[k] -= par.step;
    ext.names.push_back(par.name);
    ext.is_dml.push_back(false);
    ext.where.push_back(cp.parameters.size());
    cp.parameters.push_back(par);
    cp.perturbed.push_back({form.scenario_at(plus, sc.dml_perturbations),
                            form.scenario_at(minus, sc.dml_perturbations)});
  }
  return ext;
}

void add_trim_term(const GradientProblem& problem, std::span<const double> dj_dz,
                   std::span<double> grad) {
  const simulator::Scenario& sc = problem.nominal;
  const TrimForm form = form_of(problem);
  const auto k = form.z.size();
  if (static_cast<Eigen::Index>(dj_dz.size()) != k) {
    throw std::logic_error("adjoint: dJ/dz of " + std::to_string(k) + " unknowns");
  }
  // v = R_z (R_z^T R_z)^-1 dJ/dz = Q R^-T dJ/dz with R_z = QR (R_z^-T dJ/dz when square).
  const Eigen::MatrixXd rz = form.jacobian();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(rz);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  if ((r.diagonal().array().abs() <= 1e-12 * r.diagonal().cwiseAbs().maxCoeff()).any()) {
    throw std::runtime_error(sc.id + ": the trim's Jacobian is singular at its solution");
  }
  const Eigen::VectorXd w = r.transpose().triangularView<Eigen::Lower>().solve(
      Eigen::Map<const Eigen::VectorXd>(dj_dz.data(), k));
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(rz.rows());
  padded.head(k) = w;
  const Eigen::VectorXd v = qr.householderQ() * padded;
  const std::vector<std::uint8_t> read = read_by_trim(problem);
  for (std::size_t j = 0; j < problem.names.size() && j < grad.size(); ++j) {
    if (!read[j]) continue;
    const DmlParameter& d = problem.dml[problem.where[j]];
    const Eigen::VectorXd r_p = (form.residual(offset_perturbations(sc, d, d.step)) -
                                 form.residual(offset_perturbations(sc, d, -d.step))) /
                                (2.0 * d.step);
    grad[j] -= v.dot(r_p);
  }
}

}  // namespace gnomon::adjoint
