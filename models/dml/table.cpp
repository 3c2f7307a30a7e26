#include <algorithm>
#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

#include "models/dml/program.hpp"

namespace gnomon::dml::detail {

namespace {

// Where x falls along one axis: the lower breakpoint index, the fractional position in the
// interval (outside [0, 1] only when extrapolating) and d(fraction)/dx.
// The index j of the interval [bp[j], bp[j+1]] holding x, for n >= 2 breakpoints: the last
// breakpoint <= x, within [0, n-2], so x on an interior breakpoint takes the upper interval
// and derivatives there are one-sided from above. Branch-free halving: the input moves from
// call to call, and a mispredicted branch per halving costs more than the comparisons.
inline std::uint32_t last_at_or_below(const double* bp, std::uint32_t n, double x) {
  const double* base = bp;
  std::uint32_t len = n;
  while (len > 1) {
    const std::uint32_t half = len / 2;
    base = base[half] <= x ? base + half : base;
    len -= half;
  }
  const auto hit = static_cast<std::uint32_t>(base - bp);
  return hit < n - 2 ? hit : n - 2;
}

Bracket bracket(const Program& program, const Axis& axis, double x) {
  Bracket b{0, 0.0, 0.0, false};
  if (axis.bp_count == 1) {
    b.single = true;
    return b;
  }
  const bool clamped = x < axis.lo || x > axis.hi;
  x = std::clamp(x, axis.lo, axis.hi);
  const double* bp = program.breakpoints.data() + axis.bp_begin;
  b.index = last_at_or_below(bp, axis.bp_count, x);
  const double width = bp[b.index + 1] - bp[b.index];
  b.fraction = (x - bp[b.index]) / width;
  b.slope = clamped ? 0.0 : 1.0 / width;
  return b;
}

// Value only: linear blend along axis k of the two sub-cells, recursively, 2^n - 1 lerps.
double blend(const double* data, const Axis* axes, const Bracket* br, std::uint32_t k,
             std::uint32_t n, std::size_t offset) {
  if (k == n) return data[offset];
  const double lower = blend(data, axes, br, k + 1, n, offset);
  if (br[k].single) return lower;
  const double upper = blend(data, axes, br, k + 1, n, offset + axes[k].stride);
  return lower + br[k].fraction * (upper - lower);
}

// blend() unrolled for the one to three axes most tables have, in the same order of
// operations, so the result is the same to the last bit. Always inlined: it is on every
// lookup, and GCC 12 otherwise warns that the caller's partly filled bracket array may be
// read uninitialized.
[[gnu::always_inline]] inline double value(const double* data, const Axis* axes, const Bracket* br,
                                           std::uint32_t n, std::size_t base) {
  bool any_single = false;
  for (std::uint32_t k = 0; k < n; ++k) any_single = any_single || br[k].single;
  if (any_single || n > 3) return blend(data, axes, br, 0, n, base);
  const double* d = data + base;
  const std::size_t s_last = axes[n - 1].stride;
  const double f_last = br[n - 1].fraction;
  const auto lerp_last = [&](std::size_t o) { return d[o] + f_last * (d[o + s_last] - d[o]); };
  if (n == 1) return lerp_last(0);
  const std::size_t s_mid = axes[n - 2].stride;
  const double f_mid = br[n - 2].fraction;
  const auto lerp_mid = [&](std::size_t o) {
    const double lower = lerp_last(o);
    return lower + f_mid * (lerp_last(o + s_mid) - lower);
  };
  if (n == 2) return lerp_mid(0);
  const double lower = lerp_mid(0);
  return lower + br[0].fraction * (lerp_mid(axes[0].stride) - lower);
}

// Fills br[0, n) and returns the data offset of the cell's lower corner; x_of(k) is the input
// along axis k, read only when that axis's bracket is not cached yet.
template <class XOf>
std::size_t brackets(const Program& program, const Table& table, std::uint32_t n, XOf x_of,
                     BracketCache* cache, Bracket* br) {
  const Axis* axes = program.axes.data() + table.axis_begin;
  std::size_t base = table.data_begin;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t slot = axes[k].bracket_slot;
    if (cache && slot != kNone) {
      if (!cache->have[slot]) {
        cache->slots[slot] = bracket(program, axes[k], x_of(k));
        cache->have[slot] = true;
      }
      br[k] = cache->slots[slot];
    } else {
      br[k] = bracket(program, axes[k], x_of(k));
    }
    base += static_cast<std::size_t>(br[k].index) * axes[k].stride;
  }
  return base;
}

// The data offset of corner c of the cell at `base` (bit n-1-k of c: upper along axis k);
// false for a corner a single-breakpoint axis does not have.
inline bool corner_offset(std::uint64_t c, const Axis* axes, const Bracket* br, std::uint32_t n,
                          std::size_t base, std::size_t& offset) {
  offset = base;
  for (std::uint32_t k = 0; k < n; ++k) {
    const bool upper = (c >> (n - 1 - k)) & 1u;
    if (br[k].single && upper) return false;
    if (upper) offset += axes[k].stride;
  }
  return true;
}

// Adds corner c's share, its value times the other axes' weights, to each d/dx_k.
inline void add_corner_gradient(std::uint64_t c, double value, const Bracket* br, std::uint32_t n,
                                double* gradient) {
  for (std::uint32_t k = 0; k < n; ++k) {
    if (br[k].single || br[k].slope == 0.0) continue;
    double partial = value * br[k].slope;
    for (std::uint32_t j = 0; j < n; ++j) {
      if (j == k || br[j].single) continue;
      const bool upper = (c >> (n - 1 - j)) & 1u;
      partial *= upper ? br[j].fraction : 1.0 - br[j].fraction;
    }
    const bool upper_k = (c >> (n - 1 - k)) & 1u;
    gradient[k] += upper_k ? partial : -partial;
  }
}

double interpolate_linear(const Program& program, const Table& table, const double* data,
                          const double* x, double* gradient, BracketCache* cache) {
  constexpr std::uint32_t kMaxAxes = 32;  // the loader rejects more
  Bracket br[kMaxAxes];
  const Axis* axes = program.axes.data() + table.axis_begin;
  const std::uint32_t n = table.axis_count;
  const std::size_t base = brackets(
      program, table, n, [x](std::uint32_t k) { return x[k]; }, cache, br);
  // The value comes from the same blend for double and AD, so both agree to the last bit.
  const double result = value(data, axes, br, n, base);
  if (!gradient) return result;
  std::fill(gradient, gradient + n, 0.0);

  // d/dx_k sums, over the 2^n cell corners, the corner value times the other axes' weights;
  // a single-breakpoint axis has one corner.
  const std::uint64_t corners = std::uint64_t{1} << n;
  for (std::uint64_t c = 0; c < corners; ++c) {
    std::size_t offset = base;
    if (!corner_offset(c, axes, br, n, base, offset)) continue;
    add_corner_gradient(c, data[offset], br, n, gradient);
  }
  return result;
}

}  // namespace

double interpolate_linear_value(const Program& program, const Table& table, const double* data,
                                const double* values, BracketCache* cache) {
  constexpr std::uint32_t kMaxAxes = 32;
  Bracket br[kMaxAxes];
  const Axis* axes = program.axes.data() + table.axis_begin;
  const std::uint32_t n = table.axis_count;
  const std::size_t base = brackets(
      program, table, n, [&](std::uint32_t k) { return values[axes[k].var]; }, cache, br);
  return value(data, axes, br, n, base);
}

double interpolate_gridded(const Program& program, const Table& table, const double* data,
                           const double* x, double* gradient);
double interpolate_scattered(const Program& program, const Table& table, const double* data,
                             const double* x, double* gradient);

double interpolate(const Program& program, const Table& table, const double* data, const double* x,
                   double* gradient, BracketCache* cache) {
  switch (table.kind) {
    case TableKind::kGridded:
      return interpolate_gridded(program, table, data, x, gradient);
    case TableKind::kScattered:
      return interpolate_scattered(program, table, data, x, gradient);
    case TableKind::kLinear:
      break;
  }
  return interpolate_linear(program, table, data, x, gradient, cache);
}

void assign_bracket_slots(Program& program) {
  // Axes alike in everything bracket() reads; a slot only for a key two or more axes share.
  using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, double, double>;
  std::map<Key, std::vector<Axis*>> users;
  for (const Table& t : program.tables) {
    if (t.kind != TableKind::kLinear) continue;
    for (std::uint32_t k = 0; k < t.axis_count; ++k) {
      Axis& a = program.axes[t.axis_begin + k];
      users[Key{a.var, a.bp_begin, a.bp_count, a.lo, a.hi}].push_back(&a);
    }
  }
  program.bracket_slots = 0;
  for (auto& [key, axes] : users) {
    if (axes.size() < 2 || program.bracket_slots == kMaxBracketSlots) continue;
    for (Axis* a : axes) a->bracket_slot = program.bracket_slots;
    ++program.bracket_slots;
  }
}

}  // namespace gnomon::dml::detail
