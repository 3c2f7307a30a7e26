#include "validation/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "validation/columns.hpp"
#include "validation/resample.hpp"

namespace gnomon::validation {

namespace {

constexpr double kGridStep = 0.1;
constexpr double kParticipantSnap = 1e-6;  // 0.01 s files carry up to 9e-7 s of float jitter
constexpr double kOursSnap = 1e-9;         // our output is meant to land on the grid
constexpr double kEdge = 1e-5;             // float32 time stamps near 240 s are off by ~6e-6 s
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<double>& checked_time(const Table& table) {
  const auto* time = table.find("time");
  if (time == nullptr) throw ValidationError(table.source + ": no 'time' column");
  if (time->empty()) throw ValidationError(table.source + ": no rows");
  for (std::size_t i = 1; i < time->size(); ++i) {
    // A repeated time is allowed: event handling may emit the rows just before and after an event.
    if (!((*time)[i] >= (*time)[i - 1])) {
      std::ostringstream msg;
      msg << table.source << ": time decreases at data row " << i + 1 << " (t = " << (*time)[i]
          << " after " << (*time)[i - 1] << ")";
      throw ValidationError(msg.str());
    }
  }
  return *time;
}

std::string seconds(double t) {
  std::ostringstream s;
  s << t << " s";
  return s.str();
}

double median_of_sorted(const std::vector<double>& v) {
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using Locations = std::vector<std::optional<SamplePoint>>;  // one per grid point

struct Participant {
  const std::vector<double>* column;
  const Locations* where;
};

// The participants at one grid point, after unwrapping: median and [lo, hi].
struct Envelope {
  bool present = false;  // some participant has a value here
  double median = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

std::vector<Envelope> envelopes(const ColumnSpec& spec, const std::vector<Participant>& parts,
                                std::size_t grid_points) {
  std::vector<Envelope> env(grid_points);
  std::vector<double> values;
  for (std::size_t k = 0; k < grid_points; ++k) {
    values.clear();
    for (const auto& p : parts) {
      const auto& at = (*p.where)[k];
      if (!at) continue;
      const double v = value_at(*p.column, *at);
      // Unwrapping against the first participant keeps 179.9 and -179.9 0.2 deg apart.
      values.push_back(
          values.empty() ? v : values.front() + column_difference(spec, v, values.front()));
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    env[k] = {true, median_of_sorted(values), values.front(), values.back()};
  }
  return env;
}

// Largest spread within +-half grid points of each point (points without participants skipped).
std::vector<double> centred_window_max(const std::vector<Envelope>& env, std::size_t half) {
  const std::size_t n = env.size();
  std::vector<double> out(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t first = k > half ? k - half : 0;
    const std::size_t last = std::min(n - 1, k + half);
    for (std::size_t j = first; j <= last; ++j) {
      if (env[j].present) out[k] = std::max(out[k], env[j].hi - env[j].lo);
    }
  }
  return out;
}

// [lo, hi], widened symmetrically to the floor where the participants are closer than it: the
// floor is their printed resolution, so agreeing to the last digit is not a zero-width band.
bool within(const Envelope& e, double value, double floor) {
  const double pad = std::max(0.0, 0.5 * (floor - (e.hi - e.lo)));
  return value >= e.lo - pad && value <= e.hi + pad;
}

ColumnResult score_column(const ColumnSpec& spec, const std::vector<double>* ours,
                          const Locations& ours_where, const std::vector<Participant>& parts,
                          std::size_t grid_points) {
  ColumnResult res;
  res.column = std::string(spec.name);
  res.key = spec.key;
  res.t_worst = kNaN;
  res.t_worst_w = kNaN;
  res.participants = static_cast<int>(parts.size());
  if (ours == nullptr) {
    res.r = kInf;
    res.r_w = kInf;
    res.max_error = kNaN;
  }
  const auto env = envelopes(spec, parts, grid_points);
  const auto half = static_cast<std::size_t>(std::lround(kWindowHalfWidth_s / kGridStep));
  const auto window = centred_window_max(env, half);
  double running_spread = 0.0;
  bool scored = false;
  std::size_t with_participants = 0;
  std::size_t inside = 0;
  for (std::size_t k = 0; k < grid_points; ++k) {
    const Envelope& e = env[k];
    if (!e.present) continue;
    ++with_participants;
    const double spread = e.hi - e.lo;
    // The running maximum stops two crossing curves from pinching the envelope to zero width.
    running_spread = std::max(running_spread, spread);
    res.max_spread = std::max(res.max_spread, spread);
    if (ours == nullptr || !ours_where[k]) continue;

    const double t = static_cast<double>(k) * kGridStep;
    const double signed_error = column_difference(spec, value_at(*ours, *ours_where[k]), e.median);
    const double error = std::abs(signed_error);
    const bool finite = std::isfinite(error);
    const double ratio = finite ? error / std::max(running_spread, spec.floor) : kInf;
    const double ratio_w = finite ? error / std::max(window[k], spec.floor) : kInf;
    if (!scored || ratio > res.r) {
      res.r = ratio;
      res.t_worst = t;
    }
    if (!scored || ratio_w > res.r_w) {
      res.r_w = ratio_w;
      res.t_worst_w = t;
    }
    // Ours unwrapped next to the median, so a wrapped angle is tested on the participants' side.
    if (finite && within(e, e.median + signed_error, spec.floor)) ++inside;
    res.max_error = finite ? std::max(res.max_error, error) : kInf;
    scored = true;
  }
  if (!scored && ours != nullptr) {  // no grid point had both us and a participant
    res.r = kNaN;
    res.r_w = kNaN;
  }
  // Grid points where we have no value count as outside: a short run cannot raise its share.
  res.inside_fraction = with_participants > 0
                            ? static_cast<double>(inside) / static_cast<double>(with_participants)
                            : kNaN;
  return res;
}

const ColumnResult* worst_judged(const Report& report, double ColumnResult::*field, bool largest) {
  const ColumnResult* worst = nullptr;
  for (const auto& c : report.columns) {
    if (!report.judged(c)) continue;
    const double v = c.*field;
    const double w = worst == nullptr ? 0.0 : worst->*field;
    // A NaN (nothing compared) is the worst there is; the first NaN stays.
    if (worst == nullptr || (!std::isnan(w) && (std::isnan(v) || (largest ? v > w : v < w)))) {
      worst = &c;
    }
  }
  return worst;
}

}  // namespace

double Report::max_key_r() const {
  double worst = kNaN;
  for (const auto& c : columns) {
    if (!judged(c)) continue;
    if (std::isnan(c.r)) return kNaN;
    if (std::isnan(worst) || c.r > worst) worst = c.r;
  }
  return worst;
}

bool Report::inside() const {
  if (!complete) return false;
  bool any = false;
  for (const auto& c : columns) {
    if (!judged(c)) continue;
    any = true;
    if (!(c.r <= 1.0)) return false;  // NaN (nothing compared) counts as outside
  }
  return any;
}

Verdict Report::verdict() const {
  if (!complete) return Verdict::incomplete;
  if (worst_key_r() == nullptr) return Verdict::not_decided;
  return inside() ? Verdict::inside : Verdict::outside;
}

const ColumnResult* Report::worst_key_r() const {
  return worst_judged(*this, &ColumnResult::r, true);
}

const ColumnResult* Report::worst_key_r_w() const {
  return worst_judged(*this, &ColumnResult::r_w, true);
}

const ColumnResult* Report::lowest_key_inside_fraction() const {
  return worst_judged(*this, &ColumnResult::inside_fraction, false);
}

bool Report::r_w_goal_met() const {
  if (!complete) return false;
  const ColumnResult* worst = worst_key_r_w();
  return worst != nullptr && worst->r_w <= 1.0;
}

std::vector<const ColumnResult*> Report::non_key_over_one() const {
  std::vector<const ColumnResult*> out;
  for (const auto& c : columns) {
    if (!c.key && c.participants >= 2 && c.r > 1.0) out.push_back(&c);
  }
  return out;
}

std::vector<const ColumnResult*> Report::not_judged() const {
  std::vector<const ColumnResult*> out;
  for (const auto& c : columns) {
    if (c.participants < 2) out.push_back(&c);
  }
  return out;
}

namespace {

// Each participant's (checked) time column, and the last time they all reach.
struct ParticipantTimes {
  std::vector<const std::vector<double>*> columns;
  double common_end = kInf;
};

ParticipantTimes participant_times(const std::vector<Table>& participants) {
  ParticipantTimes t;
  for (const auto& p : participants) {
    t.columns.push_back(&checked_time(p));
    t.common_end = std::min(t.common_end, t.columns.back()->back());
  }
  return t;
}

// Notes how many grid points our run reaches only by interpolation, or not at all (then the
// report is incomplete).
void note_coverage(Report& report, const Locations& ours_where) {
  const auto grid_points = ours_where.size();
  const auto interpolated = std::count_if(ours_where.begin(), ours_where.end(),
                                          [](const auto& w) { return w && !w->exact; });
  const auto uncovered =
      std::count_if(ours_where.begin(), ours_where.end(), [](const auto& w) { return !w; });
  if (interpolated > 0) {
    report.notes.push_back("ours interpolated at " + std::to_string(interpolated) + " of " +
                           std::to_string(grid_points) + " grid points (no row within 1e-9 s)");
  }
  report.complete = uncovered == 0;
  if (uncovered > 0) {
    report.notes.push_back("ours has no value at " + std::to_string(uncovered) + " of " +
                           std::to_string(grid_points) + " grid points");
  }
}

}  // namespace

Report compare(const std::string& case_id, const Table& ours,
               const std::vector<Table>& participants, const CompareOptions& options) {
  if (participants.empty()) throw ValidationError(case_id + ": no participant trajectories");
  const auto& ours_time = checked_time(ours);

  const ParticipantTimes participant_ends = participant_times(participants);
  const double common_end = participant_ends.common_end;
  const std::vector<const std::vector<double>*>& part_times = participant_ends.columns;
  // Our own end does not shorten the comparison: a run that stops early is incomplete.
  double end = common_end;
  if (options.t_end > 0) end = std::min(end, options.t_end);
  if (end < -kEdge) throw ValidationError(case_id + ": nothing to compare before t = 0");

  // The tolerance admits an end that float jitter puts a hair below a grid time.
  const auto grid_points =
      static_cast<std::size_t>(std::floor(std::max(end, 0.0) / kGridStep + kEdge / kGridStep)) + 1;

  Report report;
  report.case_id = case_id;
  report.t_end = static_cast<double>(grid_points - 1) * kGridStep;
  report.ours_start = ours_time.front();
  report.ours_end = ours_time.back();

  auto locate_all = [grid_points](const std::vector<double>& times, double snap) {
    Locations where(grid_points);
    for (std::size_t k = 0; k < grid_points; ++k) {
      where[k] = locate(times, static_cast<double>(k) * kGridStep, snap, kEdge);
    }
    return where;
  };
  const Locations ours_where = locate_all(ours_time, kOursSnap);
  std::vector<Locations> part_where;
  for (const auto* times : part_times) part_where.push_back(locate_all(*times, kParticipantSnap));

  std::ostringstream range;
  range << "compared t = 0 to " << report.t_end << " s on the 0.1 s grid (participants' common end "
        << seconds(common_end) << ", ours ends " << seconds(ours_time.back()) << ")";
  report.notes.push_back(range.str());
  note_coverage(report, ours_where);

  std::string missing;
  for (const auto& spec : column_specs()) {
    std::vector<Participant> parts;
    for (std::size_t i = 0; i < participants.size(); ++i) {
      if (const auto* col = participants[i].find(spec.name)) parts.push_back({col, &part_where[i]});
    }
    if (parts.empty()) continue;
    const auto* ours_col = ours.find(spec.name);
    if (ours_col == nullptr) {
      missing += (missing.empty() ? "" : ", ") + std::string(spec.name);
      if (!spec.key) continue;  // a missing key column must fail the verdict, so it is kept
    }
    report.columns.push_back(score_column(spec, ours_col, ours_where, parts, grid_points));
  }
  if (!missing.empty()) report.notes.push_back("missing from ours: " + missing);
  return report;
}

}  // namespace gnomon::validation
