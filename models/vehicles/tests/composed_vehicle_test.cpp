// ComposedVehicle on a vehicle built in code: a first-order lag control law (DAVE-ML
// isState/isStateDeriv) whose state joins the integrated state, fed from a vehicle parameter,
// switched by another, with a time event. Expected values are the lag's closed form
// x' = (u - x) / 2 and thrust = 1000 x, written into the DAVE-ML file below.
#include "models/vehicles/composed_vehicle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <functional>
#include <string>

// The counting operator new is malloc-based, so its delete's free() is the matching call; GCC 12
// cannot see that once it inlines the vector allocations of the spec built below.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
#include "tests/support/count_allocations.hpp"
#include "tests/support/temp_dir.hpp"

namespace gnomon::models {
namespace {

using testing_support::TempDir;

// Each test writes its models into a directory of its own: ctest runs the tests of this file as
// parallel processes, and one shared file was read half-written by another test.
std::string write_lag_model(const TempDir& dir) {
  return dir.write("lag.dml", R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="lag"/>
  <variableDef name="command" varID="u" units="nd"><isInput/></variableDef>
  <variableDef name="lagState" varID="x" units="nd"><isInput/><isState/></variableDef>
  <variableDef name="lagRate" varID="xdot" units="nd">
    <calculation><math><apply><divide/><apply><minus/><ci>u</ci><ci>x</ci></apply><cn>2</cn>
    </apply></math></calculation>
    <isOutput/><isStateDeriv/>
  </variableDef>
  <variableDef name="thrust" varID="thrust" units="N">
    <calculation><math><apply><times/><cn>1000</cn><ci>x</ci></apply></math></calculation>
    <isOutput/>
  </variableDef>
</DAVEfunc>
)");
}

ComposedVehicleSpec lag_vehicle(const TempDir& dir) {
  ComposedVehicleSpec s;
  s.file = "lag.vehicle";
  s.name = "lag";
  SpecModel law;
  law.name = "law";
  law.path = write_lag_model(dir);
  law.line = 3;
  law.inputs = {{"command", "parameter.command", 4}, {"lagState", "state.lag", 5}};
  law.active_while = {"", "parameter.engine", 6};
  SpecModel inertia;
  inertia.name = "inertia";
  inertia.path = std::string(GNOMON_MODEL_DATA_DIR) + "/cannonball_inertia.dml";
  inertia.line = 8;
  s.models = {law, inertia};
  s.outputs = {{"thrustBodyForce_X", "law.thrust", 10}};
  SpecParameter command;
  command.name = "command";
  command.initial = 0.5;
  SpecParameter engine;
  engine.name = "engine";
  engine.initial = 1.0;
  engine.allowed = {0.0, 1.0};
  s.parameters = {command, engine};
  SpecState lag;
  lag.name = "lag";
  lag.line = 11;
  lag.rate = {"", "law.lagRate", 12};
  s.states = {lag};
  SpecEvent step;
  step.name = "step";
  step.when = {"time >= 3", "", 14};
  step.sets = {{"parameter.command", "1", 15}};
  s.events = {step};
  s.columns = {{"thrust_N", "thrustBodyForce_X", 17}, {"lag", "state.lag", 18}};
  return s;
}

template <class T>
FlightCondition<T> still(std::span<const T> x, const VehicleRunState& run, const T& zero) {
  FlightCondition<T> fc;
  fc.run = &run;
  fc.vehicle_states = x;
  fc.position = Geodetic<T>{zero, zero, zero};
  for (int i = 0; i < 3; ++i) {
    fc.velocity_ned_m_s[i] = zero;
    fc.euler_rad[i] = zero;
    fc.omega_body_wrt_eci_rad_s[i] = zero;
    fc.omega_body_wrt_ned_rad_s[i] = zero;
    fc.air.velocity_body_m_s[i] = zero;
  }
  return fc;
}

TEST(ComposedVehicle, ControlLawStateJoinsTheIntegratedState) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  ASSERT_EQ(v.num_vehicle_states(), 1u);
  EXPECT_EQ(v.vehicle_state_names(), std::vector<std::string>{"lag"});
  const VehicleRunState run = v.make_run_state();
  const std::array<double, 1> x = {0.2};
  std::array<double, 1> rates{};
  VehicleLoads<double> out;
  out.vehicle_state_rates = rates;
  v.loads(still<double>(x, run, 0.0), out);
  EXPECT_DOUBLE_EQ(rates[0], (0.5 - 0.2) / 2.0);
  EXPECT_DOUBLE_EQ(out.propulsive_force_N.x(), 1000.0 * 0.2);
  EXPECT_DOUBLE_EQ(out.mass_kg, 14.59390293720636);  // 1 slug (cannonball_inertia.dml)
}

// One AD pass of loads() at the lag state x, differentiated by it (one direction).
struct AdPass {
  explicit AdPass(double x0) : x{AD(x0, 1, 0)} {
    out.vehicle_state_rates = rates;
    v.loads(fc, out);
  }
  const TempDir dir{"gnomon_composed"};
  const ComposedVehicle v{lag_vehicle(dir)};
  const VehicleRunState run = v.make_run_state();
  const std::array<AD, 1> x;
  const FlightCondition<AD> fc = still<AD>(x, run, ad_constant(0.0, 1));
  std::array<AD, 1> rates;
  VehicleLoads<AD> out;
};

TEST(ComposedVehicle, TheAdJacobianSeesTheControlLawState) {
  const AdPass pass(0.2);
  EXPECT_DOUBLE_EQ(pass.rates[0].value(), 0.15);
  EXPECT_DOUBLE_EQ(pass.rates[0].derivatives()[0], -0.5);  // d/dx of (u - x) / 2
  EXPECT_DOUBLE_EQ(pass.out.propulsive_force_N.x().derivatives()[0], 1000.0);
  EXPECT_DOUBLE_EQ(pass.out.mass_kg.derivatives()[0], 0.0);
}

TEST(ComposedVehicle, ParametersSwitchAndCommandTheLaw) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  ASSERT_EQ(v.parameter_names(), (std::vector<std::string>{"command", "engine"}));
  EXPECT_THROW(v.check_parameter(1, 0.5), std::invalid_argument);  // a switch: 0 or 1
  VehicleRunState run = v.make_run_state();
  run.parameters[0] = 1.0;
  const std::array<double, 1> x = {0.2};
  std::array<double, 1> rates{};
  VehicleLoads<double> out;
  out.vehicle_state_rates = rates;
  v.loads(still<double>(x, run, 0.0), out);
  EXPECT_DOUBLE_EQ(rates[0], 0.4);
  run.parameters[1] = 0.0;  // engine off: the law is not evaluated, its outputs read 0
  v.loads(still<double>(x, run, 0.0), out);
  EXPECT_EQ(rates[0], 0.0);
  EXPECT_EQ(out.propulsive_force_N.x(), 0.0);
}

TEST(ComposedVehicle, TimeEventSetsAParameter) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  const auto events = v.vehicle_events();
  ASSERT_EQ(events.size(), 1u);
  std::array<double, 1> x = {0.2};
  EXPECT_DOUBLE_EQ(events[0].g(2.0, x), -1.0);
  EXPECT_DOUBLE_EQ(events[0].g(3.5, x), 0.5);
  EXPECT_EQ(events[0].direction, +1);
  std::vector<double> p = v.initial_parameters();
  events[0].apply(3.0, x, p);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 1.0);
}

TEST(ComposedVehicle, ExtraColumnsReadQuantitiesAndStates) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  EXPECT_EQ(v.extra_column_names(), (std::vector<std::string>{"thrust_N", "lag"}));
  const VehicleRunState run = v.make_run_state();
  const std::array<double, 1> x = {0.25};
  std::array<double, 2> cols{};
  v.extra_columns(still<double>(x, run, 0.0), cols);
  EXPECT_DOUBLE_EQ(cols[0], 250.0);
  EXPECT_EQ(cols[1], 0.25);
}

// The columns as an AD pass of loads() left them: the double columns' values, and the
// derivatives the pass carried (thrust = 1000 x through the law, the state itself).
TEST(ComposedVehicle, ExtraColumnsOfAnAdPassCarryItsDerivatives) {
  const AdPass pass(0.25);
  std::array<AD, 2> cols;
  pass.v.extra_columns_of_pass(pass.fc, cols);
  EXPECT_DOUBLE_EQ(cols[0].value(), 250.0);
  EXPECT_DOUBLE_EQ(cols[0].derivatives()[0], 1000.0);
  EXPECT_EQ(cols[1].value(), 0.25);
  EXPECT_EQ(cols[1].derivatives()[0], 1.0);
}

TEST(ComposedVehicle, DoubleLoadsAllocateNothing) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  const VehicleRunState run = v.make_run_state();
  const std::array<double, 1> x = {0.2};
  std::array<double, 1> rates{};
  VehicleLoads<double> out;
  out.vehicle_state_rates = rates;
  const auto fc = still<double>(x, run, 0.0);
  v.loads(fc, out);
  const long before = gnomon::test::allocations();
  for (int i = 0; i < 10; ++i) v.loads(fc, out);
  EXPECT_EQ(gnomon::test::allocations() - before, 0);
  // The counter counts: loading a vehicle allocates.
  const long at_load = gnomon::test::allocations();
  const ComposedVehicle again(lag_vehicle(dir));
  EXPECT_GT(gnomon::test::allocations() - at_load, 0);
}

TEST(ComposedVehicle, AStateInputNotFedFromAStateIsRefused) {
  const TempDir dir("gnomon_composed");
  auto s = lag_vehicle(dir);
  s.models[0].inputs[1].source = "parameter.command";
  try {
    const ComposedVehicle v(s);
    FAIL() << "an <isState/> input fed from a parameter was accepted";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "lag.vehicle:5: law.lagState is a DAVE-ML <isState/>: feed it from state.NAME");
  }
  s = lag_vehicle(dir);
  s.models[0].inputs.pop_back();  // nothing feeds it
  EXPECT_THROW(ComposedVehicle{s}, VehicleFileError);
}

// Dimensional loads a model gives directly, the moment about the MRC moved to the CM: with the
// CM 1 ft ahead of the MRC, an upward 1000 N at the MRC pitches the nose down by 304.8 N m.
TEST(ComposedVehicle, DimensionalAeroLoadsMoveFromTheMrcToTheCm) {
  const TempDir dir("gnomon_composed");
  const std::string path = dir.write("loads.dml", R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="loads"/>
  <variableDef name="aeroBodyForce_Z" varID="fz" units="N" initialValue="-1000"><isOutput/>
  </variableDef>
  <variableDef name="aeroBodyMoment_Pitch" varID="my" units="Nm" initialValue="50"><isOutput/>
  </variableDef>
</DAVEfunc>
)");
  ComposedVehicleSpec s;
  s.file = "loads.vehicle";
  s.name = "loads";
  SpecModel aero;
  aero.name = "aero";
  aero.path = path;
  SpecModel inertia;
  inertia.name = "inertia";
  inertia.path = std::string(GNOMON_MODEL_DATA_DIR) + "/cannonball_inertia.dml";
  inertia.overrides = {{"DXCG", 1.0, 0}};  // ft
  s.models = {aero, inertia};
  const ComposedVehicle v(s);
  const VehicleRunState run = v.make_run_state();
  VehicleLoads<double> out;
  v.loads(still<double>({}, run, 0.0), out);
  EXPECT_DOUBLE_EQ(out.aero_force_N.z(), -1000.0);
  EXPECT_DOUBLE_EQ(out.aero_force_N.x(), 0.0);
  EXPECT_DOUBLE_EQ(out.aero_moment_Nm.y(), 50.0 - 0.3048 * 1000.0);
  EXPECT_DOUBLE_EQ(out.aero_moment_Nm.x(), 0.0);
  EXPECT_DOUBLE_EQ(out.aero_moment_Nm.z(), 0.0);
}

TEST(ComposedVehicle, AContinuousStateNeedsARate) {
  const TempDir dir("gnomon_composed");
  auto s = lag_vehicle(dir);
  s.states[0].rate = {};
  try {
    const ComposedVehicle v(s);
    FAIL() << "a continuous state without a rate was accepted";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(std::string(e.what()), "lag.vehicle:11: continuous state lag needs a rate");
  }
}

}  // namespace
}  // namespace gnomon::models

namespace gnomon::models {
namespace {

// A column named in a unit of its source's dimension is in that unit; otherwise SI.
TEST(ComposedVehicle, ColumnsAreInTheUnitTheirNameEndsIn) {
  const TempDir dir("gnomon_composed");
  auto s = lag_vehicle(dir);
  SpecParameter angle;
  angle.name = "angle";
  angle.unit = "rad";
  angle.initial = 0.5;
  s.parameters.push_back(angle);
  s.columns = {{"angle_deg", "parameter.angle", 20},
               {"angle_ft", "parameter.angle", 21},  // ft is a length: SI
               {"thrust_lbf", "thrustBodyForce_X", 22}};
  const ComposedVehicle v(s);
  const VehicleRunState run = v.make_run_state();
  const std::array<double, 1> x = {0.25};
  std::array<double, 3> cols{};
  v.extra_columns(still<double>(x, run, 0.0), cols);
  EXPECT_DOUBLE_EQ(cols[0], 0.5 * 180.0 / 3.14159265358979323846);
  EXPECT_EQ(cols[1], 0.5);
  EXPECT_DOUBLE_EQ(cols[2], 250.0 / 4.4482216152605);  // N to lbf
}

// The AD right-hand side carries a parameter's tangent when the run gives it one.
TEST(ComposedVehicle, ParameterTangentsReachTheAdLoads) {
  const TempDir dir("gnomon_composed");
  const ComposedVehicle v(lag_vehicle(dir));
  VehicleRunState run = v.make_run_state();
  ParameterTangents tangents;
  tangents.width = 2;
  tangents.d = {0.0, 1.0, 0.0, 0.0};  // command: direction 1; engine: none
  run.parameter_tangents = &tangents;
  const std::array<AD, 1> x = {AD(0.2, 2, 0)};
  std::array<AD, 1> rates;
  VehicleLoads<AD> out;
  out.vehicle_state_rates = rates;
  v.loads(still<AD>(x, run, ad_constant(0.0, 2)), out);
  EXPECT_DOUBLE_EQ(rates[0].derivatives()[0], -0.5);  // d/dx of (u - x) / 2
  EXPECT_DOUBLE_EQ(rates[0].derivatives()[1], 0.5);   // d/du
}

// [trim]: a level trim needs two controls; during and result name parameters of the right kind.
TEST(ComposedVehicle, LevelTrimDeclarationIsChecked) {
  const TempDir dir("gnomon_composed");
  const auto with_trim = [&](const std::function<void(ComposedVehicleSpec&)>& edit) {
    auto s = lag_vehicle(dir);
    s.parameters[0].has_min = s.parameters[0].has_max = true;
    s.parameters[0].min = -1.0;
    s.parameters[0].max = 1.0;
    SpecParameter gain = s.parameters[0];
    gain.name = "gain";
    SpecParameter speed;
    speed.name = "speed";
    speed.unit = "kt";
    s.parameters.push_back(gain);
    s.parameters.push_back(speed);
    s.trim.equations = {"", "level", 30};
    s.trim.controls = {{"", "command", 31}, {"", "gain", 32}};
    edit(s);
    return s;
  };
  const auto error = [&](const std::function<void(ComposedVehicleSpec&)>& edit) {
    try {
      const ComposedVehicle v(with_trim(edit));
    } catch (const VehicleFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const ComposedVehicle ok(with_trim([](ComposedVehicleSpec& s) {
    s.trim.during = {{"engine", "0", 33}};
    s.trim.results = {{"speed", "equivalentAirspeed", 34}};
  }));
  const TrimDeclaration d = ok.trim_declaration();
  EXPECT_TRUE(d.level);
  ASSERT_EQ(d.during.size(), 1u);
  EXPECT_EQ(d.during[0].slot, 1u);
  ASSERT_EQ(d.results.size(), 1u);
  EXPECT_EQ(d.results[0].slot, 3u);
  EXPECT_EQ(d.results[0].signal, "equivalentAirspeed");

  EXPECT_EQ(error([](ComposedVehicleSpec& s) { s.trim.controls.pop_back(); }),
            "lag.vehicle:30: equations = level needs exactly two controls (it solves u', w' and "
            "q' with the pitch and them), not 1");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.results = {{"speed", "angleOfAttack", 34}};
            }),
            "lag.vehicle:34: unit mismatch: result speed is speed but angleOfAttack is angle");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.results = {{"speed", "airspeed", 34}};
            }),
            "lag.vehicle:34: result speed: \"airspeed\" is not a flight-condition signal "
            "(docs/vehicle-file.md)");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.during = {{"engine", "0.5", 33}};
            }),
            "lag.vehicle:33: during: engine = 0.5 (SI) is not one of 0, 1");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.during = {{"command", "0", 33}};
            }),
            "lag.vehicle:33: during command: it is a control of the trim");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.during = {{"nothing", "0", 33}};
            }),
            "lag.vehicle:33: nothing: no [parameter nothing]");
  EXPECT_EQ(error([](ComposedVehicleSpec& s) {
              s.trim.equations = {};
              s.trim.during = {{"engine", "0", 33}};
            }),
            "lag.vehicle:33: during and result are for equations = level");
  // A value the case gives is kept: the trim does not replace it.
  const ComposedVehicle kept(with_trim([](ComposedVehicleSpec& s) {
    s.trim.results = {{"speed", "equivalentAirspeed", 34}};
    s.parameters[3].set_by_case = true;
  }));
  EXPECT_TRUE(kept.trim_declaration().results.empty());
}

// [linear_input]: the increment reaches the model input it adds to, times its gain, in the AD
// right-hand side a linearisation differentiates; a bad target is refused with its line.
TEST(ComposedVehicle, LinearInputsAddToTheirModelInput) {
  const TempDir dir("gnomon_composed");
  auto s = lag_vehicle(dir);
  s.linear_inputs = {{"push", "law.command", "nd", 4.0, "a push on the command", 40}};
  const ComposedVehicle v(s);
  ASSERT_EQ(v.linear_inputs().size(), 1u);
  EXPECT_EQ(v.linear_inputs()[0].name, "push");
  const VehicleRunState run = v.make_run_state();
  const std::array<AD, 1> x = {AD(0.2, 2, 0)};
  const std::array<AD, 1> du = {AD(0.0, 2, 1)};
  std::array<AD, 1> rates;
  VehicleLoads<AD> out;
  out.vehicle_state_rates = rates;
  auto fc = still<AD>(x, run, ad_constant(0.0, 2));
  fc.input_increments = du;
  v.loads(fc, out);
  EXPECT_DOUBLE_EQ(rates[0].value(), (0.5 - 0.2) / 2.0);   // zero increment, no change
  EXPECT_DOUBLE_EQ(rates[0].derivatives()[1], 4.0 / 2.0);  // d/du of (0.5 + 4 du - x) / 2

  const auto error = [&](const SpecLinearInput& in) {
    auto t = lag_vehicle(dir);
    t.linear_inputs = {in};
    try {
      const ComposedVehicle w(t);
    } catch (const VehicleFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({"p", "law.command", "m", 1.0, "", 40}),
            "lag.vehicle:40: unit mismatch: law.command (nd) is dimensionless but linear input p "
            "is length");
  EXPECT_EQ(error({"p", "law.lagRate", "nd", 1.0, "", 40}),
            "lag.vehicle:40: law.lagRate is computed by its model, not an input");
  EXPECT_EQ(error({"p", "parameter.command", "nd", 1.0, "", 40}),
            "lag.vehicle:40: adds_to names MODEL.VARIABLE, an input of a model, not "
            "parameter.command");
}

}  // namespace
}  // namespace gnomon::models
