#include "adjoint/reverse_products.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "models/eom/system.hpp"
#include "sensitivity/initial_tangent.hpp"
#include "sensitivity/parameters.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"

namespace gnomon::adjoint {

namespace {
constexpr std::uint32_t kWindow = static_cast<std::uint32_t>(kMaxDerivatives);

// d(f_i)/d(seed k) at [i * seeds + k], from a tap pass's directions.
std::vector<double> seed_columns(const std::vector<AD>& yd, std::size_t seeds) {
  std::vector<double> out(yd.size() * seeds, 0.0);
  for (std::size_t i = 0; i < yd.size(); ++i) {
    const auto& d = yd[i].derivatives();
    const auto count = std::min(seeds, static_cast<std::size_t>(d.size()));
    for (std::size_t k = 0; k < count; ++k) out[i * seeds + k] = d[static_cast<Eigen::Index>(k)];
  }
  return out;
}

// The same by the chain: d(f_i)/d(output j) (fo) times the tap's d(output)/d(seed) rows.
std::vector<double> chained_columns(const dml::AdjointTap& tap, const std::vector<double>& fo,
                                    std::size_t n, std::size_t first_output, std::size_t outputs,
                                    std::size_t seeds) {
  std::vector<double> out(n * seeds, 0.0);
  for (const dml::AdjointTap::Block& b : tap.blocks) {
    for (std::uint32_t o = 0; o < b.output_count; ++o) {
      const std::size_t j = b.direction - first_output + o;
      for (std::uint32_t s = 0; s < b.seed_count; ++s) {
        const double row = tap.rows[b.row_begin + o * b.seed_count + s];
        for (std::size_t i = 0; i < n; ++i)
          out[i * seeds + b.seed_begin + s] += fo[i * outputs + j] * row;
      }
    }
  }
  return out;
}

bool same_seeds(const std::vector<dml::AdjointTap::Seed>& a,
                const std::vector<dml::AdjointTap::Seed>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.owner == y.owner && x.var == y.var;
  });
}

// Row by row (the rows' scales differ: positions' rates, angular accelerations), to 1e-10 of
// the row's largest.
bool rows_agree(const std::vector<double>& a, const std::vector<double>& b, std::size_t n,
                std::size_t seeds) {
  for (std::size_t i = 0; i < n; ++i) {
    double scale = 0.0;
    for (std::size_t k = 0; k < seeds; ++k) scale = std::max(scale, std::abs(b[i * seeds + k]));
    for (std::size_t k = 0; k < seeds; ++k) {
      if (std::abs(a[i * seeds + k] - b[i * seeds + k]) > 1e-10 * scale) return false;
    }
  }
  return true;
}
}  // namespace

std::vector<std::vector<std::uint8_t>> tap_seeds(const GradientProblem& problem) {
  const auto refs = problem.nominal.vehicle->dml_models();
  std::vector<std::vector<std::uint8_t>> seeded(refs.size());
  for (std::size_t i = 0; i < problem.names.size(); ++i) {
    if (!problem.is_dml[i]) continue;
    const DmlParameter& d = problem.dml[problem.where[i]];
    const dml::Model& m = *refs[d.slot].model;
    auto& flags = seeded[d.slot];
    flags.resize(m.variables().size(), 0);
    flags[d.table_point ? m.index(m.tables()[d.index].output) : d.index] = 1;
  }
  return seeded;
}

models::Perturbations tapped_perturbations(const simulator::Scenario& sc,
                                           const std::vector<std::vector<std::uint8_t>>& seeded,
                                           dml::AdjointTap& tap) {
  const auto refs = sc.vehicle->dml_models();
  models::Perturbations out = sc.dml_perturbations;
  out.resize(refs.size());
  for (std::size_t slot = 0; slot < refs.size() && slot < seeded.size(); ++slot) {
    if (seeded[slot].empty()) continue;
    auto p = out[slot] ? std::make_shared<dml::Perturbation>(*out[slot])
                       : std::make_shared<dml::Perturbation>(*refs[slot].model);
    p->set_tap(&tap, &seeded[slot], static_cast<std::uint32_t>(slot));
    out[slot] = std::move(p);
  }
  return out;
}

ReverseProducts::ReverseProducts(const GradientProblem& problem)
    : problem_(problem), sc_(problem.nominal) {
  const models::Vehicle& vehicle = *sc_.vehicle;
  n_ = eom::state_size(sc_.environment, vehicle);
  const auto refs = vehicle.dml_models();
  seeded_ = tap_seeds(problem);
  var_param_.resize(refs.size());
  point_param_.resize(refs.size());
  for (std::size_t i = 0; i < problem.names.size(); ++i) {
    if (!problem.is_dml[i]) continue;
    const DmlParameter& d = problem.dml[problem.where[i]];
    const dml::Model& m = *refs[d.slot].model;
    if (d.table_point) {
      const dml::TableInfo& table = m.tables()[d.index];
      auto& points = point_param_[d.slot];
      points.resize(m.tables().size());
      std::size_t count = 1;
      for (const std::size_t k : table.dims) count *= k;
      points[d.index].resize(count, -1);
      points[d.index][d.flat] = static_cast<std::int32_t>(i);
    } else {
      var_param_[d.slot].resize(m.variables().size(), -1);
      var_param_[d.slot][d.index] = static_cast<std::int32_t>(i);
    }
  }
  const models::Perturbations perturbations = tapped_perturbations(sc_, seeded_, tap_);
  run_ = vehicle.make_run_state(sc_.vehicle_parameters, perturbations);

  const sensitivity::Problem& cp = problem.case_params;
  for (std::size_t i = 0; i < problem.names.size(); ++i) {
    if (problem.is_dml[i]) continue;
    const std::size_t j = problem.where[i];
    const sensitivity::PerturbedScenarios& ps = cp.perturbed[j];
    CaseParam c;
    c.name = i;
    c.h = cp.parameters[j].step;
    const auto side = [](Side& s, const simulator::Scenario& built) {
      s.scenario = &built;
      s.run = built.vehicle->make_run_state(built.vehicle_parameters, built.dml_perturbations);
      s.events = built.vehicle->vehicle_events(built.dml_perturbations);
    };
    side(c.plus, ps.plus);
    side(c.minus, ps.minus);
    const std::size_t slots = sc_.vehicle_parameters.size();
    if (ps.plus.vehicle_parameters.size() != slots || ps.minus.vehicle_parameters.size() != slots ||
        eom::state_size(ps.plus.environment, *ps.plus.vehicle) != n_ ||
        eom::state_size(ps.minus.environment, *ps.minus.vehicle) != n_) {
      throw std::invalid_argument("--params " + problem.names[i] +
                                  ": changes the vehicle's parameters or states");
    }
    std::vector<double> dp(slots);
    bool any = false;
    for (std::size_t k = 0; k < slots; ++k) {
      dp[k] = (ps.plus.vehicle_parameters[k] - ps.minus.vehicle_parameters[k]) / (2.0 * c.h);
      any = any || dp[k] != 0.0;
    }
    c.rhs_dependent = !cp.parameters[j].initial_only || any;
    c.tangent = c.rhs_dependent && cp.parameters[j].through_parameters;
    if (c.tangent) tangents_.push_back(case_.size());
    dparam_.push_back(std::move(dp));
    case_.push_back(std::move(c));
  }
  find_event_params();
  read_.assign(problem.names.size(), 0);
  ya_.resize(n_);
  yd_.resize(n_);
  cols_.resize(runner::nasa_columns().size());
  extras_.resize(simulator::num_output_columns(*sc_.vehicle) - cols_.size());
  fa_.resize(n_);
  fb_.resize(n_);
  row_a_.resize(simulator::num_output_columns(vehicle));
  row_b_.resize(row_a_.size());
}

void ReverseProducts::find_event_params() {
  const std::vector<models::VehicleEvent> nominal =
      sc_.vehicle->vehicle_events(sc_.dml_perturbations);
  if (nominal.empty()) return;
  const std::vector<double> x0 = sc_.vehicle->initial_vehicle_states();
  for (std::size_t i = 0; i < problem_.names.size(); ++i) {
    if (!problem_.is_dml[i]) continue;
    const DmlParameter& d = problem_.dml[problem_.where[i]];
    EventParam e;
    e.name = i;
    e.h = d.step;
    e.plus = sc_.vehicle->vehicle_events(offset_perturbations(sc_, d, d.step));
    e.minus = sc_.vehicle->vehicle_events(offset_perturbations(sc_, d, -d.step));
    bool moves = false;
    for (std::size_t k = 0; k < nominal.size(); ++k) {
      if (e.plus[k].values_si == nominal[k].values_si &&
          e.minus[k].values_si == nominal[k].values_si) {
        continue;
      }
      moves = true;
      // What a set run parameter does afterwards would need its derivative carried through
      // the right-hand side, as case parameters' are; not done for DAVE-ML ones.
      std::vector<double> xa = x0, xb = x0, pa = sc_.vehicle_parameters, pb = pa;
      e.plus[k].apply(0.0, xa, pa);
      e.minus[k].apply(0.0, xb, pb);
      if (pa != pb) {
        throw std::invalid_argument("--params " + problem_.names[i] +
                                    ": moves the value the event " + nominal[k].name +
                                    " sets a run parameter to, which the adjoint does not "
                                    "differentiate (docs/adjoint.md); gnomon sensitivity does");
      }
    }
    if (moves) event_dml_.push_back(std::move(e));
  }
}

void ReverseProducts::begin_noting() {
  if (!noting_reads_) return;
  chain_valid_ = false;
  tap_.clear();
  tap_.recording = true;
  tap_.window_size = 0;
}

void ReverseProducts::end_noting() {
  if (!noting_reads_) return;
  tap_.recording = false;
  for (const dml::AdjointTap::Seed& seed : tap_.seeds) {
    const auto& tables = point_param_[seed.owner];
    if (seed.table >= tables.size() || tables[seed.table].empty()) continue;
    for (std::uint32_t i = 0; i < seed.point_count; ++i) {
      const std::int32_t name = tables[seed.table][tap_.points[seed.point_begin + i]];
      if (name >= 0) read_[static_cast<std::size_t>(name)] = 1;
    }
  }
}

void ReverseProducts::f(double t, std::span<const double> y, std::span<double> ydot) {
  begin_noting();
  eom::derivatives<double>(sc_.environment, *sc_.vehicle, run_, t, y, ydot, snap_);
  end_noting();
}

void ReverseProducts::jacobian(double t, std::span<const double> y, Eigen::MatrixXd& jac) {
  begin_noting();
  eom::jacobian(sc_.environment, *sc_.vehicle, run_, t, y, jac, jac_scratch_);
  end_noting();
}

void ReverseProducts::backward_jacobian(double t, std::span<const double> y, Eigen::MatrixXd& jac) {
  if (chain_state_ == 0) chain_state_ = chain_agrees(t, y, jac) ? 1 : -1;
  if (chain_state_ > 0 && chain_pass(t, y, jac)) return;
  chain_state_ = -1;
  chain_valid_ = false;
  eom::jacobian(sc_.environment, *sc_.vehicle, run_, t, y, jac, jac_scratch_);
}

void ReverseProducts::seed_tangents(std::size_t width) {
  if (tangents_.empty()) return;
  const std::size_t slots = run_.parameters.size();
  ptan_.width = width;
  ptan_.d.assign(slots * width, 0.0);
  for (std::size_t k = 0; k < tangents_.size(); ++k) {
    const std::vector<double>& dp = dparam_[tangents_[k]];
    for (std::size_t slot = 0; slot < slots && slot < dp.size(); ++slot) {
      ptan_.d[slot * width + n_ + k] = dp[slot];
    }
  }
  run_.parameter_tangents = &ptan_;
}

bool ReverseProducts::chain_pass(double t, std::span<const double> y, Eigen::MatrixXd& jac) {
  chain_valid_ = false;
  const auto n = static_cast<Eigen::Index>(n_);
  const auto nk = static_cast<Eigen::Index>(tangents_.size());
  if (problem_.dml.empty() || n + nk >= chain_width_) return false;
  tap_.clear();
  tap_.recording = true;
  tap_.chain = true;
  tap_.output_direction = static_cast<std::uint32_t>(n + nk);
  for (std::size_t k = 0; k < n_; ++k) {
    ya_[k].value() = y[k];
    ya_[k].derivatives() = Derivatives::Unit(chain_width_, static_cast<Eigen::Index>(k));
  }
  seed_tangents(static_cast<std::size_t>(chain_width_));
  eom::derivatives<AD>(sc_.environment, *sc_.vehicle, run_, t, ya_, yd_, snap_ad_);
  run_.parameter_tangents = nullptr;
  tap_.recording = false;
  tap_.chain = false;
  const auto outputs = static_cast<Eigen::Index>(tap_.output_direction) - n - nk;
  jac.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& d = yd_[static_cast<std::size_t>(i)].derivatives();
    for (Eigen::Index c = 0; c < n; ++c) jac(i, c) = c < d.size() ? d[c] : 0.0;
  }
  if (tap_.overflow || n + nk + outputs > chain_width_) {
    // More tapped outputs than the last pass had: once more at full width.
    if (chain_width_ >= kMaxDerivatives) return false;
    chain_width_ = kMaxDerivatives;
    return chain_pass(t, y, jac);
  }
  outputs_ = static_cast<std::size_t>(outputs);
  fo_.resize(n_ * outputs_);
  go_.resize(outputs_);
  fk_.resize(n_ * tangents_.size());
  for (std::size_t i = 0; i < n_; ++i) {
    const auto& d = yd_[i].derivatives();
    const auto at = [&](Eigen::Index c) { return c < d.size() ? d[c] : 0.0; };
    for (std::size_t k = 0; k < tangents_.size(); ++k) {
      fk_[i * tangents_.size() + k] = at(n + static_cast<Eigen::Index>(k));
    }
    for (std::size_t j = 0; j < outputs_; ++j) {
      fo_[i * outputs_ + j] = at(n + nk + static_cast<Eigen::Index>(j));
    }
  }
  // The next passes carry just the state's, the tangents' and the outputs' directions (an
  // evaluation taps the same models every time).
  chain_width_ = n + nk + std::max<Eigen::Index>(outputs, 1);
  chain_t_ = t;
  chain_y_.assign(y.begin(), y.end());
  chain_valid_ = true;
  return true;
}

bool ReverseProducts::chain_agrees(double t, std::span<const double> y, Eigen::MatrixXd& jac) {
  if (problem_.dml.empty()) return false;
  tap_pass(t, y, 0, false);
  const std::size_t seeds = tap_.seeds.size();
  if (seeds == 0 || seeds > static_cast<std::size_t>(tap_.window_size)) return false;
  const std::vector<double> direct = seed_columns(yd_, seeds);
  const std::vector<dml::AdjointTap::Seed> direct_seeds = tap_.seeds;
  if (!chain_pass(t, y, jac) || !same_seeds(tap_.seeds, direct_seeds)) return false;
  return rows_agree(chained_columns(tap_, fo_, n_, n_ + tangents_.size(), outputs_, seeds), direct,
                    n_, seeds);
}

void ReverseProducts::chain_products(std::span<const double> lambda, double scale,
                                     std::span<double> out) {
  for (std::size_t j = 0; j < outputs_; ++j) {
    double g = 0.0;
    for (std::size_t i = 0; i < n_; ++i) g += lambda[i] * fo_[i * outputs_ + j];
    go_[j] = g;
  }
  for (std::size_t k = 0; k < tangents_.size(); ++k) {
    double g = 0.0;
    for (std::size_t i = 0; i < n_; ++i) g += lambda[i] * fk_[i * tangents_.size() + k];
    out[case_[tangents_[k]].name] += scale * g;
  }
  for (const dml::AdjointTap::Block& b : tap_.blocks) {
    const double* g_out = go_.data() + (b.direction - n_ - tangents_.size());
    for (std::uint32_t s = 0; s < b.seed_count; ++s) {
      double g = 0.0;
      for (std::uint32_t o = 0; o < b.output_count; ++o) {
        g += g_out[o] * tap_.rows[b.row_begin + o * b.seed_count + s];
      }
      scatter(b.seed_begin + s, scale * g, out);
    }
  }
}

std::vector<std::size_t> ReverseProducts::integrated_params() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < problem_.names.size(); ++i) {
    const bool point = problem_.is_dml[i] && problem_.dml[problem_.where[i]].table_point;
    if (!point || read_[i]) out.push_back(i);
  }
  return out;
}

void ReverseProducts::tap_pass(double t, std::span<const double> y, std::uint32_t w0, bool column) {
  chain_valid_ = false;
  tap_.clear();
  tap_.recording = true;
  tap_.first_direction = 0;
  tap_.window_begin = w0;
  tap_.window_size = width_;
  for (std::size_t k = 0; k < n_; ++k) {
    ya_[k].value() = y[k];
    ya_[k].derivatives() = Derivatives::Zero(width_);
  }
  eom::derivatives<AD>(sc_.environment, *sc_.vehicle, run_, t, ya_, yd_, snap_ad_);
  tap_.recording = false;
  if (column) fill_columns(t);
  // The next passes carry as many directions as this one had seeds (an evaluation seeds the
  // same variables every time), within one AD value's capacity.
  width_ = std::clamp<std::uint32_t>(static_cast<std::uint32_t>(tap_.seeds.size()), 1, kWindow);
}

void ReverseProducts::scatter(std::size_t k, double g, std::span<double> out) const {
  if (g == 0.0) return;
  const dml::AdjointTap::Seed& seed = tap_.seeds[k];
  const auto& vars = var_param_[seed.owner];
  if (!vars.empty() && vars[seed.var] >= 0) out[static_cast<std::size_t>(vars[seed.var])] += g;
  const auto& tables = point_param_[seed.owner];
  if (seed.table >= tables.size() || tables[seed.table].empty()) return;
  const std::vector<std::int32_t>& points = tables[seed.table];
  for (std::uint32_t i = 0; i < seed.point_count; ++i) {
    const std::int32_t name = points[tap_.points[seed.point_begin + i]];
    if (name >= 0) out[static_cast<std::size_t>(name)] += g * tap_.weights[seed.point_begin + i];
  }
}

void ReverseProducts::follow(const CaseParam& c, Side& side, double sign, std::size_t j) const {
  for (std::size_t k = 0; k < dparam_[j].size(); ++k) {
    side.run.parameters[k] = run_.parameters[k] + sign * c.h * dparam_[j][k];
  }
}

void ReverseProducts::add_lambda_fp(double t, std::span<const double> y,
                                    std::span<const double> lambda, double scale,
                                    std::span<double> out) {
  const bool chained =
      chain_valid_ && t == chain_t_ && std::equal(y.begin(), y.end(), chain_y_.begin());
  if (chained) {
    chain_products(lambda, scale, out);
  } else if (!problem_.dml.empty()) {
    std::uint32_t w0 = 0;
    do {
      tap_pass(t, y, w0, false);
      const auto seeds = static_cast<std::uint32_t>(tap_.seeds.size());
      const std::uint32_t window = tap_.window_size;
      const std::uint32_t end = std::min(seeds, w0 + window);
      for (std::uint32_t k = w0; k < end; ++k) {
        const auto d = static_cast<Eigen::Index>(k - w0);
        double g = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
          const auto& der = yd_[i].derivatives();
          if (der.size() > d) g += lambda[i] * der[d];
        }
        scatter(k, scale * g, out);
      }
      w0 += window;
    } while (w0 < tap_.seeds.size());
  }
  for (std::size_t j = 0; j < case_.size(); ++j) {
    CaseParam& c = case_[j];
    if (!c.rhs_dependent || (chained && c.tangent)) continue;
    follow(c, c.plus, +1.0, j);
    follow(c, c.minus, -1.0, j);
    eom::derivatives<double>(c.plus.scenario->environment, *c.plus.scenario->vehicle, c.plus.run, t,
                             y, fa_, snap_);
    eom::derivatives<double>(c.minus.scenario->environment, *c.minus.scenario->vehicle, c.minus.run,
                             t, y, fb_, snap_);
    double g = 0.0;
    for (std::size_t i = 0; i < n_; ++i) g += lambda[i] * (fa_[i] - fb_[i]);
    out[c.name] += scale * g / (2.0 * c.h);
  }
}

double ReverseProducts::column(double t, std::span<const double> y, std::size_t c,
                               std::span<double> dc_dy, std::span<double> out) {
  if (c == 0) {
    std::fill(dc_dy.begin(), dc_dy.end(), 0.0);
    return t;
  }
  double value = 0.0;
  for (std::size_t first = 0; first < n_; first += kWindow) {
    const std::size_t width = std::min<std::size_t>(kWindow, n_ - first);
    for (std::size_t k = 0; k < n_; ++k) {
      ya_[k].value() = y[k];
      ya_[k].derivatives() = Derivatives::Zero(static_cast<Eigen::Index>(width));
      if (k >= first && k < first + width) {
        ya_[k].derivatives()[static_cast<Eigen::Index>(k - first)] = 1.0;
      }
    }
    eom::derivatives<AD>(sc_.environment, *sc_.vehicle, run_, t, ya_, yd_, snap_ad_);
    fill_columns(t);
    value = column_of_pass(c).value();
    const auto& d = column_of_pass(c).derivatives();
    for (std::size_t jj = 0; jj < width; ++jj) {
      dc_dy[first + jj] =
          d.size() > static_cast<Eigen::Index>(jj) ? d[static_cast<Eigen::Index>(jj)] : 0.0;
    }
  }
  add_column_parameter_terms(t, y, c, out);
  return value;
}

void ReverseProducts::add_column_parameter_terms(double t, std::span<const double> y, std::size_t c,
                                                 std::span<double> out) {
  if (!problem_.dml.empty()) {
    std::uint32_t w0 = 0;
    do {
      tap_pass(t, y, w0, true);
      const auto seeds = static_cast<std::uint32_t>(tap_.seeds.size());
      const std::uint32_t window = tap_.window_size;
      const std::uint32_t end = std::min(seeds, w0 + window);
      const auto& d = column_of_pass(c).derivatives();
      for (std::uint32_t k = w0; k < end; ++k) {
        const auto at = static_cast<Eigen::Index>(k - w0);
        if (d.size() > at) scatter(k, d[at], out);
      }
      w0 += window;
    } while (w0 < tap_.seeds.size());
  }
  add_case_column_terms(t, y, c, true, out);
}

void ReverseProducts::add_case_column_terms(double t, std::span<const double> y, std::size_t c,
                                            bool with_dml, std::span<double> out) {
  for (std::size_t j = 0; j < case_.size(); ++j) {
    CaseParam& cp = case_[j];
    if (!cp.rhs_dependent || (cp.dml && !with_dml)) continue;
    follow(cp, cp.plus, +1.0, j);
    follow(cp, cp.minus, -1.0, j);
    simulator::output_row(cp.plus.scenario->environment, *cp.plus.scenario->vehicle, cp.plus.run, t,
                          y, row_a_, ydot_row_);
    simulator::output_row(cp.minus.scenario->environment, *cp.minus.scenario->vehicle, cp.minus.run,
                          t, y, row_b_, ydot_row_);
    out[cp.name] += (row_a_[c] - row_b_[c]) / (2.0 * cp.h);
  }
}

void ReverseProducts::fill_columns(double t) {
  runner::fill_nasa_columns<AD>(t, snap_ad_, cols_);
  sc_.vehicle->extra_columns_of_pass(snap_ad_.condition, std::span<AD>(extras_));
}

double ReverseProducts::column_rate(double t, std::span<const double> y, std::size_t c) {
  if (c == 0) return 1.0;
  const double e = sensitivity::trajectory_step(t);
  eom::derivatives<double>(sc_.environment, *sc_.vehicle, run_, t, y, fa_, snap_);
  std::vector<double> ya(n_), yb(n_);
  for (std::size_t k = 0; k < n_; ++k) {
    ya[k] = y[k] + e * fa_[k];
    yb[k] = y[k] - e * fa_[k];
  }
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t + e, ya, row_a_, ydot_row_);
  simulator::output_row(sc_.environment, *sc_.vehicle, run_, t - e, yb, row_b_, ydot_row_);
  return (row_a_[c] - row_b_[c]) / (2.0 * e);
}

std::vector<double> ReverseProducts::initial_sensitivity(std::size_t name) const {
  for (const CaseParam& c : case_) {
    if (c.name == name && !c.dml) {
      return sensitivity::initial_sensitivity(problem_.case_params.nominal, *c.plus.scenario,
                                              *c.minus.scenario, c.h);
    }
  }
  return std::vector<double>(n_, 0.0);
}

std::vector<double> ReverseProducts::event_time_derivatives(std::size_t index) const {
  std::vector<double> d(problem_.names.size(), 0.0);
  for (const CaseParam& c : case_) {
    d[c.name] =
        (c.plus.scenario->time_events.at(index).t_s - c.minus.scenario->time_events.at(index).t_s) /
        (2.0 * c.h);
  }
  return d;
}

void ReverseProducts::command_dparam(std::size_t index) {
  for (std::size_t j = 0; j < case_.size(); ++j) {
    const CaseParam& c = case_[j];
    const simulator::CommandEvent& plus = c.plus.scenario->time_events.at(index);
    const simulator::CommandEvent& minus = c.minus.scenario->time_events.at(index);
    for (std::size_t k = 0; k < plus.changes.size() && k < minus.changes.size(); ++k) {
      const double dv = (plus.changes[k].value_si - minus.changes[k].value_si) / (2.0 * c.h);
      double& dp = dparam_[j][plus.changes[k].slot];
      dp = plus.changes[k].increment ? dp + dv : dv;
    }
  }
}

void ReverseProducts::event_sides(double t, std::size_t i, std::size_t j,
                                  std::span<const double> xv, std::span<const double> params,
                                  const std::vector<double>& dparam, std::vector<double>& xa,
                                  std::vector<double>& xb, std::vector<double>& pa,
                                  std::vector<double>& pb) const {
  const CaseParam& c = case_[j];
  if (i >= c.plus.events.size() || i >= c.minus.events.size()) {
    throw std::invalid_argument("--params " + problem_.names[c.name] +
                                ": changes the vehicle's events");
  }
  xa.assign(xv.begin(), xv.end());
  xb.assign(xv.begin(), xv.end());
  pa.assign(params.begin(), params.end());
  pb.assign(params.begin(), params.end());
  for (std::size_t k = 0; k < pa.size() && k < dparam.size(); ++k) {
    pa[k] += c.h * dparam[k];
    pb[k] -= c.h * dparam[k];
  }
  c.plus.events[i].apply(t, xa, pa);
  c.minus.events[i].apply(t, xb, pb);
}

void ReverseProducts::event_dparam(double t, std::size_t i, std::span<const double> xv,
                                   std::span<const double> params) {
  std::vector<double> xa, xb, pa, pb;
  for (std::size_t j = 0; j < case_.size(); ++j) {
    event_sides(t, i, j, xv, params, dparam_[j], xa, xb, pa, pb);
    for (std::size_t k = 0; k < dparam_[j].size(); ++k) {
      dparam_[j][k] = (pa[k] - pb[k]) / (2.0 * case_[j].h);
    }
  }
}

ReverseProducts::EventTerms ReverseProducts::event_terms(
    double t, std::size_t i, std::span<const double> xv, std::span<const double> params,
    const std::vector<std::vector<double>>& dparam_before, std::span<const double> lv) const {
  EventTerms out;
  const std::size_t np = problem_.names.size();
  out.lambda_hp.assign(np, 0.0);
  out.g_p.assign(np, 0.0);
  out.d_delay.assign(np, 0.0);
  std::vector<double> xa, xb, pa, pb;
  // One differenced parameter's terms from its maps' results xa, xb and its events either side.
  const auto add = [&](std::size_t name, double h, const models::VehicleEvent& plus,
                       const models::VehicleEvent& minus) {
    double g = 0.0;
    for (std::size_t k = 0; k < lv.size(); ++k) g += lv[k] * (xa[k] - xb[k]);
    out.lambda_hp[name] += g / (2.0 * h);
    if (plus.g && minus.g) out.g_p[name] += (plus.g(t, xv) - minus.g(t, xv)) / (2.0 * h);
    out.d_delay[name] += (plus.then_delay_s - minus.then_delay_s) / (2.0 * h);
  };
  for (std::size_t j = 0; j < case_.size(); ++j) {
    const CaseParam& c = case_[j];
    event_sides(t, i, j, xv, params, dparam_before[j], xa, xb, pa, pb);
    add(c.name, c.h, c.plus.events[i], c.minus.events[i]);
  }
  // The event-moving DAVE-ML parameters' run parameters do not move before the event.
  for (const EventParam& e : event_dml_) {
    xa.assign(xv.begin(), xv.end());
    xb.assign(xv.begin(), xv.end());
    pa.assign(params.begin(), params.end());
    pb.assign(params.begin(), params.end());
    e.plus[i].apply(t, xa, pa);
    e.minus[i].apply(t, xb, pb);
    add(e.name, e.h, e.plus[i], e.minus[i]);
  }
  return out;
}

void ReverseProducts::difference_unreached(double t, std::span<const double> y) {
  if (problem_.dml.empty()) return;
  tap_pass(t, y, 0, false);
  std::vector<std::vector<std::uint8_t>> seen(seeded_.size());
  for (std::size_t s = 0; s < seeded_.size(); ++s) seen[s].resize(seeded_[s].size(), 0);
  for (const dml::AdjointTap::Seed& s : tap_.seeds) seen[s.owner][s.var] = 1;
  const auto refs = sc_.vehicle->dml_models();
  for (std::size_t i = 0; i < problem_.names.size(); ++i) {
    if (!problem_.is_dml[i]) continue;
    const DmlParameter& d = problem_.dml[problem_.where[i]];
    const dml::Model& m = *refs[d.slot].model;
    const std::size_t var = d.table_point ? m.index(m.tables()[d.index].output) : d.index;
    if (seen[d.slot][var]) continue;
    // Its seeds stay (the tap records nothing for it) and it joins the differenced ones, whose
    // event terms come from their own scenarios' events.
    std::erase_if(event_dml_, [i](const EventParam& e) { return e.name == i; });
    CaseParam c;
    c.name = i;
    c.h = d.step;
    c.rhs_dependent = true;
    c.dml = true;
    const auto side = [&](Side& s, double offset) {
      simulator::Scenario built = sc_;
      built.dml_perturbations = offset_perturbations(sc_, d, offset);
      offset_scenarios_.push_back(std::move(built));
      s.scenario = &offset_scenarios_.back();
      s.run = sc_.vehicle->make_run_state(sc_.vehicle_parameters,
                                          offset_scenarios_.back().dml_perturbations);
      s.events = sc_.vehicle->vehicle_events(offset_scenarios_.back().dml_perturbations);
    };
    side(c.plus, c.h);
    side(c.minus, -c.h);
    dparam_.emplace_back(sc_.vehicle_parameters.size(), 0.0);
    case_.push_back(std::move(c));
  }
}

}  // namespace gnomon::adjoint
