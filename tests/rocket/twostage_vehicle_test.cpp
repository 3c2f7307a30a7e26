// vehicles/twostage.vehicle against the numbers its DAVE-ML files imply (CASES.md 2.6).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/rocket/twostage_vehicle_fixture.hpp"

namespace gnomon::models {
namespace {

using test::condition;
using test::evaluate;
using test::states;
namespace twostage = test::twostage;

// "mass A -> B kg" from an event note.
std::pair<double, double> mass_change(const std::string& note) {
  const auto at = note.find("mass ");
  EXPECT_NE(at, std::string::npos) << note;
  double a = 0, b = 0;
  EXPECT_EQ(std::sscanf(note.c_str() + at, "mass %lf -> %lf kg", &a, &b), 2) << note;
  return {a, b};
}

TEST(TwoStage, LiftoffLoads) {
  const ComposedVehicle v(test::bundled_config());
  const auto x0 = v.initial_vehicle_states();
  ASSERT_EQ(x0.size(), twostage::kStateCount);
  const auto e = evaluate(v, condition(x0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(e.loads.mass_kg, 314000.0);
  EXPECT_DOUBLE_EQ(e.loads.inertia_kg_m2(0, 0), 353250.0);
  EXPECT_DOUBLE_EQ(e.loads.inertia_kg_m2(1, 1), 33501637.473461);
  EXPECT_DOUBLE_EQ(e.loads.inertia_kg_m2(2, 2), 33501637.473461);
  EXPECT_DOUBLE_EQ(e.loads.propulsive_force_N.x(), 17e6);
  EXPECT_DOUBLE_EQ(e.rates[twostage::kStage1FuelUsed], 17e6 / (360.0 * 9.8066));
  EXPECT_EQ(e.rates[twostage::kStage2FuelUsed], 0.0);
  EXPECT_EQ(e.loads.aero_force_N.norm(), 0.0);  // at rest in the air
}

TEST(TwoStage, BurnTimesFollowFromTheModels) {
  const ComposedVehicle v(test::bundled_config());
  const auto events = v.vehicle_events();
  // Burnout is where fuel used reaches the capacity the inertia model computes.
  EXPECT_EQ(events[0].g(0.0, states(180000, 0, true, false, false)), 0.0);
  EXPECT_EQ(events[2].g(0.0, states(180000, 80000, false, true, true)), 0.0);
  const auto s1 = evaluate(v, condition(states(0, 0, true, false, false), 0.0, 0.0));
  const auto s2 = evaluate(v, condition(states(180000, 0, false, true, true), 0.0, 0.0));
  const auto off = evaluate(v, condition(states(180000, 0, false, false, false), 0.0, 0.0));
  EXPECT_NEAR(180000.0 / s1.rates[twostage::kStage1FuelUsed], 37.38045, 5e-6);
  EXPECT_NEAR(80000.0 / s2.rates[twostage::kStage2FuelUsed], 61.19318, 5e-6);
  EXPECT_EQ(s2.rates[twostage::kStage1FuelUsed], 0.0);
  EXPECT_EQ(off.loads.propulsive_force_N.x(), 0.0);
  EXPECT_EQ(off.rates[twostage::kStage1FuelUsed], 0.0);
  EXPECT_EQ(s2.loads.propulsive_force_N.x(), 5e6);
}

// A run's perturbation of the inertia model (a Monte Carlo sample, a sensitivity's offset)
// moves the burnout threshold and the value burnout snaps to with it; unperturbed, the events
// are the loader's, bit for bit.
TEST(TwoStage, BurnoutFollowsThePerturbedFuelCapacity) {
  const ComposedVehicle v(test::bundled_config());
  const auto refs = v.dml_models();
  std::size_t slot = refs.size();
  for (std::size_t k = 0; k < refs.size(); ++k) {
    if (refs[k].model->model_name() == "twostage_inertia") slot = k;
  }
  ASSERT_LT(slot, refs.size());
  const dml::Model& inertia = *refs[slot].model;
  auto p = std::make_shared<dml::Perturbation>(inertia);
  p->add_to_variable(inertia.index("stg1maxFuel"), -1000.0, *refs[slot].start);
  Perturbations perturbations(refs.size());
  perturbations[slot] = p;
  const auto moved = v.vehicle_events(perturbations);
  const auto loaded = v.vehicle_events();
  ASSERT_EQ(moved.size(), 3u);
  EXPECT_EQ(v.vehicle_events(Perturbations(refs.size())).at(0).values_si, loaded[0].values_si);
  auto x = states(179000.0, 0, true, false, false);
  EXPECT_EQ(moved[0].g(0.0, x), 0.0);
  EXPECT_EQ(loaded[0].g(0.0, x), -1000.0);
  EXPECT_NE(moved[0].values_si, loaded[0].values_si);
  x[twostage::kStage1FuelUsed] += 1e-9;
  (void)moved[0].apply(37.2, x, {});
  EXPECT_EQ(x[twostage::kStage1FuelUsed], 179000.0);
  // Stage 2's capacity, the coast and staging do not depend on it.
  EXPECT_EQ(moved[1].values_si, loaded[1].values_si);
  EXPECT_EQ(moved[2].values_si, loaded[2].values_si);
}

TEST(TwoStage, MassIsContinuousInFuelAndStepsOnlyAtStaging) {
  const ComposedVehicle v(test::bundled_config());
  EXPECT_DOUBLE_EQ(v.mass_properties(states(90000, 0, true, false, false)).mass_kg, 224000.0);
  const auto s1_empty = v.mass_properties(states(180000, 0, false, false, false));
  EXPECT_DOUBLE_EQ(s1_empty.mass_kg, 134000.0);
  EXPECT_NEAR(s1_empty.cm_wrt_mrc_m.x(), 7.497148, 1e-9);
  // More fuel used than the tank held must not take mass away: the fraction saturates.
  EXPECT_DOUBLE_EQ(v.mass_properties(states(180001, 0, false, false, false)).mass_kg, 134000.0);
  const auto s2_full = v.mass_properties(states(180000, 0, false, true, true));
  EXPECT_DOUBLE_EQ(s2_full.mass_kg, 99000.0);
  EXPECT_NEAR(s2_full.cm_wrt_mrc_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(s2_full.inertia_kg_m2(1, 1), 941063.762626, 1e-6);
  const auto s2_empty = v.mass_properties(states(180000, 80000, false, false, true));
  EXPECT_DOUBLE_EQ(s2_empty.mass_kg, 19000.0);
  EXPECT_NEAR(s2_empty.cm_wrt_mrc_m.x(), 0.850612, 1e-9);
}

TEST(TwoStage, EventsSwitchModesSnapToEmptyAndLogTheMass) {
  ComposedVehicle v(test::bundled_config());
  const auto events = v.vehicle_events();
  ASSERT_EQ(events.size(), 3u);
  const auto& burnout1 = events[0];
  const auto& staging = events[1];
  const auto& burnout2 = events[2];
  EXPECT_EQ(burnout1.then, staging.name);
  EXPECT_DOUBLE_EQ(burnout1.then_delay_s, 96.79);
  EXPECT_FALSE(staging.g);
  EXPECT_EQ(burnout1.direction, +1);
  EXPECT_EQ(burnout2.direction, +1);

  auto x = states(180000.0 - 1e-9, 0, true, false, false);
  EXPECT_LT(burnout1.g(37.0, x), 0.0);
  x[twostage::kStage1FuelUsed] = 180000.0 + 1e-9;
  EXPECT_GT(burnout1.g(37.4, x), 0.0);
  auto m = mass_change(burnout1.apply(37.38, x, {}));
  EXPECT_NEAR(m.first, 134000.0, 1e-6);
  EXPECT_EQ(m.second, 134000.0);
  EXPECT_EQ(x[twostage::kStage1FuelUsed], 180000.0);
  EXPECT_EQ(x[twostage::kStage1Firing], 0.0);
  EXPECT_EQ(x[twostage::kStaged], 0.0);  // stage 1 is kept through the coast

  m = mass_change(staging.apply(134.17, x, {}));
  EXPECT_EQ(m.first, 134000.0);
  EXPECT_EQ(m.second, 99000.0);
  EXPECT_EQ(x[twostage::kStaged], 1.0);
  EXPECT_EQ(x[twostage::kStage2Firing], 1.0);
  EXPECT_LT(burnout2.g(134.17, x), 0.0);

  x[twostage::kStage2FuelUsed] = 80000.0 - 1e-9;
  m = mass_change(burnout2.apply(195.36, x, {}));
  EXPECT_NEAR(m.first, 19000.0, 1e-6);
  EXPECT_EQ(m.second, 19000.0);
  EXPECT_EQ(x[twostage::kStage2Firing], 0.0);
  EXPECT_EQ(evaluate(v, condition(x, 0.0, 0.0)).loads.propulsive_force_N.x(), 0.0);
}

// Wind-axis lift and drag resolved through alpha, moment moved from the MRC to the CM.
TEST(TwoStage, AeroForcesAndMomentTransfer) {
  const ComposedVehicle v(test::bundled_config());
  const auto x = states(90000, 0, true, false, false);
  const double alpha = 4.0, V = 300.0;
  const auto e = evaluate(v, condition(x, V, alpha));
  const double qs = 0.5 * 1.225 * V * V * 7.0;
  const double a = alpha * units::deg;
  const double cl = 0.49, cd = 0.25, cm = -0.03 * alpha;
  const double fx = qs * (-cd * std::cos(a) + cl * std::sin(a));
  const double fz = qs * (-cd * std::sin(a) - cl * std::cos(a));
  EXPECT_NEAR(e.loads.aero_force_N.x(), fx, 1e-9 * qs);
  EXPECT_NEAR(e.loads.aero_force_N.y(), 0.0, 1e-9 * qs);
  EXPECT_NEAR(e.loads.aero_force_N.z(), fz, 1e-9 * qs);
  const double dxcg = v.mass_properties(x).cm_wrt_mrc_m.x();
  EXPECT_GT(dxcg, 3.0);  // half the stage-1 fuel gone: the CM is well ahead of the MRC
  EXPECT_NEAR(e.loads.aero_moment_Nm.y(), cm * qs * 3.0 + dxcg * fz, 1e-9 * qs);
  EXPECT_NEAR(e.loads.aero_moment_Nm.x(), 0.0, 1e-9 * qs);
  EXPECT_NEAR(e.loads.aero_moment_Nm.z(), 0.0, 1e-9 * qs);
}

TEST(TwoStage, ReferenceAreaOverride) {
  auto c = test::bundled_config();
  test::model_of(c, "aero").overrides.push_back({"referenceArea", 7.0685834705770345, 0});
  const auto x = states(0, 0, true, false, false);
  const double q = 0.5 * 1.225 * 300.0 * 300.0;
  // At zero alpha the drag coefficient alone acts (C_D = 0.21 in twostage_aero.dml's CD_table):
  // the force scales with the area.
  const double wide = evaluate(ComposedVehicle(c), condition(x, 300.0, 0.0)).loads.aero_force_N.x();
  const double bundled = evaluate(ComposedVehicle(test::bundled_config()), condition(x, 300.0, 0.0))
                             .loads.aero_force_N.x();
  EXPECT_DOUBLE_EQ(bundled, -0.21 * q * 7.0);
  EXPECT_DOUBLE_EQ(wide, -0.21 * q * 7.0685834705770345);
}

// The CM's place relative to the body point that was the CM at lift-off (+ forward): the
// distance between the file's CG stations (CASES.md 2.6), continuous while a stage burns,
// stepping 4.623662 m forward at staging only.
TEST(TwoStage, CmShiftFollowsTheStations) {
  const ComposedVehicle v(test::bundled_config());
  ASSERT_TRUE(v.cm_moves_in_body());
  const double liftoff = 16.91879;
  const VehicleRunState run = v.make_run_state();
  auto shift = [&](auto x) { return v.cm_shift_body_m(std::span<const double>(x), run); };
  EXPECT_EQ(shift(v.initial_vehicle_states()).norm(), 0.0);
  EXPECT_NEAR(shift(states(90000, 0, true, false, false)).x(), (liftoff - 9.421642) / 2, 1e-9);
  EXPECT_NEAR(shift(states(180000, 0, false, false, false)).x(), liftoff - 9.421642, 1e-9);
  EXPECT_NEAR(shift(states(180000, 0, false, true, true)).x(), liftoff - 4.79798, 1e-9);
  EXPECT_NEAR(shift(states(180000, 80000, false, false, true)).x(), liftoff - 3.947368, 1e-9);
  const auto s = shift(states(180000, 40000, false, true, true));
  EXPECT_EQ(s.y(), 0.0);
  EXPECT_EQ(s.z(), 0.0);

  // The AD overload: same value, and d(shift)/d(fuel used) is the CG travel per kilogram.
  std::array<AD, twostage::kStateCount> xa;
  const auto x = states(180000, 40000, false, true, true);
  for (std::size_t i = 0; i < x.size(); ++i) xa[i] = ad_constant(x[i], 2);
  xa[twostage::kStage2FuelUsed] = AD(x[1], 2, 1);
  const Vec3<AD> sa = v.cm_shift_body_m(std::span<const AD>(xa), run);
  EXPECT_DOUBLE_EQ(sa.x().value(), s.x());
  EXPECT_NEAR(sa.x().derivatives()[1], (4.79798 - 3.947368) / 80000.0, 1e-15);
  EXPECT_EQ(sa.x().derivatives()[0], 0.0);
}

// The AD overload gives the same values and the derivatives of a finite difference.
TEST(TwoStage, AdMatchesDoubleAndFiniteDifferences) {
  const ComposedVehicle v(test::bundled_config());
  const auto x = states(90000, 0, true, false, false);
  const double V = 300.0, alpha = 3.0;
  const auto fd = condition(x, V, alpha);
  const auto e = evaluate(v, fd);

  // Two directions: fuel used by stage 1, and alpha.
  std::array<AD, twostage::kStateCount> xa;
  for (std::size_t i = 0; i < x.size(); ++i) xa[i] = ad_constant(x[i], 2);
  xa[twostage::kStage1FuelUsed] = AD(x[0], 2, 0);
  const VehicleRunState run = v.make_run_state();
  FlightCondition<AD> fa;
  fa.run = &run;
  fa.vehicle_states = xa;
  fa.position = Geodetic<AD>{ad_constant(0, 2), ad_constant(0, 2), ad_constant(0, 2)};
  for (int i = 0; i < 3; ++i) {
    fa.euler_rad[i] = ad_constant(fd.euler_rad[i], 2);
    fa.omega_body_wrt_eci_rad_s[i] = ad_constant(0, 2);
    fa.air.velocity_body_m_s[i] = ad_constant(fd.air.velocity_body_m_s[i], 2);
  }
  fa.air.alpha_rad = AD(fd.air.alpha_rad, 2, 1);
  fa.air.velocity_body_m_s[0] = V * cos(fa.air.alpha_rad);
  fa.air.velocity_body_m_s[2] = V * sin(fa.air.alpha_rad);
  fa.air.beta_rad = ad_constant(0, 2);
  fa.air.true_airspeed_m_s = ad_constant(V, 2);
  fa.air.dynamic_pressure_Pa = ad_constant(fd.air.dynamic_pressure_Pa, 2);
  std::array<AD, twostage::kStateCount> ra;
  VehicleLoads<AD> la;
  la.vehicle_state_rates = ra;
  v.loads(fa, la);

  EXPECT_DOUBLE_EQ(la.mass_kg.value(), e.loads.mass_kg);
  EXPECT_DOUBLE_EQ(la.mass_kg.derivatives()[0], -1.0);
  EXPECT_NEAR(la.inertia_kg_m2(1, 1).derivatives()[0],
              -(33501637.473461 - 10886636.572139) / 180000.0, 1e-6);
  EXPECT_DOUBLE_EQ(ra[0].value(), e.rates[0]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(la.aero_force_N[i].value(), e.loads.aero_force_N[i]);
    EXPECT_DOUBLE_EQ(la.aero_moment_Nm[i].value(), e.loads.aero_moment_Nm[i]);
  }
  // Central differences inside one table cell (2..4 deg) and away from the fuel end points.
  const double h_fuel = 10.0, h_alpha = 1e-4;
  auto xp = x, xm = x;
  xp[0] += h_fuel;
  xm[0] -= h_fuel;
  const double dmy_dfuel = (evaluate(v, condition(xp, V, alpha)).loads.aero_moment_Nm.y() -
                            evaluate(v, condition(xm, V, alpha)).loads.aero_moment_Nm.y()) /
                           (2 * h_fuel);
  EXPECT_NEAR(la.aero_moment_Nm.y().derivatives()[0], dmy_dfuel, 1e-6 * std::abs(dmy_dfuel));
  const double dfz_dalpha = (evaluate(v, condition(x, V, alpha + h_alpha)).loads.aero_force_N.z() -
                             evaluate(v, condition(x, V, alpha - h_alpha)).loads.aero_force_N.z()) /
                            (2 * h_alpha * units::deg);
  EXPECT_NEAR(la.aero_force_N.z().derivatives()[1], dfz_dalpha, 1e-6 * std::abs(dfz_dalpha));
}

TEST(TwoStage, BadModelInputIsOneLineNamingTheFile) {
  auto c = test::bundled_config();
  test::model_of(c, "prop").path = test::model_of(c, "aero").path;  // no thrust, no stage flags
  try {
    ComposedVehicle v(c);
    FAIL() << "accepted an aero model as the prop model";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("twostage_aero.dml"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  c = test::bundled_config();
  test::model_of(c, "inertia").overrides.push_back({"totalMass", 1.0, 3});  // computed
  EXPECT_THROW(ComposedVehicle{c}, VehicleFileError);
  c = test::bundled_config();
  test::model_of(c, "aero").path += ".missing";
  EXPECT_THROW(ComposedVehicle{c}, VehicleFileError);
}

}  // namespace
}  // namespace gnomon::models
