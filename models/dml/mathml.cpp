#include "models/dml/mathml.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>
#include <unordered_map>

namespace gnomon::dml::detail {

namespace {

enum class Arity { kUnary, kBinary, kNary, kUnaryOrBinary };

struct Operator {
  OpCode code;
  Arity arity;
};

const std::unordered_map<std::string_view, Operator>& operators() {
  static const std::unordered_map<std::string_view, Operator> table = {
      {"plus", {OpCode::kAdd, Arity::kNary}},
      {"times", {OpCode::kMul, Arity::kNary}},
      {"minus", {OpCode::kSub, Arity::kUnaryOrBinary}},
      {"divide", {OpCode::kDiv, Arity::kBinary}},
      {"power", {OpCode::kPow, Arity::kBinary}},
      {"abs", {OpCode::kAbs, Arity::kUnary}},
      {"sqrt", {OpCode::kSqrt, Arity::kUnary}},  // not MathML 2 content, but harmless
      {"exp", {OpCode::kExp, Arity::kUnary}},
      {"ln", {OpCode::kLn, Arity::kUnary}},
      {"log", {OpCode::kLog10, Arity::kUnary}},
      {"floor", {OpCode::kFloor, Arity::kUnary}},
      {"ceiling", {OpCode::kCeil, Arity::kUnary}},
      {"min", {OpCode::kMin, Arity::kNary}},
      {"max", {OpCode::kMax, Arity::kNary}},
      {"sin", {OpCode::kSin, Arity::kUnary}},
      {"cos", {OpCode::kCos, Arity::kUnary}},
      {"tan", {OpCode::kTan, Arity::kUnary}},
      {"arcsin", {OpCode::kAsin, Arity::kUnary}},
      {"arccos", {OpCode::kAcos, Arity::kUnary}},
      {"arctan", {OpCode::kAtan, Arity::kUnary}},
      {"sec", {OpCode::kSec, Arity::kUnary}},
      {"csc", {OpCode::kCsc, Arity::kUnary}},
      {"cot", {OpCode::kCot, Arity::kUnary}},
      {"arcsec", {OpCode::kAsec, Arity::kUnary}},
      {"arccsc", {OpCode::kAcsc, Arity::kUnary}},
      {"arccot", {OpCode::kAcot, Arity::kUnary}},
      {"root", {OpCode::kRoot, Arity::kUnary}},  // the radicand; <degree> is apart
      {"rem", {OpCode::kRem, Arity::kBinary}},
      {"quotient", {OpCode::kQuotient, Arity::kBinary}},
      {"xor", {OpCode::kXor, Arity::kNary}},
      {"lt", {OpCode::kLt, Arity::kBinary}},
      {"leq", {OpCode::kLe, Arity::kBinary}},
      {"gt", {OpCode::kGt, Arity::kBinary}},
      {"geq", {OpCode::kGe, Arity::kBinary}},
      {"eq", {OpCode::kEq, Arity::kBinary}},
      {"neq", {OpCode::kNe, Arity::kBinary}},
      {"and", {OpCode::kAnd, Arity::kNary}},
      {"or", {OpCode::kOr, Arity::kNary}},
      {"not", {OpCode::kNot, Arity::kUnary}},
  };
  return table;
}

class Compiler {
 public:
  Compiler(const Reporter& report, const Resolver& resolve, std::vector<Op>& ops)
      : report_(report), resolve_(resolve), ops_(ops) {}

  void expression(const xmlNode* node) {
    const std::string_view name = local_name(node);
    if (name == "cn") return number(node);
    if (name == "ci") {
      const std::string id = trimmed(own_text(node));
      if (id.empty()) report_.fail(node, "empty <ci>");
      return push({OpCode::kVar, resolve_(id, node), 0.0});
    }
    if (name == "pi") return push({OpCode::kConst, 0, std::numbers::pi});
    if (name == "exponentiale") return push({OpCode::kConst, 0, std::numbers::e});
    if (name == "true") return push({OpCode::kConst, 0, 1.0});
    if (name == "infinity")
      return push({OpCode::kConst, 0, std::numeric_limits<double>::infinity()});
    if (name == "notanumber") {
      return push({OpCode::kConst, 0, std::numeric_limits<double>::quiet_NaN()});
    }
    if (name == "false") return push({OpCode::kConst, 0, 0.0});
    if (name == "piecewise") return piecewise(node);
    if (name == "apply") return apply(node);
    report_.fail(node, "unsupported MathML element <" + std::string(name) + ">");
  }

  std::uint32_t max_depth() const { return max_depth_; }

 private:
  void push(const Op& op) {
    ops_.push_back(op);
    grow(1);
  }
  void grow(int delta) {
    depth_ += delta;
    max_depth_ = std::max<std::uint32_t>(max_depth_, static_cast<std::uint32_t>(depth_));
  }
  void emit(OpCode code, std::uint32_t operands) {
    ops_.push_back({code, operands, 0.0});
    grow(1 - static_cast<int>(operands));
  }

  void number(const xmlNode* node) {
    const auto type = attribute(node, "type");
    const std::string kind = type ? trimmed(*type) : "real";
    if (kind == "complex-cartesian" || kind == "complex-polar") {
      report_.fail(node, "complex <cn type=\"" + kind +
                             "\"> is not supported: DAVE-ML 2.0 signals are real scalars");
    }
    if (const auto base = attribute(node, "base"); base && trimmed(*base) != "10") {
      report_.fail(node, "<cn base=\"" + trimmed(*base) + "\"> is not supported (base 10 only)");
    }
    if (kind == "real" || kind == "integer" || kind == "double") {
      if (first_element(node)) report_.fail(node, "<cn> of type " + kind + " holds an element");
      return push(
          {OpCode::kConst, 0, report_.number(trimmed(own_text(node)), line_of(node), "<cn>")});
    }
    if (kind == "e-notation" || kind == "rational") {
      return push({OpCode::kConst, 0, separated_number(node, kind)});
    }
    report_.fail(node, "unsupported <cn> type '" + kind + "'");
  }

  // Two text parts around <sep/>: mantissa and exponent, or numerator and denominator.
  double separated_number(const xmlNode* node, const std::string& kind) const {
    std::string parts[2];
    int part = 0;
    for (const xmlNode* c = node->children; c; c = c->next) {
      if (c->type == XML_ELEMENT_NODE) {
        if (!is(c, "sep") || part == 1)
          report_.fail(c, "<cn type=\"" + kind + "\"> needs one <sep/>");
        part = 1;
      } else if (c->type == XML_TEXT_NODE && c->content) {
        parts[part] += reinterpret_cast<const char*>(c->content);
      }
    }
    if (part != 1) report_.fail(node, "<cn type=\"" + kind + "\"> needs one <sep/>");
    const double a = report_.number(trimmed(parts[0]), line_of(node), "<cn>");
    const double b = report_.number(trimmed(parts[1]), line_of(node), "<cn>");
    return kind == "rational" ? a / b : a * std::pow(10.0, b);
  }

  void piecewise(const xmlNode* node) {
    std::vector<std::size_t> to_end;
    bool has_otherwise = false;
    const int base = depth_;
    for (const xmlNode* c = first_element(node); c; c = next_element(c)) {
      if (has_otherwise) report_.fail(c, "<otherwise> must be the last child of <piecewise>");
      const auto parts = child_elements(c);
      if (is(c, "piece")) {
        if (parts.size() != 2) report_.fail(c, "<piece> needs a value and a condition");
        expression(parts[1]);
        const std::size_t skip = ops_.size();
        ops_.push_back({OpCode::kJumpIfFalse, 0, 0.0});
        grow(-1);
        expression(parts[0]);
        to_end.push_back(ops_.size());
        ops_.push_back({OpCode::kJump, 0, 0.0});
        ops_[skip].arg = static_cast<std::uint32_t>(ops_.size());
        depth_ = base;  // the next piece is the other branch
      } else if (is(c, "otherwise")) {
        if (parts.size() != 1) report_.fail(c, "<otherwise> needs exactly one value");
        expression(parts[0]);
        has_otherwise = true;
      } else {
        report_.fail(c, "unsupported MathML element <" + std::string(local_name(c)) +
                            "> inside <piecewise>");
      }
    }
    if (to_end.empty() && !has_otherwise) report_.fail(node, "empty <piecewise>");
    // No piece matched and no otherwise: MathML leaves the value undefined.
    if (!has_otherwise) push({OpCode::kConst, 0, std::numeric_limits<double>::quiet_NaN()});
    for (const std::size_t j : to_end) ops_[j].arg = static_cast<std::uint32_t>(ops_.size());
    depth_ = base + 1;
  }

  // The children of an <apply> after its head: operands, and the qualifiers <degree> and
  // <logbase>, each at most once.
  struct ApplyArgs {
    std::vector<const xmlNode*> args;
    const xmlNode* logbase = nullptr;
    const xmlNode* degree = nullptr;
  };

  ApplyArgs apply_args(const xmlNode* head) const {
    ApplyArgs out;
    for (const xmlNode* c = next_element(head); c; c = next_element(c)) {
      if (is(c, "degree")) {
        if (out.degree) report_.fail(c, "more than one <degree>");
        out.degree = c;
      } else if (is(c, "logbase")) {
        if (out.logbase) report_.fail(c, "more than one <logbase>");
        out.logbase = c;
      } else {
        out.args.push_back(c);
      }
    }
    return out;
  }

  // The operator `head` names, checked against the n operands of `node`; a one-operand
  // <minus> is negation.
  Operator checked_operator(const xmlNode* node, const xmlNode* head, std::string_view name,
                            std::size_t n) const {
    const auto found = operators().find(name);
    if (found == operators().end()) {
      report_.fail(head, "unsupported MathML element <" + std::string(name) + ">");
    }
    if (first_element(head))
      report_.fail(head, "operator <" + std::string(name) + "> must be empty");
    Operator op = found->second;
    const auto arity_error = [&](const char* need) {
      report_.fail(node,
                   "<" + std::string(name) + "> takes " + need + ", got " + std::to_string(n));
    };
    switch (op.arity) {
      case Arity::kUnary:
        if (n != 1) arity_error("one argument");
        break;
      case Arity::kBinary:
        if (n != 2) arity_error("two arguments");
        break;
      case Arity::kUnaryOrBinary:
        if (n != 1 && n != 2) arity_error("one or two arguments");
        if (n == 1) op.code = OpCode::kNeg;
        break;
      case Arity::kNary:
        if (n == 0) arity_error("at least one argument");
        break;
    }
    return op;
  }

  // log_b(x) = ln(x) / ln(b), x already on the stack.
  void log_to_base(const xmlNode* logbase) {
    emit(OpCode::kLn, 1);
    const auto base = child_elements(logbase);
    if (base.size() != 1) report_.fail(logbase, "<logbase> needs exactly one value");
    expression(base[0]);
    emit(OpCode::kLn, 1);
    emit(OpCode::kDiv, 2);
  }

  void apply(const xmlNode* node) {
    const xmlNode* head = first_element(node);
    if (!head) report_.fail(node, "empty <apply>");
    const auto [args, logbase, degree] = apply_args(head);
    const std::string_view name = local_name(head);
    if (name == "piecewise") {
      if (!args.empty()) report_.fail(args.front(), "<piecewise> takes no arguments");
      return piecewise(head);
    }
    if (name == "csymbol") return csymbol(head, args);
    const std::size_t n = args.size();
    const Operator op = checked_operator(node, head, name, n);
    if (logbase && op.code != OpCode::kLog10) report_.fail(logbase, "<logbase> outside <log>");
    if (degree && op.code != OpCode::kRoot) report_.fail(degree, "<degree> outside <root>");
    if (op.code == OpCode::kRoot) return root(node, args[0], degree);
    for (const xmlNode* a : args) expression(a);
    if (op.arity == Arity::kNary && n == 1) return;  // (plus x) is x
    if (logbase) return log_to_base(logbase);
    emit(op.code, static_cast<std::uint32_t>(n));
  }

  // root(x) is the square root; with <degree>n</degree>, x^(1/n). A constant degree must be
  // positive; a computed one that is not gives NaN.
  void root(const xmlNode* node, const xmlNode* radicand, const xmlNode* degree) {
    expression(radicand);
    if (!degree) return emit(OpCode::kSqrt, 1);
    const auto parts = child_elements(degree);
    if (parts.size() != 1) report_.fail(degree, "<degree> needs exactly one value");
    const std::size_t at = ops_.size();
    expression(parts[0]);
    if (ops_.size() == at + 1 && ops_[at].code == OpCode::kConst) {
      const double n = ops_[at].value;
      if (!(n > 0.0)) {
        report_.fail(degree, "the <degree> of <root> must be a positive number, not " +
                                 trimmed(own_text(parts[0])));
      }
      if (n == 2.0) {
        ops_.pop_back();
        grow(-1);
        return emit(OpCode::kSqrt, 1);
      }
    }
    (void)node;
    emit(OpCode::kRoot, 2);
  }

  void csymbol(const xmlNode* head, const std::vector<const xmlNode*>& args) {
    const std::string url = attribute(head, "definitionURL").value_or("");
    const std::string text = trimmed(own_text(head));
    const bool atan2 = text == "atan2" || (url.size() >= 6 && url.ends_with("#atan2"));
    if (!atan2) {
      report_.fail(head, "unsupported csymbol '" + (text.empty() ? url : text) + "'");
    }
    if (args.size() != 2) report_.fail(head, "atan2 takes two arguments (y, x)");
    expression(args[0]);
    expression(args[1]);
    emit(OpCode::kAtan2, 2);
  }

  const Reporter& report_;
  const Resolver& resolve_;
  std::vector<Op>& ops_;
  int depth_ = 0;
  std::uint32_t max_depth_ = 0;
};

}  // namespace

std::uint32_t compile_math(const xmlNode* math, const Reporter& report, const Resolver& resolve,
                           std::vector<Op>& ops) {
  const auto children = child_elements(math);
  if (children.size() != 1) report.fail(math, "<math> must hold exactly one expression");
  Compiler compiler(report, resolve, ops);
  compiler.expression(children[0]);
  return compiler.max_depth();
}

}  // namespace gnomon::dml::detail
