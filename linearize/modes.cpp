#include "linearize/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gnomon::linearize {
namespace {

using Complex = std::complex<double>;

const std::vector<std::string> kLongitudinal = {"u", "w", "q", "theta", "altitude"};
const std::vector<std::string> kLateral = {"v", "p", "r", "phi", "psi"};

std::vector<Eigen::Index> indices_of(const LinearModel& m, const std::vector<std::string>& names,
                                     std::vector<std::string>& found) {
  std::vector<Eigen::Index> idx;
  for (const auto& n : names) {
    for (std::size_t i = 0; i < m.states.size(); ++i) {
      if (m.states[i].name == n) {
        idx.push_back(static_cast<Eigen::Index>(i));
        found.push_back(n);
      }
    }
  }
  return idx;
}

Eigen::MatrixXd block(const Eigen::MatrixXd& a, const std::vector<Eigen::Index>& idx) {
  const auto n = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd b(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) b(i, j) = a(idx[i], idx[j]);
  }
  return b;
}

std::vector<Complex> eigenvalues(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return {};
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalues: QR did not converge");
  const Eigen::VectorXcd ev = es.eigenvalues();
  return {ev.data(), ev.data() + ev.size()};
}

// One per mode: real eigenvalues and the member of each pair with Im > 0.
std::vector<Complex> one_per_mode(const std::vector<Complex>& ev) {
  std::vector<Complex> out;
  for (const Complex& l : ev) {
    if (l.imag() >= 0.0) out.push_back(l);
  }
  return out;
}

double relative_distance(Complex a, Complex b) {
  return std::abs(a - b) / std::max(std::abs(a), kEigenvalueFloor);
}

void by_magnitude_descending(std::vector<Complex>& v) {
  std::sort(v.begin(), v.end(), [](Complex a, Complex b) { return std::abs(a) > std::abs(b); });
}

void split(const std::vector<Complex>& ev, std::vector<Complex>& pairs,
           std::vector<Complex>& reals) {
  for (const Complex& l : one_per_mode(ev)) (l.imag() > 0.0 ? pairs : reals).push_back(l);
  by_magnitude_descending(pairs);
  by_magnitude_descending(reals);
}

// Complex pairs by frequency: short period, then phugoid. A short period split into two real
// roots (both faster than the one pair) leaves the pair as the phugoid. With the altitude state
// the slowest real root is the height mode.
std::vector<Mode> name_longitudinal(const std::vector<Complex>& ev, bool with_altitude) {
  std::vector<Complex> pairs, reals;
  split(ev, pairs, reals);
  std::vector<Mode> modes;
  std::size_t used_reals = 0;
  if (pairs.size() == 1 && reals.size() >= 2 && std::abs(reals[1]) > std::abs(pairs[0])) {
    modes.push_back(make_mode("short period (real)", reals[0]));
    modes.push_back(make_mode("short period (real)", reals[1]));
    used_reals = 2;
    modes.push_back(make_mode("phugoid", pairs[0]));
  } else {
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const char* name = i == 0 ? "short period" : i == 1 ? "phugoid" : "longitudinal oscillation";
      modes.push_back(make_mode(name, pairs[i]));
    }
  }
  for (std::size_t i = used_reals; i < reals.size(); ++i) {
    const bool last = i + 1 == reals.size();
    modes.push_back(make_mode(with_altitude && last ? "height" : "longitudinal real", reals[i]));
  }
  return modes;
}

// The fastest pair is the Dutch roll; real roots by magnitude: roll subsidence, spiral, and with
// the heading state the (near-)zero heading mode.
std::vector<Mode> name_lateral(const std::vector<Complex>& ev, bool with_heading) {
  std::vector<Complex> pairs, reals;
  split(ev, pairs, reals);
  std::vector<Mode> modes;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    modes.push_back(make_mode(i == 0 ? "Dutch roll" : "lateral oscillation", pairs[i]));
  }
  for (std::size_t i = 0; i < reals.size(); ++i) {
    const bool last = i + 1 == reals.size();
    std::string name = i == 0 ? "roll subsidence" : i == 1 ? "spiral" : "lateral real";
    if (with_heading && last && i >= 2) name = "heading";
    modes.push_back(make_mode(name, reals[i]));
  }
  return modes;
}

// Every mode of a, named after the state with the largest eigenvector component.
std::vector<Mode> dominant_state_modes(const LinearModel& m, const std::vector<Complex>& skip) {
  std::vector<Mode> modes;
  if (m.A.rows() == 0) return modes;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(m.A, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalues: QR did not converge");
  std::vector<Complex> left = skip;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const Complex l = es.eigenvalues()[k];
    // Each block eigenvalue accounts for its nearest full-matrix eigenvalue.
    auto near = std::min_element(left.begin(), left.end(), [&](Complex a, Complex b) {
      return std::abs(a - l) < std::abs(b - l);
    });
    if (near != left.end() && relative_distance(*near, l) <= kCouplingTolerance) {
      left.erase(near);
      continue;
    }
    if (l.imag() < 0.0) continue;
    Eigen::Index i = 0;
    es.eigenvectors().col(k).cwiseAbs().maxCoeff(&i);
    modes.push_back(make_mode("mode (" + m.states[static_cast<std::size_t>(i)].name + ")", l));
  }
  return modes;
}

double coupling_shift(const std::vector<Complex>& blocks, const std::vector<Complex>& coupled) {
  double worst = 0.0;
  for (const Complex& b : blocks) {
    double best = std::numeric_limits<double>::infinity();
    for (const Complex& c : coupled) best = std::min(best, relative_distance(b, c));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

Mode make_mode(std::string name, Complex l) {
  Mode m;
  m.name = std::move(name);
  m.eigenvalue = l;
  m.frequency_rad_s = std::abs(l);
  if (m.frequency_rad_s > 0.0) m.damping = -l.real() / m.frequency_rad_s;
  if (l.imag() > 0.0) m.period_s = 2.0 * std::numbers::pi / l.imag();
  if (l.real() != 0.0) m.time_to_half_or_double_s = std::numbers::ln2 / std::abs(l.real());
  return m;
}

ModeAnalysis analyse_modes(const LinearModel& m, bool aircraft) {
  ModeAnalysis a;
  if (!aircraft) {
    a.modes = dominant_state_modes(m, {});
    return a;
  }
  const std::vector<Eigen::Index> lon = indices_of(m, kLongitudinal, a.longitudinal);
  const std::vector<Eigen::Index> lat = indices_of(m, kLateral, a.lateral);
  if (lon.empty() && lat.empty()) {
    a.modes = dominant_state_modes(m, {});
    return a;
  }
  a.aircraft_split = true;
  const std::vector<Complex> ev_lon = eigenvalues(block(m.A, lon));
  const std::vector<Complex> ev_lat = eigenvalues(block(m.A, lat));
  std::vector<Eigen::Index> both = lon;
  both.insert(both.end(), lat.begin(), lat.end());
  std::vector<Complex> blocks = ev_lon;
  blocks.insert(blocks.end(), ev_lat.begin(), ev_lat.end());
  a.coupling_shift = coupling_shift(blocks, eigenvalues(block(m.A, both)));
  a.decoupled = a.coupling_shift <= kCouplingTolerance;
  if (!a.decoupled) {
    a.modes = dominant_state_modes(m, {});
    return a;
  }
  const auto has = [&](const std::vector<std::string>& v, const char* n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  a.modes = name_longitudinal(ev_lon, has(a.longitudinal, "altitude"));
  const std::vector<Mode> lateral = name_lateral(ev_lat, has(a.lateral, "psi"));
  a.modes.insert(a.modes.end(), lateral.begin(), lateral.end());
  const std::vector<Mode> rest = dominant_state_modes(m, blocks);
  a.modes.insert(a.modes.end(), rest.begin(), rest.end());
  return a;
}

}  // namespace gnomon::linearize
