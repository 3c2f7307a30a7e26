// What conformance/variable_flags.dml declares about its variables (DAVE-ML 2.0 variableDef
// flags and limits), through the API and `gnomon dml info`.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include "apps/gnomon/commands.hpp"
#include "models/dml/model.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

const std::string kFile = std::string(GNOMON_DML_CONFORMANCE_DIR) + "/variable_flags.dml";

TEST(VariableFlags, EveryFlagAndLimitIsKept) {
  const Model m = Model::load(kFile);
  const VariableInfo& alpha = m.variables()[m.index("alpha")];
  EXPECT_TRUE(alpha.declared_input);
  EXPECT_TRUE(alpha.is_std_aiaa);
  EXPECT_FALSE(alpha.is_control);
  const VariableInfo& de = m.variables()[m.index("de")];
  EXPECT_TRUE(de.declared_input);
  EXPECT_TRUE(de.is_control);
  EXPECT_FALSE(de.is_disturbance);
  EXPECT_EQ(de.initial_value, 2.0);
  EXPECT_EQ(de.min_value, -25.0);
  EXPECT_EQ(de.max_value, 25.0);
  const VariableInfo& gust = m.variables()[m.index("gust")];
  EXPECT_TRUE(gust.declared_input);
  EXPECT_TRUE(gust.is_disturbance);
  const VariableInfo& q = m.variables()[m.index("q")];
  EXPECT_TRUE(q.is_state);
  EXPECT_FALSE(q.is_state_deriv);
  const VariableInfo& qdot = m.variables()[m.index("qdot")];
  EXPECT_TRUE(qdot.is_state_deriv);
  EXPECT_TRUE(qdot.is_output);
  EXPECT_FALSE(qdot.is_input);
  EXPECT_EQ(qdot.max_value, 10.0);
  // The caller feeds the isInput, isControl and isDisturbance variables, in file order.
  const std::vector<std::size_t> inputs = m.declared_inputs();
  ASSERT_EQ(inputs.size(), 4u);
  EXPECT_EQ(m.variables()[inputs[1]].var_id, "de");
  EXPECT_EQ(m.variables()[inputs[2]].var_id, "gust");
}

TEST(VariableFlags, InfoMarksControlsDisturbancesAndStates) {
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  const int status = cli::cmd_dml({"info", kFile});
  std::cout.rdbuf(old);
  EXPECT_EQ(status, 0);
  const std::string text = out.str();
  EXPECT_NE(text.find("de (elevator) deg, initial 2, control\n"), std::string::npos) << text;
  EXPECT_NE(text.find("gust (gust) rad_s2, initial 0.5, disturbance\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  states: q\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  state derivatives: qdot\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  standard AIAA names: alpha\n"), std::string::npos) << text;
}

TEST(VariableFlags, AComputedControlIsRefused) {
  // Line 4 the variableDef marked isControl that a calculation computes.
  const std::string path = test::write_temp(
      "computed_control.dml",
      test::dave("<variableDef name=\"u\" varID=\"u\" units=\"nd\"><calculation><math><cn>1</cn>"
                 "</math></calculation><isControl/></variableDef>\n"));
  try {
    (void)Model::load(path);
    FAIL() << "loaded";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":4: variable 'u' is marked isControl but is computed");
  }
}

}  // namespace
}  // namespace gnomon::dml
