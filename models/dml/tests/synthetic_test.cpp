// Features the NESC files do not exercise: 3-D tables, extrapolation, min/max limits, and the
// rest of the MathML subset, on small files written by the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "models/dml/model.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

using test::dave;
using test::write_temp;

std::string input(const std::string& id) {
  return "<variableDef name=\"" + id + "\" varID=\"" + id +
         "\" units=\"nd\"><isInput/></variableDef>\n";
}

std::string calc(const std::string& id, const std::string& math) {
  return "<variableDef name=\"" + id + "\" varID=\"" + id + "\" units=\"nd\"><calculation><math>" +
         math + "</math></calculation><isOutput/></variableDef>\n";
}

// f = 1 + 2x + 3y + 4z + xyz is multilinear, so interpolation reproduces it exactly.
double f(double x, double y, double z) {
  return 1 + 2 * x + 3 * y + 4 * z + x * y * z;
}

Model three_d_table() {
  const double xs[] = {0, 1, 3}, ys[] = {-1, 2}, zs[] = {0, 0.5, 1, 4};
  std::string data;
  for (double x : xs) {
    for (double y : ys) {
      for (double z : zs) data += std::to_string(f(x, y, z)) + " ";
    }
  }
  const std::string body =
      input("x") + input("y") + input("z") +
      "<variableDef name=\"t\" varID=\"t\" units=\"nd\"><isOutput/></variableDef>\n"
      "<breakpointDef bpID=\"X\"><bpVals>0 1 3</bpVals></breakpointDef>\n"
      "<breakpointDef bpID=\"Y\"><bpVals>-1, 2</bpVals></breakpointDef>\n"
      "<breakpointDef bpID=\"Z\"><bpVals>0, 0.5, 1, 4</bpVals></breakpointDef>\n"
      "<griddedTableDef gtID=\"G\"><breakpointRefs><bpRef bpID=\"X\"/><bpRef bpID=\"Y\"/>"
      "<bpRef bpID=\"Z\"/></breakpointRefs><dataTable>" +
      data +
      "</dataTable></griddedTableDef>\n"
      "<function name=\"F\"><independentVarRef varID=\"x\" extrapolate=\"both\"/>"
      "<independentVarRef varID=\"y\" extrapolate=\"neither\"/>"
      "<independentVarRef varID=\"z\" max=\"2\" extrapolate=\"max\"/>"
      "<dependentVarRef varID=\"t\"/><functionDefn><griddedTableRef gtID=\"G\"/></functionDefn>"
      "</function>\n";
  return Model::load(write_temp("three_d.dml", dave(body)));
}

double table_at(const Model& m, double x, double y, double z) {
  std::vector<double> v = m.initial_values<double>();
  v[m.index("x")] = x, v[m.index("y")] = y, v[m.index("z")] = z;
  m.evaluate(v);
  return v[m.index("t")];
}

TEST(Synthetic, ThreeDimensionalTableIsExactForAMultilinearFunction) {
  const Model m = three_d_table();
  ASSERT_EQ(m.tables().size(), 1u);
  EXPECT_EQ(m.tables()[0].dims, (std::vector<std::size_t>{3, 2, 4}));
  const double tol = 1e-5;  // the data were printed with 6 decimals
  EXPECT_NEAR(table_at(m, 0.3, 0.7, 0.2), f(0.3, 0.7, 0.2), tol);
  EXPECT_NEAR(table_at(m, 2.0, -1.0, 0.75), f(2.0, -1.0, 0.75), tol);
  EXPECT_NEAR(table_at(m, 1.0, 2.0, 1.0), f(1.0, 2.0, 1.0), tol);  // a grid point
}

TEST(Synthetic, ExtrapolationAndLimitsPerAxis) {
  const Model m = three_d_table();
  const double tol = 1e-5;
  // x extrapolates both ways along the end intervals.
  EXPECT_NEAR(table_at(m, -2.0, 0.5, 0.25), f(-2.0, 0.5, 0.25), tol);
  EXPECT_NEAR(table_at(m, 5.0, 0.5, 0.25), f(5.0, 0.5, 0.25), tol);
  // y does not: held at its breakpoint ends.
  EXPECT_NEAR(table_at(m, 0.5, 9.0, 0.25), f(0.5, 2.0, 0.25), tol);
  EXPECT_NEAR(table_at(m, 0.5, -9.0, 0.25), f(0.5, -1.0, 0.25), tol);
  // z may extrapolate above, but max = 2 limits it first; below it is held at 0.
  EXPECT_NEAR(table_at(m, 0.5, 0.5, 3.0), f(0.5, 0.5, 2.0), tol);
  EXPECT_NEAR(table_at(m, 0.5, 0.5, -1.0), f(0.5, 0.5, 0.0), tol);
}

TEST(Synthetic, TableGradientAlongEveryAxis) {
  const Model m = three_d_table();
  std::vector<AD> v = m.initial_values<AD>();
  const double x = 0.3, y = 0.7, z = 0.2;
  v[m.index("x")] = AD(x, 3, 0), v[m.index("y")] = AD(y, 3, 1), v[m.index("z")] = AD(z, 3, 2);
  m.evaluate(v);
  const Derivatives d = v[m.index("t")].derivatives();
  EXPECT_NEAR(d(0), 2 + y * z, 1e-4);
  EXPECT_NEAR(d(1), 3 + x * z, 1e-4);
  EXPECT_NEAR(d(2), 4 + x * y, 1e-4);
}

TEST(Synthetic, MathMlOperators) {
  const std::string ax = "<ci>a</ci>";
  const std::string body =
      input("a") + input("b") +
      calc("s", "<apply><plus/><apply><sin/>" + ax + "</apply><apply><cos/>" + ax +
                    "</apply><apply><tan/>" + ax + "</apply></apply>") +
      calc("e", "<apply><times/><apply><exp/>" + ax +
                    "</apply><apply><ln/><ci>b</ci></apply>"
                    "<apply><log/><cn>1000</cn></apply></apply>") +
      calc("r",
           "<apply><minus/><apply><floor/><cn type=\"e-notation\">2.5<sep/>1</cn></apply>"
           "<apply><ceiling/><cn>-1.5</cn></apply></apply>") +
      calc("m",
           "<apply><plus/><apply><min/><ci>a</ci><ci>b</ci><cn>0.25</cn></apply>"
           "<apply><max/><ci>a</ci><ci>b</ci></apply><apply><abs/><cn>-3</cn></apply></apply>") +
      calc("t",
           "<apply><plus/><apply><arcsin/><cn>0.5</cn></apply><apply><arccos/><cn>0.5</cn>"
           "</apply><apply><arctan/><cn>1</cn></apply><pi/></apply>") +
      calc("q",
           "<apply><divide/><apply><power/><ci>b</ci><cn>3</cn></apply><apply><sqrt/>"
           "<cn>16</cn></apply></apply>") +
      calc(
          "l",
          "<apply><plus/><apply><and/><apply><lt/><ci>a</ci><ci>b</ci></apply><apply><leq/>"
          "<ci>a</ci><ci>a</ci></apply></apply><apply><or/><apply><gt/><ci>a</ci><ci>b</ci>"
          "</apply><apply><geq/><ci>a</ci><ci>b</ci></apply></apply><apply><not/><apply><eq/>"
          "<ci>a</ci><ci>b</ci></apply></apply><apply><neq/><ci>a</ci><ci>a</ci></apply></apply>") +
      calc("p",
           "<piecewise><piece><cn>1</cn><apply><gt/><ci>a</ci><cn>1</cn></apply></piece>"
           "<piece><cn>2</cn><apply><gt/><ci>a</ci><cn>0</cn></apply></piece>"
           "<otherwise><cn>3</cn></otherwise></piecewise>") +
      calc("g",
           "<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\">"
           "atan2</csymbol><ci>a</ci><ci>b</ci></apply>");
  const Model m = Model::load(write_temp("mathml.dml", dave(body)));
  std::vector<double> v = m.initial_values<double>();
  const double a = 0.4, b = 2.0;
  v[m.index("a")] = a, v[m.index("b")] = b;
  m.evaluate(v);
  const auto at = [&](const char* id) { return v[m.index(id)]; };
  EXPECT_NEAR(at("s"), std::sin(a) + std::cos(a) + std::tan(a), 1e-15);
  EXPECT_NEAR(at("e"), std::exp(a) * std::log(b) * 3.0, 1e-14);
  EXPECT_EQ(at("r"), 25.0 - (-1.0));
  EXPECT_EQ(at("m"), 0.25 + 2.0 + 3.0);
  EXPECT_NEAR(at("t"),
              std::numbers::pi / 6 + std::numbers::pi / 3 + std::numbers::pi / 4 + std::numbers::pi,
              1e-15);
  EXPECT_EQ(at("q"), 2.0);
  EXPECT_EQ(at("l"), 1.0 + 0.0 + 1.0 + 0.0);
  EXPECT_EQ(at("p"), 2.0);
  EXPECT_NEAR(at("g"), std::atan2(a, b), 1e-15);  // first argument is y

  // AD through power, atan2 and the chosen min/max branches.
  std::vector<AD> w = m.initial_values<AD>();
  w[m.index("a")] = AD(a, 2, 0), w[m.index("b")] = AD(b, 2, 1);
  m.evaluate(w);
  const auto d = [&](const char* id, int k) { return w[m.index(id)].derivatives()(k); };
  EXPECT_NEAR(d("q", 1), 3 * b * b / 4, 1e-14);
  EXPECT_NEAR(d("g", 0), b / (a * a + b * b), 1e-15);
  EXPECT_NEAR(d("g", 1), -a / (a * a + b * b), 1e-15);
  EXPECT_EQ(d("m", 0), 0.0);  // min picked 0.25, max picked b
  EXPECT_EQ(d("m", 1), 1.0);
  EXPECT_EQ(d("r", 0), 0.0);
}

// An expression deeper than the evaluator's fixed stack, its deepest op n-ary (which spills the
// topmost value): the value stack comes from the heap and must hold it all. y = x + (x + (...
// (x + x + x))) with `depth` nested plus elements counts depth + 2 x.
TEST(Synthetic, DeepExpressionBeyondTheFixedStack) {
  for (const int depth : {3, 62, 63, 64, 65, 80}) {
    std::string math = "<apply><plus/><ci>a</ci><ci>a</ci><ci>a</ci></apply>";
    for (int k = 1; k < depth; ++k) math = "<apply><plus/><ci>a</ci>" + math + "</apply>";
    const Model m = Model::load(
        write_temp("deep_" + std::to_string(depth) + ".dml", dave(input("a") + calc("y", math))));
    std::vector<double> v = m.initial_values<double>();
    v[m.index("a")] = 0.5;
    m.evaluate(v);
    EXPECT_EQ(v[m.index("y")], 0.5 * (depth + 2)) << depth;
    std::vector<AD> w = m.initial_values<AD>();
    w[m.index("a")] = AD(0.5, 1, 0);
    m.evaluate(w);
    EXPECT_EQ(w[m.index("y")].derivatives()(0), depth + 2.0) << depth;
  }
}

}  // namespace
}  // namespace gnomon::dml
