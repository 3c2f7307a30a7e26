// AdjointTap's chain mode (the adjoint's backward pass): on a small file whose derivatives are
// worked by hand, a chained evaluation keeps the caller's directions exact, gives each output
// its own direction and records d(output)/d(seed) for the tabulated variable, with the points
// and weights of its lookup.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/dml/model.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

// T(x) tabulated on 0, 1, 2 as 0, 10, 40 (linear between); y = u T + 3 x, z = T^2 and
// w = 2 u, all outputs; T is not one.
Model hand_model() {
  const std::string body =
      "<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"u\" varID=\"u\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"T\" varID=\"T\" units=\"nd\"/>\n"
      "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><calculation><math><apply><plus/>"
      "<apply><times/><ci>u</ci><ci>T</ci></apply><apply><times/><cn>3</cn><ci>x</ci></apply>"
      "</apply></math></calculation><isOutput/></variableDef>\n"
      "<variableDef name=\"z\" varID=\"z\" units=\"nd\"><calculation><math><apply><times/>"
      "<ci>T</ci><ci>T</ci></apply></math></calculation><isOutput/></variableDef>\n"
      "<variableDef name=\"w\" varID=\"w\" units=\"nd\"><calculation><math><apply><times/>"
      "<cn>2</cn><ci>u</ci></apply></math></calculation><isOutput/></variableDef>\n"
      "<breakpointDef bpID=\"X\"><bpVals>0 1 2</bpVals></breakpointDef>\n"
      "<griddedTableDef gtID=\"G\"><breakpointRefs><bpRef bpID=\"X\"/></breakpointRefs>"
      "<dataTable>0 10 40</dataTable></griddedTableDef>\n"
      "<function name=\"F\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"T\"/>"
      "<functionDefn><griddedTableRef gtID=\"G\"/></functionDefn></function>\n";
  return Model::load(test::write_temp("tap_chain.dml", test::dave(body)));
}

// The hand model's inputs with `width` directions: x = 0.5 along direction 0, u = 2 along
// direction 1 or (u_seeded false) a constant.
std::vector<AD> hand_inputs(const Model& m, int width, bool u_seeded) {
  std::vector<AD> v = m.initial_values<AD>();
  for (AD& a : v) a = ad_constant(a.value(), width);
  v[m.index("x")] = AD(0.5, width, 0);
  v[m.index("u")] = u_seeded ? AD(2.0, width, 1) : ad_constant(2.0, width);
  return v;
}

// Chain mode with the outputs' directions from 2.
void start_chain(AdjointTap& tap) {
  tap.recording = true;
  tap.chain = true;
  tap.output_direction = 2;
}

TEST(TapChain, OutputsGetTheirDirectionsAndTheSeedsRowsByHand) {
  const Model m = hand_model();
  AdjointTap tap;
  std::vector<std::uint8_t> seeded(m.variables().size(), 0);
  seeded[m.index("T")] = 1;
  Perturbation p(m);
  p.set_tap(&tap, &seeded, 3);
  // Directions: 0 = x, 1 = u, then the outputs y and z from 2.
  std::vector<AD> v = hand_inputs(m, 4, true);
  start_chain(tap);
  m.evaluate(v, p);
  // At x = 0.5: T = 5, dT/dx = 10; y = 2 * 5 + 1.5, z = 25.
  const AD& y = v[m.index("y")];
  const AD& z = v[m.index("z")];
  EXPECT_DOUBLE_EQ(y.value(), 11.5);
  EXPECT_DOUBLE_EQ(z.value(), 25.0);
  ASSERT_EQ(y.derivatives().size(), 4);
  // dy/dx = u dT/dx + 3, dy/du = T; dz/dx = 2 T dT/dx; each output its own unit direction.
  EXPECT_DOUBLE_EQ(y.derivatives()[0], 23.0);
  EXPECT_DOUBLE_EQ(y.derivatives()[1], 5.0);
  EXPECT_DOUBLE_EQ(y.derivatives()[2], 1.0);
  EXPECT_DOUBLE_EQ(y.derivatives()[3], 0.0);
  EXPECT_DOUBLE_EQ(z.derivatives()[0], 100.0);
  EXPECT_DOUBLE_EQ(z.derivatives()[1], 0.0);
  EXPECT_DOUBLE_EQ(z.derivatives()[2], 0.0);
  EXPECT_DOUBLE_EQ(z.derivatives()[3], 1.0);
  // w does not depend on T: no direction of its own.
  const AD& w = v[m.index("w")];
  EXPECT_DOUBLE_EQ(w.derivatives()[0], 0.0);
  EXPECT_DOUBLE_EQ(w.derivatives()[1], 2.0);
  EXPECT_DOUBLE_EQ(w.derivatives()[2], 0.0);
  EXPECT_DOUBLE_EQ(w.derivatives()[3], 0.0);
  EXPECT_FALSE(tap.overflow);
  EXPECT_EQ(tap.output_direction, 4u);
  // One seed (T), its lookup's two points at weight 1/2 each.
  ASSERT_EQ(tap.seeds.size(), 1u);
  EXPECT_EQ(tap.seeds[0].owner, 3u);
  EXPECT_EQ(tap.seeds[0].var, m.index("T"));
  ASSERT_EQ(tap.seeds[0].point_count, 2u);
  EXPECT_EQ(tap.points[0], 0u);
  EXPECT_EQ(tap.points[1], 1u);
  EXPECT_DOUBLE_EQ(tap.weights[0], 0.5);
  EXPECT_DOUBLE_EQ(tap.weights[1], 0.5);
  // d(y)/dT = u = 2, d(z)/dT = 2 T = 10, outputs in file order.
  ASSERT_EQ(tap.blocks.size(), 1u);
  const AdjointTap::Block& b = tap.blocks[0];
  EXPECT_EQ(b.seed_begin, 0u);
  EXPECT_EQ(b.seed_count, 1u);
  EXPECT_EQ(b.direction, 2u);
  EXPECT_EQ(b.output_count, 2u);
  ASSERT_EQ(tap.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(tap.rows[0], 2.0);
  EXPECT_DOUBLE_EQ(tap.rows[1], 10.0);
  EXPECT_TRUE(tap.recording);
  EXPECT_TRUE(tap.chain);
}

TEST(TapChain, OutputsPastTheCallersWidthOverflow) {
  const Model m = hand_model();
  AdjointTap tap;
  std::vector<std::uint8_t> seeded(m.variables().size(), 0);
  seeded[m.index("T")] = 1;
  Perturbation p(m);
  p.set_tap(&tap, &seeded, 0);
  // Room for y's direction, not z's; u constant, so that T reaches y as well as z.
  std::vector<AD> v = hand_inputs(m, 3, false);
  start_chain(tap);
  m.evaluate(v, p);
  EXPECT_TRUE(tap.overflow);
}

}  // namespace
}  // namespace gnomon::dml
