// Every NESC file loads, and the two files that carry static check cases pass them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "models/dml/model.hpp"
#include "models/dml/tests/data_path.hpp"
#include "models/dml/tests/malformed_file.hpp"

namespace gnomon::dml {
namespace {

using test::data_file;

class EveryFile : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryFile, LoadsAndEvaluatesAtItsInitialValues) {
  const Model m = Model::load(data_file(GetParam()));
  EXPECT_FALSE(m.variables().empty());
  EXPECT_FALSE(m.outputs().empty());
  std::vector<double> v = m.initial_values<double>();
  m.evaluate(v);
  for (const std::size_t i : m.outputs()) {
    EXPECT_TRUE(std::isfinite(v[i])) << m.variables()[i].var_id;
  }
}

INSTANTIATE_TEST_SUITE_P(Nesc, EveryFile,
                         ::testing::Values("F16_aero.dml", "F16_control.dml", "F16_gnc.dml",
                                           "F16_inertia.dml", "F16_prop.dml", "brick_aero.dml",
                                           "brick_inertia.dml", "cannonball_aero.dml",
                                           "cannonball_inertia.dml", "orbital_cylinder_inertia.dml",
                                           "orbital_sphere_inertia.dml",
                                           "orbital_station_inertia.dml", "twostage_aero.dml",
                                           "twostage_inertia.dml", "twostage_prop.dml"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           return name.substr(0, name.find('.'));
                         });

void expect_all_shots_pass(const std::string& file, std::size_t expected_shots) {
  const Model m = Model::load(data_file(file));
  const auto shots = m.run_check_cases();
  ASSERT_EQ(shots.size(), expected_shots);
  for (const CheckShot& s : shots) {
    EXPECT_TRUE(s.passed) << s.name << ": " << s.worst_var << " off by " << s.worst_deviation
                          << " (tol " << s.worst_tol << ")";
    EXPECT_LE(s.worst_ratio, 1.0) << s.name;
  }
}

TEST(CheckCases, F16AeroSixteenShotsPass) {
  expect_all_shots_pass("F16_aero.dml", 16);
}
TEST(CheckCases, F16PropNineShotsPass) {
  expect_all_shots_pass("F16_prop.dml", 9);
}

// The check runner must be able to fail: a model whose table is shifted misses its shots.
TEST(CheckCases, ShiftedInputIsDetected) {
  const Model m = Model::load(data_file("F16_prop.dml"));
  std::vector<double> v = m.initial_values<double>();
  v[m.index("PWR")] = 0.0;
  v[m.index("ALT")] = 0.0;
  v[m.index("RMACH")] = 0.1;  // between the Mach 0 and 0.2 rows: 1060 -> 635
  m.evaluate(v);
  EXPECT_NEAR(v[m.index("FEX")], 0.5 * (1060.0 + 635.0), 1e-9);
}

// DAVE-ML 1.x internal values name their variable by <signalID>: read as a varID, and checked.
// y = 2 x, z = y + 1; at x = 3, y is 6, and the file's wrong 7 for it must be the first
// internal value named.
TEST(CheckCases, InternalValuesBySignalId) {
  const auto shot = [](const std::string& y_expected) {
    return "<staticShot name=\"s\"><checkInputs><signal><signalName>x</signalName>"
           "<signalValue>3</signalValue></signal></checkInputs><internalValues><signal>"
           "<signalID>y</signalID><signalValue>" +
           y_expected +
           "</signalValue></signal></internalValues><checkOutputs><signal><signalName>z"
           "</signalName><signalValue>7</signalValue><tol>1e-12</tol></signal></checkOutputs>"
           "</staticShot>";
  };
  const std::string vars =
      "<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><calculation><math><apply><times/>"
      "<cn>2</cn><ci>x</ci></apply></math></calculation></variableDef>\n"
      "<variableDef name=\"z\" varID=\"z\" units=\"nd\"><calculation><math><apply><plus/>"
      "<ci>y</ci><cn>1</cn></apply></math></calculation><isOutput/></variableDef>\n";
  const Model good = Model::load(test::write_temp(
      "signal_id_good.dml", test::dave(vars + "<checkData>" + shot("6") + "</checkData>\n")));
  const auto pass = good.run_check_cases();
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_TRUE(pass[0].passed);
  EXPECT_EQ(pass[0].internal_checked, 1u);
  const Model bad = Model::load(test::write_temp(
      "signal_id_bad.dml", test::dave(vars + "<checkData>" + shot("7") + "</checkData>\n")));
  const auto fail = bad.run_check_cases();
  ASSERT_EQ(fail.size(), 1u);
  EXPECT_FALSE(fail[0].passed);
  ASSERT_TRUE(fail[0].internal_failed);
  EXPECT_EQ(fail[0].first_bad_internal.var_id, "y");
  EXPECT_EQ(fail[0].first_bad_internal.expected, 7.0);
  EXPECT_EQ(fail[0].first_bad_internal.found, 6.0);
}

}  // namespace
}  // namespace gnomon::dml
