// Tables that share an input and breakpoints share one bracket per evaluation
// (assign_bracket_slots); sharing must never leak between axes whose limits or inputs differ,
// nor from one evaluation to the next.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/dml/model.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

// T(a) = 10 a over the breakpoints 0, 1, 2, 4; U(a, b) = 10 a + b over the same breakpoints
// twice. A, B, C read T; D reads U. A and D's first axis share a bracket (input x, limits
// [0, 4]); B extrapolates, so its limits differ; C's input is y = 2x, another variable.
// `file`: one name per test, as ctest runs tests in parallel processes.
Model shared_model(const std::string& file) {
  const std::string var = "<variableDef name=\"v\" varID=\"v\" units=\"nd\"/>\n";
  std::string body =
      "<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"z\" varID=\"z\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><calculation><math><apply><times/>"
      "<cn>2</cn><ci>x</ci></apply></math></calculation></variableDef>\n";
  for (const char* id : {"A", "B", "C", "D"}) {
    body += "<variableDef name=\"" + std::string(id) + "\" varID=\"" + id +
            "\" units=\"nd\"><isOutput/></variableDef>\n";
  }
  body +=
      "<breakpointDef bpID=\"X\"><bpVals>0 1 2 4</bpVals></breakpointDef>\n"
      "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"X\"/></breakpointRefs>"
      "<dataTable>0 10 20 40</dataTable></griddedTableDef>\n"
      "<griddedTableDef gtID=\"U\"><breakpointRefs><bpRef bpID=\"X\"/><bpRef bpID=\"X\"/>"
      "</breakpointRefs><dataTable>0 1 2 4  10 11 12 14  20 21 22 24  40 41 42 44"
      "</dataTable></griddedTableDef>\n";
  const auto fn = [](const std::string& out, const std::string& refs, const std::string& table) {
    return "<function name=\"" + out + "\">" + refs + "<dependentVarRef varID=\"" + out +
           "\"/><functionDefn><griddedTableRef gtID=\"" + table +
           "\"/></functionDefn></function>\n";
  };
  body += fn("A", "<independentVarRef varID=\"x\"/>", "T");
  body += fn("B", "<independentVarRef varID=\"x\" extrapolate=\"both\"/>", "T");
  body += fn("C", "<independentVarRef varID=\"y\"/>", "T");
  body += fn("D", "<independentVarRef varID=\"x\"/><independentVarRef varID=\"z\"/>", "U");
  return Model::load(test::write_temp(file, test::dave(body)));
}

TEST(Table, SharedBracketsKeepEachAxisOwnLimitsAndInput) {
  const Model m = shared_model("shared_brackets_values.dml");
  std::vector<double> v = m.initial_values<double>();
  const std::size_t x = m.index("x"), z = m.index("z");
  const std::size_t a = m.index("A"), b = m.index("B"), c = m.index("C"), d = m.index("D");
  struct Case {
    double x, a, b, c, d;  // by hand from T(a) = 10 a, U(a, b) = 10 a + b, z = 0.5
  };
  // The same values vector throughout: a bracket from one evaluation must not reach the next.
  for (const Case& k : {Case{3.0, 30.0, 30.0, 40.0, 30.5}, Case{5.0, 40.0, 50.0, 40.0, 40.5},
                        Case{-1.0, 0.0, -10.0, 0.0, 0.5}, Case{1.5, 15.0, 15.0, 30.0, 15.5}}) {
    v[x] = k.x;
    v[z] = 0.5;
    m.evaluate(v);
    EXPECT_DOUBLE_EQ(v[a], k.a) << "x = " << k.x;
    EXPECT_DOUBLE_EQ(v[b], k.b) << "x = " << k.x;
    EXPECT_DOUBLE_EQ(v[c], k.c) << "x = " << k.x;
    EXPECT_DOUBLE_EQ(v[d], k.d) << "x = " << k.x;
  }
}

TEST(Table, SharedBracketsCarryEachAxisOwnDerivative) {
  const Model m = shared_model("shared_brackets_derivatives.dml");
  std::vector<AD> v = m.initial_values<AD>();
  const std::size_t x = m.index("x"), z = m.index("z");
  // x = 3: A, B slope 10 (B's slope is the same inside), C's input y = 6 is held at 4: zero;
  // D: 10 along x and 1 along z (z = 0.5 inside [0, 1]).
  v[x] = AD(3.0, 2, 0);
  v[z] = AD(0.5, 2, 1);
  m.evaluate(v);
  EXPECT_DOUBLE_EQ(v[m.index("A")].derivatives()(0), 10.0);
  EXPECT_DOUBLE_EQ(v[m.index("B")].derivatives()(0), 10.0);
  EXPECT_DOUBLE_EQ(v[m.index("C")].derivatives()(0), 0.0);
  EXPECT_DOUBLE_EQ(v[m.index("D")].derivatives()(0), 10.0);
  EXPECT_DOUBLE_EQ(v[m.index("D")].derivatives()(1), 1.0);
  // x = 5: A and D held (zero along x), B extrapolates with slope 20 / 2 = 10.
  v[x] = AD(5.0, 2, 0);
  v[z] = AD(0.5, 2, 1);
  m.evaluate(v);
  EXPECT_DOUBLE_EQ(v[m.index("A")].derivatives()(0), 0.0);
  EXPECT_DOUBLE_EQ(v[m.index("B")].derivatives()(0), 10.0);
  EXPECT_DOUBLE_EQ(v[m.index("D")].derivatives()(0), 0.0);
  // x = 1.5: C's input y = 3 is inside, slope 10 per unit of y, 20 per unit of x.
  v[x] = AD(1.5, 2, 0);
  v[z] = AD(0.5, 2, 1);
  m.evaluate(v);
  EXPECT_DOUBLE_EQ(v[m.index("C")].derivatives()(0), 20.0);
}

}  // namespace
}  // namespace gnomon::dml
