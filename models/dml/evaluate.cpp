// The evaluator: walks the compiled steps in dependency order. For double it allocates
// nothing; for AD every value carries one derivative vector of a common length.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "models/dml/impl.hpp"
#include "models/dml/scalar_ops.hpp"

namespace gnomon::dml {

namespace {

using detail::OpCode;
using detail::Program;
using detail::Step;
using detail::StepKind;

template <class T>
constexpr bool kIsDouble = std::is_same_v<T, double>;

template <class T>
using Ctx = typename detail::ScalarOps<T>::Context;

template <class T>
T constant(double v, const Ctx<T>& ctx) {
  return detail::ScalarOps<T>::constant(v, ctx);
}

// f(x) with the derivative f'(x) computed only for AD.
template <class T, class Slope>
T unary(const T& x, double fx, Slope slope) {
  if constexpr (kIsDouble<T>) {
    return fx;
  } else {
    return detail::ScalarOps<T>::chain(x, fx, slope());
  }
}

template <class T>
T power(const T& a, const T& b) {
  const double av = value_of(a), bv = value_of(b);
  const double f = std::pow(av, bv);
  if constexpr (kIsDouble<T>) {
    return f;
  } else {
    const double fa = bv == 0.0 ? 0.0 : bv * std::pow(av, bv - 1.0);
    // An exponent that carries no derivative must not poison the result with log(negative).
    const bool b_varies = !b.derivatives().isZero(0.0);
    const double fb = b_varies ? f * std::log(av) : 0.0;
    return detail::ScalarOps<T>::chain2(a, b, f, fa, fb);
  }
}

template <class T>
T lookup(const Program& p, const detail::Table& table, const double* data,
         const std::vector<T>& values, detail::BracketCache* cache) {
  if constexpr (kIsDouble<T>) {
    if (table.kind == detail::TableKind::kLinear) {
      return detail::interpolate_linear_value(p, table, data, values.data(), cache);
    }
  }
  double x[32];
  const detail::Axis* axes = p.axes.data() + table.axis_begin;
  for (std::uint32_t k = 0; k < table.axis_count; ++k) x[k] = value_of(values[axes[k].var]);
  if (table.kind == detail::TableKind::kScattered) {
    // min/max on the independent variables, which the gridded axes fold into their clamps.
    for (std::uint32_t k = 0; k < table.axis_count; ++k)
      x[k] = std::clamp(x[k], axes[k].lo, axes[k].hi);
  }
  if constexpr (kIsDouble<T>) {
    return detail::interpolate(p, table, data, x, nullptr, cache);
  } else {
    double grad[32];
    const double v = detail::interpolate(p, table, data, x, grad, cache);
    T out(v, T::DerType::Zero(values.front().derivatives().size()));
    for (std::uint32_t k = 0; k < table.axis_count; ++k) {
      const double xk = value_of(values[axes[k].var]);
      if (table.kind == detail::TableKind::kScattered && (xk < axes[k].lo || xk > axes[k].hi)) {
        continue;  // held at its limit
      }
      if (grad[k] != 0.0) out.derivatives() += grad[k] * values[axes[k].var].derivatives();
    }
    return out;
  }
}

// Memory slots run_ops needs beyond the program's max_stack: it keeps the topmost value in a
// local, so memory holds the others plus the placeholder the first push stores, and an n-ary
// op spills the topmost value back before combining its operands.
constexpr std::uint32_t kSpill = 1;

// x = x op y for the binary ops that also come fused with their second operand, so fused and
// unfused code do the same arithmetic.
template <class T>
void multiply(T& x, const T& y) {
  if constexpr (kIsDouble<T>) {
    x *= y;
  } else {
    const double u = value_of(x), w = value_of(y);
    x = detail::ScalarOps<T>::chain2(x, y, u * w, w, u);
  }
}

template <class T>
void divide(T& x, const T& y) {
  const double xv = value_of(x), yv = value_of(y);
  if constexpr (kIsDouble<T>) {
    x = xv / yv;
  } else {
    const double f = xv / yv;
    x = detail::ScalarOps<T>::chain2(x, y, f, 1.0 / yv, -f / yv);
  }
}

// The ops' bodies with a branch or a loop, kept apart so run_ops reads as one dispatch; always
// inlined so the interpreter compiles to the same flat switch.
template <class T>
[[gnu::always_inline]] inline void abs_op(T& x) {
  if (value_of(x) < 0.0) x = -x;
}

// The principal value in (-pi/2, pi/2], as atan(1/x); arccot(0) = pi/2.
template <class T>
[[gnu::always_inline]] inline void acot_op(T& x) {
  const double v = value_of(x);
  const double f = v == 0.0 ? std::numbers::pi / 2.0 : std::atan(1.0 / v);
  x = unary(x, f, [&] { return -1.0 / (1.0 + v * v); });
}

// x^(1/n); an odd integer degree takes the real root of a negative x.
template <class T>
[[gnu::always_inline]] inline void root_op(T& x, const T& n) {
  const double xv = value_of(x), yv = value_of(n);
  const bool odd = std::fmod(yv, 2.0) == 1.0;
  const double f = !(yv > 0.0)         ? std::numeric_limits<double>::quiet_NaN()
                   : (xv < 0.0 && odd) ? -std::pow(-xv, 1.0 / yv)
                                       : std::pow(xv, 1.0 / yv);
  if constexpr (kIsDouble<T>) {
    x = f;
  } else {
    const double fx = xv == 0.0 ? 0.0 : f / (yv * xv);
    const bool n_varies = !n.derivatives().isZero(0.0);
    const double fn = n_varies && xv > 0.0 ? -f * std::log(xv) / (yv * yv) : 0.0;
    x = detail::ScalarOps<T>::chain2(x, n, f, fx, fn);
  }
}

// MathML rem with C's sign convention: a - b trunc(a/b), the sign of a.
template <class T>
[[gnu::always_inline]] inline void rem_op(T& x, const T& y) {
  const double xv = value_of(x), yv = value_of(y);
  if constexpr (kIsDouble<T>) {
    x = std::fmod(xv, yv);
  } else {
    x = detail::ScalarOps<T>::chain2(x, y, std::fmod(xv, yv), 1.0, -std::trunc(xv / yv));
  }
}

template <class T>
[[gnu::always_inline]] inline void atan2_op(T& x, const T& y) {
  const double xv = value_of(x), yv = value_of(y);
  if constexpr (kIsDouble<T>) {
    x = std::atan2(xv, yv);
  } else {
    const double r2 = xv * xv + yv * yv;
    x = detail::ScalarOps<T>::chain2(x, y, std::atan2(xv, yv), yv / r2, -xv / r2);
  }
}

// The n-ary ops combine y[0, n) into y[0].
template <class T>
[[gnu::always_inline]] inline void add_n(T* y, std::uint32_t n) {
  for (T* i = y + 1; i < y + n; ++i) y[0] += *i;
}

template <class T>
[[gnu::always_inline]] inline void multiply_n(T* y, std::uint32_t n) {
  for (T* i = y + 1; i < y + n; ++i) multiply(y[0], *i);
}

template <class T>
[[gnu::always_inline]] inline void extreme_n(T* y, std::uint32_t n, bool is_min) {
  std::uint32_t best = 0;
  for (std::uint32_t i = 1; i < n; ++i) {
    const double v = value_of(y[i]), b = value_of(y[best]);
    if (is_min ? v < b : v > b) best = i;
  }
  if (best != 0) y[0] = y[best];
}

template <class T>
[[gnu::always_inline]] inline bool all_n(const T* y, std::uint32_t n) {
  bool all = true;
  for (std::uint32_t i = 0; i < n; ++i) all = all && value_of(y[i]) != 0.0;
  return all;
}

template <class T>
[[gnu::always_inline]] inline bool odd_n(const T* y, std::uint32_t n) {
  bool odd = false;
  for (std::uint32_t i = 0; i < n; ++i) odd = odd != (value_of(y[i]) != 0.0);
  return odd;
}

template <class T>
[[gnu::always_inline]] inline bool any_n(const T* y, std::uint32_t n) {
  bool any = false;
  for (std::uint32_t i = 0; i < n; ++i) any = any || value_of(y[i]) != 0.0;
  return any;
}

// One flat switch, each op moving the stack pointer itself: the interpreter's dispatch is most
// of an expression's cost, so no op pays for another's operand counting. The topmost value
// lives in `tos`, out of memory: most ops read and replace it, and a value that goes through
// memory on every op waits on a store and a load each time.
template <class T>
void run_ops(const Program& p, const Step& st, const T* values, T* s, const Ctx<T>& ctx, T& out) {
  const detail::Op* ops = p.ops.data();
  T tos = constant<T>(0.0, ctx);  // the topmost value
  T* sp = s;                      // one past the values below it
  for (std::uint32_t pc = st.begin; pc < st.end; ++pc) {
    const detail::Op& op = ops[pc];
    switch (op.code) {
      case OpCode::kConst:
        *sp++ = tos;
        tos = constant<T>(op.value, ctx);
        break;
      case OpCode::kVar:
        *sp++ = tos;
        tos = values[op.arg];
        break;
      case OpCode::kNeg:
        tos = -tos;
        break;
      case OpCode::kAbs:
        abs_op(tos);
        break;
      case OpCode::kSqrt: {
        const double f = std::sqrt(value_of(tos));
        tos = unary(tos, f, [&] { return 0.5 / f; });
        break;
      }
      case OpCode::kExp: {
        const double f = std::exp(value_of(tos));
        tos = unary(tos, f, [&] { return f; });
        break;
      }
      case OpCode::kLn: {
        const double v = value_of(tos);
        tos = unary(tos, std::log(v), [&] { return 1.0 / v; });
        break;
      }
      case OpCode::kLog10: {
        const double v = value_of(tos);
        tos = unary(tos, std::log10(v), [&] { return 1.0 / (v * std::numbers::ln10); });
        break;
      }
      case OpCode::kFloor:
        tos = constant<T>(std::floor(value_of(tos)), ctx);
        break;
      case OpCode::kCeil:
        tos = constant<T>(std::ceil(value_of(tos)), ctx);
        break;
      case OpCode::kSin: {
        const double v = value_of(tos);
        tos = unary(tos, std::sin(v), [&] { return std::cos(v); });
        break;
      }
      case OpCode::kCos: {
        const double v = value_of(tos);
        tos = unary(tos, std::cos(v), [&] { return -std::sin(v); });
        break;
      }
      case OpCode::kTan: {
        const double f = std::tan(value_of(tos));
        tos = unary(tos, f, [&] { return 1.0 + f * f; });
        break;
      }
      case OpCode::kAsin: {
        const double v = value_of(tos);
        tos = unary(tos, std::asin(v), [&] { return 1.0 / std::sqrt(1.0 - v * v); });
        break;
      }
      case OpCode::kAcos: {
        const double v = value_of(tos);
        tos = unary(tos, std::acos(v), [&] { return -1.0 / std::sqrt(1.0 - v * v); });
        break;
      }
      case OpCode::kAtan: {
        const double v = value_of(tos);
        tos = unary(tos, std::atan(v), [&] { return 1.0 / (1.0 + v * v); });
        break;
      }
      case OpCode::kSec: {
        const double v = value_of(tos), c = std::cos(v);
        tos = unary(tos, 1.0 / c, [&] { return std::sin(v) / (c * c); });
        break;
      }
      case OpCode::kCsc: {
        const double v = value_of(tos), sn = std::sin(v);
        tos = unary(tos, 1.0 / sn, [&] { return -std::cos(v) / (sn * sn); });
        break;
      }
      case OpCode::kCot: {
        const double v = value_of(tos), sn = std::sin(v);
        tos = unary(tos, std::cos(v) / sn, [&] { return -1.0 / (sn * sn); });
        break;
      }
      case OpCode::kAsec: {
        const double v = value_of(tos);
        tos = unary(tos, std::acos(1.0 / v),
                    [&] { return 1.0 / (std::abs(v) * std::sqrt(v * v - 1.0)); });
        break;
      }
      case OpCode::kAcsc: {
        const double v = value_of(tos);
        tos = unary(tos, std::asin(1.0 / v),
                    [&] { return -1.0 / (std::abs(v) * std::sqrt(v * v - 1.0)); });
        break;
      }
      case OpCode::kAcot:
        acot_op(tos);
        break;
      case OpCode::kNot:
        tos = constant<T>(static_cast<double>(value_of(tos) == 0.0), ctx);
        break;
      case OpCode::kSub:
        sp[-1] -= tos;
        tos = *--sp;
        break;
      case OpCode::kDiv:
        divide(sp[-1], tos);
        tos = *--sp;
        break;
      case OpCode::kPow:
        sp[-1] = power(sp[-1], tos);
        tos = *--sp;
        break;
      case OpCode::kRoot:
        root_op(sp[-1], tos);
        tos = *--sp;
        break;
      case OpCode::kRem:
        rem_op(sp[-1], tos);
        tos = *--sp;
        break;
      case OpCode::kQuotient:
        sp[-1] = constant<T>(std::trunc(value_of(sp[-1]) / value_of(tos)), ctx);
        tos = *--sp;
        break;
      case OpCode::kAtan2:
        atan2_op(sp[-1], tos);
        tos = *--sp;
        break;
      case OpCode::kLt:
        sp[-1] = constant<T>(value_of(sp[-1]) < value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kLe:
        sp[-1] = constant<T>(value_of(sp[-1]) <= value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kGt:
        sp[-1] = constant<T>(value_of(sp[-1]) > value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kGe:
        sp[-1] = constant<T>(value_of(sp[-1]) >= value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kEq:
        sp[-1] = constant<T>(value_of(sp[-1]) == value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kNe:
        sp[-1] = constant<T>(value_of(sp[-1]) != value_of(tos), ctx);
        tos = *--sp;
        break;
      case OpCode::kAdd: {
        *sp++ = tos;
        T* y = sp - op.arg;
        add_n(y, op.arg);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kMul: {
        *sp++ = tos;
        T* y = sp - op.arg;
        multiply_n(y, op.arg);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kMin:
      case OpCode::kMax: {
        *sp++ = tos;
        T* y = sp - op.arg;
        extreme_n(y, op.arg, op.code == OpCode::kMin);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kAnd: {
        *sp++ = tos;
        T* y = sp - op.arg;
        y[0] = constant<T>(all_n(y, op.arg), ctx);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kXor: {
        *sp++ = tos;
        T* y = sp - op.arg;
        y[0] = constant<T>(odd_n(y, op.arg), ctx);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kOr: {
        *sp++ = tos;
        T* y = sp - op.arg;
        y[0] = constant<T>(any_n(y, op.arg), ctx);
        tos = y[0];
        sp = y;
        break;
      }
      case OpCode::kJumpIfFalse: {
        const bool skip = value_of(tos) == 0.0;
        tos = *--sp;
        if (skip) pc = op.arg - 1;
        break;
      }
      case OpCode::kJump:
        pc = op.arg - 1;
        break;
      case OpCode::kAddV:
        tos += values[op.arg];
        break;
      case OpCode::kSubV:
        tos -= values[op.arg];
        break;
      case OpCode::kMulV:
        multiply(tos, values[op.arg]);
        break;
      case OpCode::kDivV:
        divide(tos, values[op.arg]);
        break;
      case OpCode::kGtV:
        tos = constant<T>(value_of(tos) > value_of(values[op.arg]), ctx);
        break;
      case OpCode::kLtV:
        tos = constant<T>(value_of(tos) < value_of(values[op.arg]), ctx);
        break;
      case OpCode::kAddK:
        tos += constant<T>(op.value, ctx);
        break;
      case OpCode::kSubK:
        tos -= constant<T>(op.value, ctx);
        break;
      case OpCode::kMulK:
        multiply(tos, constant<T>(op.value, ctx));
        break;
      case OpCode::kDivK:
        divide(tos, constant<T>(op.value, ctx));
        break;
      case OpCode::kPowK:
        tos = power(tos, constant<T>(op.value, ctx));
        break;
      case OpCode::kSquare: {
        const double v = value_of(tos);
        tos = unary(tos, v * v, [&] { return 2.0 * v; });
        break;
      }
      case OpCode::kGtK:
        tos = constant<T>(value_of(tos) > op.value, ctx);
        break;
      case OpCode::kLtK:
        tos = constant<T>(value_of(tos) < op.value, ctx);
        break;
    }
  }
  out = tos;
}

template <class T>
void limit(T& v, const Step& st, const Ctx<T>& ctx) {
  const double x = value_of(v);
  if (x < st.min) {
    v = constant<T>(st.min, ctx);
  } else if (x > st.max) {
    v = constant<T>(st.max, ctx);
  }
}

// What a perturbed evaluation needs besides the program: its data copy and samples.
struct Perturbed {
  const double* data = nullptr;
  const std::vector<UncertainParameter>* parameters = nullptr;
  const std::vector<std::uint32_t>* var_parameter = nullptr;
  const double* samples = nullptr;
  const double* step_offsets = nullptr;  // per variable; null when none
  const std::vector<std::pair<std::uint32_t, double>>* input_offsets = nullptr;
  const std::vector<std::pair<std::uint32_t, double>>* constant_values = nullptr;
  AdjointTap* tap = nullptr;
  const std::vector<std::uint8_t>* tap_seeded = nullptr;
  std::uint32_t tap_owner = 0;
  const ForwardSeeds* forward = nullptr;  // null unless active
};

// The points table `table`'s lookup reads at the current values and their interpolation
// weights (at most 64 of each), their count returned.
template <class T>
std::uint32_t lookup_weights(const Program& p, const std::vector<T>& values, std::uint32_t table,
                             std::uint32_t* points, double* w) {
  const detail::Table& t = p.tables[table];
  const detail::Axis* axes = p.axes.data() + t.axis_begin;
  double x[32];
  for (std::uint32_t a = 0; a < t.axis_count; ++a) x[a] = value_of(values[axes[a].var]);
  return detail::gridded_point_weights(p, t, x, points, w, 64);
}

// The interpolation weight of point `flat` at table `table`'s lookup with the current values.
double point_weight(const Program& p, const std::vector<AD>& values, std::uint32_t table,
                    std::uint32_t flat) {
  std::uint32_t points[64];
  double w[64];
  const std::uint32_t count = lookup_weights(p, values, table, points, w);
  double sum = 0.0;
  for (std::uint32_t k = 0; k < count; ++k) sum += points[k] == flat ? w[k] : 0.0;
  return sum;
}

// The forward seeds of variable `var` (an AD value), `table` its lookup's table or kNone.
void forward_seed(const Program& p, const std::vector<AD>& values, std::uint32_t var,
                  std::uint32_t table, AD& out, const ForwardSeeds& f) {
  for (const ForwardSeeds::Seed& s : f.seeds) {
    if (s.var != var || s.direction < f.first || s.direction - f.first >= f.width) continue;
    const auto d = static_cast<Eigen::Index>(s.direction - f.first);
    if (d >= out.derivatives().size()) continue;
    if (s.table == 0xffffffffu) {
      out.derivatives()[d] += 1.0;
    } else if (table == s.table) {
      out.derivatives()[d] += point_weight(p, values, table, s.flat);
    }
  }
}

// The tap's seed of variable `var` (AD only): recorded, with the points of its table lookup,
// and given its direction when it falls in the tap's window.
template <class T>
void tap_seed(const Program& p, const std::vector<T>& values, std::uint32_t var,
              std::uint32_t table, T& out, const Perturbed& pert) {
  AdjointTap& tap = *pert.tap;
  if (!tap.recording) return;
  const auto k = static_cast<std::uint32_t>(tap.seeds.size());
  AdjointTap::Seed seed;
  seed.owner = pert.tap_owner;
  seed.var = var;
  if (table != detail::kNone) {
    std::uint32_t flat[64];
    double w[64];
    const std::uint32_t count = lookup_weights(p, values, table, flat, w);
    seed.table = table;
    seed.point_begin = static_cast<std::uint32_t>(tap.points.size());
    seed.point_count = count;
    tap.points.insert(tap.points.end(), flat, flat + count);
    tap.weights.insert(tap.weights.end(), w, w + count);
  }
  tap.seeds.push_back(seed);
  if constexpr (!kIsDouble<T>) {
    if (k >= tap.window_begin && k - tap.window_begin < tap.window_size) {
      const auto d = static_cast<Eigen::Index>(tap.first_direction + k - tap.window_begin);
      if (d < out.derivatives().size()) out.derivatives()[d] += 1.0;
    }
  } else {
    (void)out;
  }
}

template <class T>
void perturb(T& v, const UncertainParameter& param, double sample, const Ctx<T>& ctx) {
  const double x = value_of(v);
  const double f = param.apply(x, sample);
  if constexpr (kIsDouble<T>) {
    v = f;
  } else {
    using E = UncertainParameter::Effect;
    if (param.effect == E::kAbsolute) {
      v = constant<T>(f, ctx);
    } else {
      const double slope = param.effect == E::kAdditive         ? 1.0
                           : param.effect == E::kMultiplicative ? sample
                                                                : 1.0 + sample / 100.0;
      v = detail::ScalarOps<T>::chain(v, f, slope);
    }
  }
}

// What a perturbation does to a step's result where an offset goes (before its min/max): the
// uncertain parameter's sample, the offset, the tap's and the forward seeds.
template <class T>
void perturb_step(const Program& p, const Step& st, const std::vector<T>& values, T& out,
                  const Ctx<T>& ctx, const Perturbed& pert) {
  const std::uint32_t k = (*pert.var_parameter)[st.target];
  if (k != detail::kNone) perturb(out, (*pert.parameters)[k], pert.samples[k], ctx);
  if (pert.step_offsets) out += pert.step_offsets[st.target];
  const std::uint32_t table = st.kind == StepKind::kTable ? st.begin : detail::kNone;
  if (pert.tap && (*pert.tap_seeded)[st.target]) tap_seed(p, values, st.target, table, out, pert);
  if constexpr (!kIsDouble<T>) {
    if (pert.forward && pert.forward->seeded[st.target]) {
      forward_seed(p, values, st.target, table, out, *pert.forward);
    }
  }
}

template <class T, bool kPerturbed>
void run_steps(const Program& p, std::vector<T>& values, T* stack, const Ctx<T>& ctx,
               const Perturbed& pert) {
  const double* data = kPerturbed ? pert.data : p.data.data();
  detail::BracketCache cache;  // its slots stay unwritten until used
  std::fill(cache.have, cache.have + p.bracket_slots, false);
  for (const Step& st : p.steps) {
    T& out = values[st.target];
    if (st.kind == StepKind::kExpression) {
      run_ops(p, st, values.data(), stack, ctx, out);
    } else if (st.kind == StepKind::kTable) {
      out = lookup(p, p.tables[st.begin], data, values, &cache);
    }
    if constexpr (kPerturbed) {
      if (st.kind != StepKind::kLimit) perturb_step(p, st, values, out, ctx, pert);
    }
    if (st.limited) limit(out, st, ctx);
  }
}

// The tap's and the forward seeds of inputs and constants, as they are read.
void seed_inputs(const Model::Impl& m, std::vector<AD>& values, const Perturbed& pert) {
  for (std::size_t var = 0; var < m.variables.size(); ++var) {
    if (!m.variables[var].is_input) continue;
    const auto v = static_cast<std::uint32_t>(var);
    if (pert.forward && pert.forward->seeded[var]) {
      forward_seed(m.program, values, v, detail::kNone, values[var], *pert.forward);
    }
    if (pert.tap && (*pert.tap_seeded)[var]) {
      tap_seed(m.program, values, v, detail::kNone, values[var], pert);
    }
  }
}

// Inputs and constants: nothing computes them, so their perturbation is applied before the
// program runs.
template <class T>
void perturb_inputs(const Model::Impl& m, std::vector<T>& values, const Perturbed& pert,
                    const Ctx<T>& ctx) {
  for (std::size_t k = 0; k < pert.parameters->size(); ++k) {
    const UncertainParameter& param = (*pert.parameters)[k];
    if (!param.point.empty()) continue;
    const std::uint32_t var = m.parameter_var[k];
    if (!m.variables[var].is_input) continue;
    if (!m.variables[var].declared_input) {
      values[var] = constant<T>(m.variables[var].initial_value, ctx);
    }
    perturb(values[var], param, pert.samples[k], ctx);
  }
  for (const auto& [var, value] : *pert.constant_values) values[var] = constant<T>(value, ctx);
  for (const auto& [var, delta] : *pert.input_offsets) values[var] += delta;
  if constexpr (!kIsDouble<T>) seed_inputs(m, values, pert);
}

template <class T, bool kPerturbed>
void evaluate_impl(const Model::Impl& m, std::vector<T>& values, const Perturbed& pert);

// AdjointTap's chain mode: the seeds' directions on a value-only copy, d(output)/d(seed) into
// the tap's rows, then the evaluation proper without seeds and the outputs' own directions.
void evaluate_chained(const Model::Impl& m, std::vector<AD>& values, const Perturbed& pert) {
  AdjointTap& tap = *pert.tap;
  Eigen::Index width = 0;
  for (const std::uint8_t s : *pert.tap_seeded) width += s != 0 ? 1 : 0;
  if (width > kMaxDerivatives) {
    tap.overflow = true;
    width = kMaxDerivatives;
  }
  AdjointTap::Block block;
  block.seed_begin = static_cast<std::uint32_t>(tap.seeds.size());
  block.direction = tap.output_direction;
  block.row_begin = static_cast<std::uint32_t>(tap.rows.size());
  tap.scratch.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    tap.scratch[k].value() = values[k].value();
    tap.scratch[k].derivatives() = Derivatives::Zero(width);
  }
  const std::uint32_t first = tap.first_direction, begin = tap.window_begin, size = tap.window_size;
  tap.chain = false;
  tap.first_direction = 0;
  tap.window_begin = block.seed_begin;
  tap.window_size = static_cast<std::uint32_t>(width);
  evaluate_impl<AD, true>(m, tap.scratch, pert);
  block.seed_count = static_cast<std::uint32_t>(tap.seeds.size()) - block.seed_begin;
  if (block.seed_count > static_cast<std::uint32_t>(width)) tap.overflow = true;
  // An output no seed reaches here (a reference length, a coefficient whose tables are not
  // seeded) needs no direction: its share of the products is zero.
  const auto seeded_output = [&](std::size_t v) {
    if (!m.variables[v].is_output) return false;
    const Derivatives& d = tap.scratch[v].derivatives();
    const Eigen::Index count = std::min<Eigen::Index>(d.size(), block.seed_count);
    return count > 0 && (d.head(count).array() != 0.0).any();
  };
  for (std::size_t v = 0; v < m.variables.size(); ++v) {
    if (!seeded_output(v)) continue;
    const Derivatives& d = tap.scratch[v].derivatives();
    for (std::uint32_t s = 0; s < block.seed_count; ++s) {
      const auto at = static_cast<Eigen::Index>(s);
      tap.rows.push_back(at < d.size() ? d[at] : 0.0);
    }
    ++block.output_count;
  }
  tap.recording = false;
  evaluate_impl<AD, true>(m, values, pert);
  tap.recording = true;
  tap.chain = true;
  tap.first_direction = first;
  tap.window_begin = begin;
  tap.window_size = size;
  auto d = static_cast<Eigen::Index>(block.direction);
  for (std::size_t v = 0; v < m.variables.size(); ++v) {
    if (!seeded_output(v)) continue;
    if (d < values[v].derivatives().size()) {
      values[v].derivatives()[d] += 1.0;
    } else {
      tap.overflow = true;
    }
    ++d;
  }
  tap.output_direction += block.output_count;
  tap.blocks.push_back(block);
}

// The evaluation's derivative width: the widest value's, at least ctx.size; values the caller
// left without derivatives are constants of the evaluation.
void widen(std::vector<AD>& values, Ctx<AD>& ctx) {
  for (const AD& v : values) ctx.size = std::max(ctx.size, v.derivatives().size());
  for (AD& v : values) {
    if (v.derivatives().size() != ctx.size) v.derivatives() = Derivatives::Zero(ctx.size);
  }
}

template <class T, bool kPerturbed>
void evaluate_impl(const Model::Impl& m, std::vector<T>& values, const Perturbed& pert) {
  if constexpr (kPerturbed && !kIsDouble<T>) {
    if (pert.tap && pert.tap->recording && pert.tap->chain) {
      evaluate_chained(m, values, pert);
      return;
    }
  }
  const Program& p = m.program;
  if (values.size() != m.variables.size()) {
    throw std::invalid_argument(m.path + ": evaluate() needs " +
                                std::to_string(m.variables.size()) + " values, got " +
                                std::to_string(values.size()));
  }
  if (values.empty()) return;
  Ctx<T> ctx;
  if constexpr (!kIsDouble<T>) {
    // A model no state direction reaches (an engine fed only its discrete flags) still carries
    // its forward seeds' directions.
    ctx.size = kPerturbed && pert.forward ? static_cast<Eigen::Index>(pert.forward->width) : 0;
    widen(values, ctx);
  }
  if constexpr (kPerturbed) perturb_inputs(m, values, pert, ctx);
  // The operand stack lives on the machine stack when it fits (every bundled model's does), so
  // that an evaluation allocates nothing, AD included (the sensitivity and Jacobian passes run
  // it every right-hand side): 65 AD values are some 18 KB.
  const std::uint32_t slots = p.max_stack + kSpill;
  constexpr std::uint32_t kStack = 64 + kSpill;
  if constexpr (kIsDouble<T>) {
    if (slots <= kStack) {
      double stack[kStack];
      run_steps<T, kPerturbed>(p, values, stack, ctx, pert);
    } else {
      std::vector<double> stack(slots);
      run_steps<T, kPerturbed>(p, values, stack.data(), ctx, pert);
    }
  } else {
    if (slots <= kStack) {
      std::array<T, kStack> stack;
      std::fill(stack.begin(), stack.begin() + slots, constant<T>(0.0, ctx));
      run_steps<T, kPerturbed>(p, values, stack.data(), ctx, pert);
    } else {
      std::vector<T> stack(slots, constant<T>(0.0, ctx));
      run_steps<T, kPerturbed>(p, values, stack.data(), ctx, pert);
    }
  }
}

}  // namespace

template <class T>
std::vector<T> Model::initial_values() const {
  std::vector<T> out;
  out.reserve(impl_->variables.size());
  for (const VariableInfo& v : impl_->variables) out.push_back(T(v.initial_value));
  return out;
}

template <class T>
void Model::evaluate(std::vector<T>& values) const {
  evaluate_impl<T, false>(*impl_, values, {});
}

template <class T>
void Model::evaluate(std::vector<T>& values, const Perturbation& perturbation) const {
  if (perturbation.impl_ != impl_.get()) {
    throw std::invalid_argument(impl_->path + ": the perturbation was made for another model");
  }
  const Perturbed pert{
      perturbation.data_.data(),
      &impl_->parameters,
      &impl_->var_parameter,
      perturbation.samples_.data(),
      perturbation.step_offsets_.empty() ? nullptr : perturbation.step_offsets_.data(),
      &perturbation.input_offsets_,
      &perturbation.constant_values_,
      perturbation.tap_,
      perturbation.tap_seeded_,
      perturbation.tap_owner_,
      perturbation.forward_ && perturbation.forward_->active ? perturbation.forward_ : nullptr};
  if (pert.tap && (!pert.tap_seeded || pert.tap_seeded->size() != impl_->variables.size())) {
    throw std::invalid_argument(impl_->path + ": the tap's seeds need one flag per variable");
  }
  if (pert.forward && pert.forward->seeded.size() != impl_->variables.size()) {
    throw std::invalid_argument(impl_->path + ": the forward seeds need one flag per variable");
  }
  evaluate_impl<T, true>(*impl_, values, pert);
}

template std::vector<double> Model::initial_values<double>() const;
template std::vector<AD> Model::initial_values<AD>() const;
template void Model::evaluate<double>(std::vector<double>&) const;
template void Model::evaluate<AD>(std::vector<AD>&) const;
template void Model::evaluate<double>(std::vector<double>&, const Perturbation&) const;
template void Model::evaluate<AD>(std::vector<AD>&, const Perturbation&) const;

}  // namespace gnomon::dml
