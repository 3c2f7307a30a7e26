#include "studies/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "validation/resample.hpp"

namespace gnomon::harness {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The same tolerances as validation::compare.
constexpr double kParticipantSnap = 1e-6;
constexpr double kOursSnap = 1e-9;
constexpr double kEdge = 1e-5;

}  // namespace

std::vector<double> grid_times(double t_end_s) {
  std::vector<double> grid;
  if (!(t_end_s >= -kEdge)) return grid;
  const auto n = static_cast<std::size_t>(
                     std::floor(std::max(t_end_s, 0.0) / kGridStep_s + kEdge / kGridStep_s)) +
                 1;
  grid.reserve(n);
  for (std::size_t k = 0; k < n; ++k) grid.push_back(static_cast<double>(k) * kGridStep_s);
  return grid;
}

double end_time(const validation::Table& table) {
  const auto* t = table.find("time");
  return t && !t->empty() ? t->back() : kNaN;
}

double common_end(const std::vector<validation::Table>& tables) {
  double end = std::numeric_limits<double>::infinity();
  for (const auto& t : tables) end = std::min(end, end_time(t));
  return tables.empty() ? kNaN : end;
}

std::vector<double> sample(const validation::Table& table, std::string_view column,
                           const std::vector<double>& grid, bool ours) {
  std::vector<double> out(grid.size(), kNaN);
  const auto* times = table.find("time");
  const auto* values = table.find(column);
  if (!times || !values) return out;
  const double snap = ours ? kOursSnap : kParticipantSnap;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (const auto at = validation::locate(*times, grid[k], snap, kEdge)) {
      out[k] = validation::value_at(*values, *at);
    }
  }
  return out;
}

Band participant_band(const validation::ColumnSpec& spec,
                      const std::vector<validation::Table>& participants,
                      const std::vector<double>& grid) {
  std::vector<std::vector<double>> series;
  for (const auto& p : participants) {
    if (p.find(spec.name)) series.push_back(sample(p, spec.name, grid, false));
  }
  Band band;
  band.participants = static_cast<int>(series.size());
  band.median.assign(grid.size(), kNaN);
  band.min.assign(grid.size(), kNaN);
  band.max.assign(grid.size(), kNaN);
  band.envelope.assign(grid.size(), spec.floor);
  double running = 0.0;
  std::vector<double> v;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    v.clear();
    for (const auto& s : series) {
      if (std::isnan(s[k])) continue;
      // Unwrapped against the first participant, so 179.9 and -179.9 are 0.2 deg apart.
      v.push_back(v.empty() ? s[k]
                            : v.front() + validation::column_difference(spec, s[k], v.front()));
    }
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      band.median[k] = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
      band.min[k] = v.front();
      band.max[k] = v.back();
      running = std::max(running, v.back() - v.front());
    }
    band.envelope[k] = std::max(running, spec.floor);
  }
  return band;
}

double difference(const validation::ColumnSpec& spec, double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return kNaN;
  return validation::column_difference(spec, a, b);
}

}  // namespace gnomon::harness
