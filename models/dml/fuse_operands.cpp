// The peephole pass behind the fused ops of program.hpp. An aero database's calculations are
// mostly sums and products of a variable and a constant or another variable; fusing the push
// of the second operand into its op removes about a third of the dispatches.
#include <vector>

#include "models/dml/program.hpp"

namespace gnomon::dml::detail {

namespace {

// The fused code for `binary` taking its second operand from a kVar or kConst `push`, or
// `binary` itself when there is none. n-ary add and mul fuse only with two operands.
OpCode fused(const Op& push, const Op& binary) {
  const bool var = push.code == OpCode::kVar;
  if (!var && push.code != OpCode::kConst) return binary.code;
  switch (binary.code) {
    case OpCode::kAdd:
      return binary.arg == 2 ? (var ? OpCode::kAddV : OpCode::kAddK) : binary.code;
    case OpCode::kMul:
      return binary.arg == 2 ? (var ? OpCode::kMulV : OpCode::kMulK) : binary.code;
    case OpCode::kSub:
      return var ? OpCode::kSubV : OpCode::kSubK;
    case OpCode::kDiv:
      return var ? OpCode::kDivV : OpCode::kDivK;
    case OpCode::kGt:
      return var ? OpCode::kGtV : OpCode::kGtK;
    case OpCode::kLt:
      return var ? OpCode::kLtV : OpCode::kLtK;
    case OpCode::kPow:
      if (var) return binary.code;
      return push.value == 2.0 ? OpCode::kSquare : OpCode::kPowK;
    default:
      return binary.code;
  }
}

bool is_jump(OpCode c) {
  return c == OpCode::kJump || c == OpCode::kJumpIfFalse;
}

}  // namespace

void fuse_operands(std::vector<Op>& ops, std::size_t begin) {
  const std::size_t end = ops.size();
  // A jump landing on the binary op would skip the push it relies on.
  std::vector<bool> target(end + 1 - begin, false);
  for (std::size_t i = begin; i < end; ++i) {
    if (is_jump(ops[i].code)) target[ops[i].arg - begin] = true;
  }
  std::vector<Op> out;
  std::vector<std::uint32_t> moved(end + 1 - begin);  // old index -> new index
  for (std::size_t i = begin; i < end; ++i) {
    moved[i - begin] = static_cast<std::uint32_t>(begin + out.size());
    if (i + 1 < end && !target[i + 1 - begin]) {
      const OpCode code = fused(ops[i], ops[i + 1]);
      if (code != ops[i + 1].code) {
        moved[i + 1 - begin] = moved[i - begin];
        out.push_back({code, ops[i].arg, ops[i].value});
        ++i;
        continue;
      }
    }
    out.push_back(ops[i]);
  }
  moved[end - begin] = static_cast<std::uint32_t>(begin + out.size());
  for (Op& op : out) {
    if (is_jump(op.code)) op.arg = moved[op.arg - begin];
  }
  ops.resize(begin);
  ops.insert(ops.end(), out.begin(), out.end());
}

}  // namespace gnomon::dml::detail
