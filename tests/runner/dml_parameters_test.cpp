// DAVE-ML parameters of a vehicle (scenario/dml_parameters.hpp): names resolve to the right
// target, an offset reaches the loads exactly as the drag equation says, and a scenario built
// with a setting carries its perturbation while the nominal one carries none.
#include "scenario/dml_parameters.hpp"

#include <gtest/gtest.h>

#include "core/units.hpp"
#include "models/vehicles/dml_body.hpp"
#include "models/vehicles/f16.hpp"
#include "scenario/case_file.hpp"
#include "scenario/scenario_builder.hpp"

namespace gnomon::runner {
namespace {

std::shared_ptr<const models::Vehicle> vehicle_of(const std::string& id) {
  return build_scenario(parse_case(id)).vehicle;
}

TEST(DmlParameters, NamesResolveToVariablesTablePointsAndUncertainties) {
  const auto f16 = vehicle_of("atmos_11");
  const DmlTarget by_name = find_dml_parameter(*f16, "F16_aero:CXq");
  const DmlTarget by_id = find_dml_parameter(*f16, "F16_aero:cxq");
  EXPECT_EQ(by_name.kind, DmlTarget::Kind::variable);
  EXPECT_EQ(by_name.index, by_id.index);
  EXPECT_EQ(by_name.slot, models::f16::kAeroModel);
  EXPECT_EQ(find_dml_parameter(*f16, "F16_prop:thrustBodyForce_X").slot, models::f16::kPropModel);
  EXPECT_THROW(find_dml_parameter(*f16, "F16_inertia:mass"), std::invalid_argument);
  EXPECT_THROW(find_dml_parameter(*f16, "F16_aero:nothing"), std::invalid_argument);

  const auto ball = vehicle_of(data_dir() + "/cases/examples/cannonball_uncertain.case");
  const DmlTarget point = find_dml_parameter(*ball, "cannonball_uncertain_aero:CD_points[2]");
  ASSERT_EQ(point.kind, DmlTarget::Kind::uncertain);  // the table has an <uncertainty>
  EXPECT_EQ(point.uncertain->point, std::vector<std::size_t>{2});
  EXPECT_THROW(find_dml_parameter(*ball, "cannonball_uncertain_aero:CD_points[2;0]"),
               std::invalid_argument);
  EXPECT_EQ(find_dml_parameter(*ball, "cannonball_uncertain_aero:CD_table").kind,
            DmlTarget::Kind::variable);
}

TEST(DmlParameters, AnOffsetOfTheDragCoefficientChangesTheDragByQSDelta) {
  const auto ball = vehicle_of("atmos_06");  // NASA's cannonball, C_D = 0.1
  const double delta = 0.03;
  const models::Perturbations p =
      make_perturbations(*ball, {DmlSetting{"cannonball_aero:CD", delta}});
  ASSERT_EQ(p.size(), 1u);
  ASSERT_TRUE(p[0]);
  const double q_Pa = 5000.0, area_m2 = 0.1963495 * units::ft * units::ft;
  const auto drag_N = [&](const models::Perturbations& perturbations) {
    const models::VehicleRunState run = ball->make_run_state({}, perturbations);
    models::FlightCondition<double> fc;
    fc.run = &run;
    fc.air.true_airspeed_m_s = 100.0;
    fc.air.velocity_body_m_s = Vec3<double>(100.0, 0.0, 0.0);
    fc.air.dynamic_pressure_Pa = q_Pa;
    models::VehicleLoads<double> out;
    ball->loads(fc, out);
    return -out.aero_force_N.x();
  };
  EXPECT_NEAR(drag_N({}), q_Pa * area_m2 * 0.1, 1e-9);
  EXPECT_NEAR(drag_N(p), q_Pa * area_m2 * (0.1 + delta), 1e-9);
}

TEST(DmlParameters, OnlyAScenarioWithSettingsCarriesPerturbations) {
  EXPECT_TRUE(build_scenario(parse_case("atmos_06")).dml_perturbations.empty());
  const auto sc = build_scenario(parse_case("atmos_11", {{"F16_prop:thrustBodyForce_X", "10"}}));
  ASSERT_EQ(sc.dml_perturbations.size(), 2u);
  EXPECT_FALSE(sc.dml_perturbations[models::f16::kAeroModel]);
  EXPECT_TRUE(sc.dml_perturbations[models::f16::kPropModel]);
  EXPECT_THROW(build_scenario(parse_case("atmos_11", {{"F16_aero:cx", "x"}})), CaseError);
  EXPECT_THROW(build_scenario(parse_case("atmos_11", {{"F16_foo:cx", "1"}})), CaseError);
}

}  // namespace
}  // namespace gnomon::runner
