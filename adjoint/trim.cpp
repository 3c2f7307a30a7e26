#include "adjoint/trim.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "adjoint/reverse_products.hpp"
#include "models/trim/level_flight.hpp"

namespace gnomon::adjoint {

namespace {

const simulator::TrimResult& trim_of(const GradientProblem& p) {
  if (!p.nominal.trim) {
    throw std::logic_error("adjoint: the trim's term for " + p.nominal.id +
                           ", which does not trim");
  }
  return *p.nominal.trim;
}

Eigen::Vector3d unknowns(const GradientProblem& p) {
  const simulator::TrimResult& t = trim_of(p);
  return {t.pitch_rad, t.controls.at(0), t.controls.at(1)};
}

}  // namespace

std::vector<std::uint8_t> read_by_trim(const GradientProblem& problem) {
  const simulator::Scenario& sc = problem.nominal;
  dml::AdjointTap tap;
  const std::vector<std::vector<std::uint8_t>> seeded = tap_seeds(problem);
  const models::Perturbations tapped = tapped_perturbations(sc, seeded, tap);
  tap.recording = true;
  trim::evaluate_level_trim(sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial,
                            unknowns(problem), tapped);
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
  const simulator::TrimResult& t = trim_of(problem);
  const Eigen::Vector3d z = unknowns(problem);
  sensitivity::Problem& cp = ext.case_params;
  if (cp.parameters.empty()) cp.nominal = sc;
  const std::string names[kTrimUnknowns] = {"trim:pitch", "trim:" + t.control_names.at(0),
                                            "trim:" + t.control_names.at(1)};
  // The scenario the trim would have built had it stopped at x: the pitch, the controls and
  // the [trim] result parameters read at x's state.
  const auto at = [&](const Eigen::Vector3d& x) {
    simulator::Scenario s = sc;
    s.initial.euler_rad[1] = x[0];
    s.vehicle_parameters = trim::level_trim_parameters(
        sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial, x, sc.dml_perturbations);
    return s;
  };
  for (std::size_t i = 0; i < kTrimUnknowns; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    sensitivity::Parameter par;
    par.name = names[i];
    par.nominal = z[k];
    par.scale = std::max(std::abs(z[k]), 1.0);
    par.step = sensitivity::kRelativeStep * par.scale;
    // The unknowns reach the right-hand side through the run parameters only (the controls,
    // the result parameters), which the adjoint's products difference.
    par.initial_only = true;
    Eigen::Vector3d plus = z, minus = z;
    plus[k] += par.step;
    minus[k] -= par.step;
    ext.names.push_back(par.name);
    ext.is_dml.push_back(false);
    ext.where.push_back(cp.parameters.size());
    cp.parameters.push_back(par);
    cp.perturbed.push_back({at(plus), at(minus)});
  }
  return ext;
}

void add_trim_term(const GradientProblem& problem, std::span<const double> dj_dz,
                   std::span<double> grad) {
  if (dj_dz.size() != kTrimUnknowns) throw std::logic_error("adjoint: dJ/dz of 3 unknowns");
  const simulator::Scenario& sc = problem.nominal;
  const Eigen::Vector3d z = unknowns(problem);
  const trim::TrimEvaluation e = trim::evaluate_level_trim(
      sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial, z, sc.dml_perturbations);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(e.jacobian.transpose());
  if (!lu.isInvertible()) {
    throw std::runtime_error(sc.id + ": the trim's Jacobian is singular at its solution");
  }
  const Eigen::Vector3d v = lu.solve(Eigen::Vector3d(dj_dz[0], dj_dz[1], dj_dz[2]));
  const std::vector<std::uint8_t> read = read_by_trim(problem);
  for (std::size_t j = 0; j < problem.names.size() && j < grad.size(); ++j) {
    if (!read[j]) continue;
    const DmlParameter& d = problem.dml[problem.where[j]];
    const auto residual = [&](double offset) {
      return trim::evaluate_level_trim(sc.environment, *sc.vehicle, sc.vehicle_parameters,
                                       sc.initial, z, offset_perturbations(sc, d, offset))
          .residual;
    };
    const Eigen::Vector3d r_p = (residual(d.step) - residual(-d.step)) / (2.0 * d.step);
    grad[j] -= v.dot(r_p);
  }
}

}  // namespace gnomon::adjoint
