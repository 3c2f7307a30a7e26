// DAVE-ML parameters of a vehicle (scenario/dml_parameters.hpp): names resolve to the right
// target, an offset reaches the loads exactly as the drag equation says, and a scenario built
// with a setting carries its perturbation while the nominal one carries none.
#include "scenario/dml_parameters.hpp"

#include <gtest/gtest.h>

#include "core/units.hpp"
#include "models/vehicles/composed_vehicle.hpp"
#include "scenario/case_file.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace gnomon::runner {
namespace {

std::shared_ptr<const models::Vehicle> vehicle_of(const std::string& id) {
  return build_scenario(parse_case(id)).vehicle;
}

// The slot of the vehicle's DAVE-ML model whose file stem is `stem` ("F16_aero").
std::size_t slot_of(const models::Vehicle& vehicle, const std::string& stem) {
  const auto models = vehicle.dml_models();
  for (std::size_t i = 0; i < models.size(); ++i)
    if (models[i].model->model_name() == stem) return i;
  throw std::runtime_error("no model " + stem);
}

TEST(DmlParameters, NamesResolveToVariablesTablePointsAndUncertainties) {
  const auto f16 = vehicle_of("atmos_11");
  const DmlTarget by_name = find_dml_parameter(*f16, "F16_aero:CXq");
  const DmlTarget by_id = find_dml_parameter(*f16, "F16_aero:cxq");
  EXPECT_EQ(by_name.kind, DmlTarget::Kind::variable);
  EXPECT_EQ(by_name.index, by_id.index);
  EXPECT_EQ(by_name.slot, slot_of(*f16, "F16_aero"));
  EXPECT_EQ(find_dml_parameter(*f16, "F16_prop:thrustBodyForce_X").slot, slot_of(*f16, "F16_prop"));
  EXPECT_EQ(find_dml_parameter(*f16, "F16_inertia:XMASS").slot, slot_of(*f16, "F16_inertia"));
  EXPECT_THROW(find_dml_parameter(*f16, "F16_control:anything"), std::invalid_argument);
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
  ASSERT_EQ(p.size(), 2u);  // aero, inertia
  ASSERT_TRUE(p[0]);
  EXPECT_FALSE(p[1]);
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
  ASSERT_EQ(sc.dml_perturbations.size(), sc.vehicle->dml_models().size());
  EXPECT_FALSE(sc.dml_perturbations[slot_of(*sc.vehicle, "F16_aero")]);
  EXPECT_TRUE(sc.dml_perturbations[slot_of(*sc.vehicle, "F16_prop")]);
  EXPECT_THROW(build_scenario(parse_case("atmos_11", {{"F16_aero:cx", "x"}})), CaseError);
  EXPECT_THROW(build_scenario(parse_case("atmos_11", {{"F16_foo:cx", "1"}})), CaseError);
}

}  // namespace
}  // namespace gnomon::runner

namespace gnomon::runner {
namespace {

std::vector<double> final_row(const simulator::Scenario& sc) {
  std::vector<double> last;
  simulator::run(sc, [&](std::span<const double> row) { last.assign(row.begin(), row.end()); });
  return last;
}

// An offset of an inertia model's constant is the same run, to the bit, as the case's own value
// for it: the F-16's CG (inertia_override = vrsPositionOfCM 26) and the cannonball's mass. The
// masses are computed once per run, in the run's scratch.
TEST(DmlParameters, InertiaOffsetsEqualTheCasesOwnValues) {
  const std::vector<Override> shorter = {{"case.end_time_s", "2"}};
  auto with = [&](std::vector<Override> more) {
    more.insert(more.begin(), shorter.begin(), shorter.end());
    return build_scenario(parse_case("atmos_13p1", more));
  };
  const auto cg26 = with({{"vehicle.inertia_override", "vrsPositionOfCM 26"}});
  const auto offset = with({{"F16_inertia:vrsPositionOfCM", "1"}});
  const auto nominal = with({});
  EXPECT_EQ(final_row(cg26), final_row(offset));
  EXPECT_NE(final_row(nominal), final_row(offset));
  EXPECT_EQ(cg26.trim->pitch_rad, offset.trim->pitch_rad);  // trimmed with the perturbed CG

  const auto ball = [&](std::vector<Override> more) {
    more.insert(more.begin(), {"case.end_time_s", "5"});
    return final_row(build_scenario(parse_case("atmos_06", more)));
  };
  EXPECT_EQ(ball({{"vehicle.inertia_override", "XMASS 1.5"}}),
            ball({{"cannonball_inertia:XMASS", "0.5"}}));  // the file's 1 slug + 0.5
  EXPECT_NE(ball({}), ball({{"cannonball_inertia:XMASS", "0.5"}}));
}

}  // namespace
}  // namespace gnomon::runner
