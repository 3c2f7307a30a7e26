// fuse_operands() folds a variable or constant push into the binary op after it; it must not
// when a piecewise jump lands on that op, and fused ops keep their derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/dml/model.hpp"
#include "models/dml/program.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

Model one_calculation(const std::string& name, const std::string& math) {
  return Model::load(test::write_temp(
      name, test::dave("<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
                       "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><calculation><math>" +
                       math + "</math></calculation><isOutput/></variableDef>\n")));
}

double y_at(const Model& m, double x) {
  std::vector<double> v = m.initial_values<double>();
  v[m.index("x")] = x;
  m.evaluate(v);
  return v[m.index("y")];
}

TEST(FuseOperands, JumpOntoTheBinaryOpKeepsItsPush) {
  // y = x + (10 if x > 0 else x): the first piece jumps straight to the outer plus, past the
  // otherwise's push of x, so that push must stay a push.
  const Model m = one_calculation(
      "fuse_jump.dml",
      "<apply><plus/><ci>x</ci><piecewise><piece><cn>10</cn><apply><gt/><ci>x</ci><cn>0</cn>"
      "</apply></piece><otherwise><ci>x</ci></otherwise></piecewise></apply>");
  EXPECT_EQ(y_at(m, 1.0), 11.0);
  EXPECT_EQ(y_at(m, -2.0), -4.0);
  // x - (x if x < 3 else 5): the jump lands on the subtraction.
  const Model s = one_calculation(
      "fuse_jump_sub.dml",
      "<apply><minus/><ci>x</ci><piecewise><piece><ci>x</ci><apply><lt/><ci>x</ci><cn>3</cn>"
      "</apply></piece><otherwise><cn>5</cn></otherwise></piecewise></apply>");
  EXPECT_EQ(y_at(s, 1.0), 0.0);
  EXPECT_EQ(y_at(s, 4.0), -1.0);
}

TEST(FuseOperands, FusesPushesAndRemapsJumps) {
  // (x + 2 if x > 1 else 7), as mathml.cpp compiles a piecewise.
  using detail::OpCode;
  std::vector<detail::Op> ops = {
      {OpCode::kVar, 0, 0.0},          // 0
      {OpCode::kConst, 0, 1.0},        // 1 fuses with 2 into GtK
      {OpCode::kGt, 0, 0.0},           // 2
      {OpCode::kJumpIfFalse, 8, 0.0},  // 3 to the otherwise
      {OpCode::kVar, 0, 0.0},          // 4
      {OpCode::kConst, 0, 2.0},        // 5 fuses with 6 into AddK
      {OpCode::kAdd, 2, 0.0},          // 6
      {OpCode::kJump, 9, 0.0},         // 7 to the end
      {OpCode::kConst, 0, 7.0},        // 8
  };
  detail::fuse_operands(ops, 0);
  ASSERT_EQ(ops.size(), 7u);
  EXPECT_EQ(ops[1].code, OpCode::kGtK);
  EXPECT_EQ(ops[1].value, 1.0);
  EXPECT_EQ(ops[2].code, OpCode::kJumpIfFalse);
  EXPECT_EQ(ops[2].arg, 6u);  // the otherwise constant moved from 8 to 6
  EXPECT_EQ(ops[4].code, OpCode::kAddK);
  EXPECT_EQ(ops[4].value, 2.0);
  EXPECT_EQ(ops[5].code, OpCode::kJump);
  EXPECT_EQ(ops[5].arg, 7u);  // one past the end
  EXPECT_EQ(ops[6].code, OpCode::kConst);
}

TEST(FuseOperands, FusedOpsCarryDerivatives) {
  // y = 3x - x/2 + x^2 + x^3 - x*x + (x > 1) + 4/x (MulK, DivK, Square, PowK, MulV, GtK,
  // DivV); d/dx at x = 2: 3 - 0.5 + 4 + 12 - 4 + 0 - 1 = 13.5.
  const Model m =
      one_calculation("fuse_ad.dml",
                      "<apply><plus/><apply><times/><ci>x</ci><cn>3</cn></apply>"
                      "<apply><minus/><apply><divide/><ci>x</ci><cn>2</cn></apply></apply>"
                      "<apply><power/><ci>x</ci><cn>2</cn></apply>"
                      "<apply><power/><ci>x</ci><cn>3</cn></apply>"
                      "<apply><minus/><apply><times/><ci>x</ci><ci>x</ci></apply></apply>"
                      "<apply><gt/><ci>x</ci><cn>1</cn></apply>"
                      "<apply><divide/><cn>4</cn><ci>x</ci></apply></apply>");
  std::vector<AD> v = m.initial_values<AD>();
  v[m.index("x")] = AD(2.0, 1, 0);
  m.evaluate(v);
  const AD& y = v[m.index("y")];
  EXPECT_DOUBLE_EQ(y.value(), 6.0 - 1.0 + 4.0 + 8.0 - 4.0 + 1.0 + 2.0);
  EXPECT_DOUBLE_EQ(y.derivatives()(0), 13.5);
  EXPECT_EQ(y_at(m, 2.0), y.value());
}

}  // namespace
}  // namespace gnomon::dml
