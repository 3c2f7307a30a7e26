// Forward sensitivities: against finite differences of whole runs (case 1 here; cases 9, 13.1
// and 17 in fd_slow_test.cpp), through events with closed-form answers, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "models/eom/rigid_body.hpp"
#include "montecarlo/dispersion.hpp"
#include "scenario/scenario_builder.hpp"
#include "sensitivity/tests/fd_check.hpp"
#include "solvers/integrator.hpp"

namespace gnomon::sensitivity {
namespace {

TEST(SensitivityFd, Case01InitialConditions) {
  testing::expect_matches_finite_differences(
      {"atmos_01", {{"initial.altitude_ft", 300.0}, {"initial.velocity_ned_ft_s[1]", 1.0}}, {}});
}

std::map<std::string, std::vector<double>> event_time_derivatives(
    const std::string& id, const std::vector<std::string>& params,
    const std::vector<runner::Override>& base = {}) {
  const Problem p = make_problem(runner::resolve_case_path(id), base, params);
  const SensitivitySummary s = run(p, [](std::span<const double>, std::span<const double>) {});
  std::map<std::string, std::vector<double>> out;
  for (const auto& [name, d] : s.event_time_derivatives) out[name] = d;
  return out;
}

// Dropped from rest through 1000 ft: in uniform gravity the fall time is sqrt(2 d / g), so
// d(tau)/d(h0) = 1 / (g tau) = 1 / v at the stop. Case 1's gravity changes by 1e-4 over the drop
// and the Earth turns underneath, so the closed form holds to 1e-3. The stop times of runs
// 20 and 40 ft higher and lower (root-located, so free of the output grid; Richardson's
// extrapolation) give it to 1e-6. The stop
// row's altitude is the threshold whatever h0 is: its derivative is zero, to the 1e-8 of the
// difference quotient along the trajectory in dtau/dp's denominator.
TEST(SensitivityEvents, StopTimeOfADropMatchesTheClosedForm) {
  const std::string path = runner::resolve_case_path("atmos_01");
  const auto tight = [](simulator::Scenario sc) { return testing::tight(std::move(sc), 1e-12); };
  const Problem p = make_problem(path, {{"stop.when", "altitudeMsl_ft below 29000"}},
                                 {"initial.altitude_ft"}, tight);
  std::vector<double> last, d_last;
  const SensitivitySummary s = run(p, [&](std::span<const double> r, std::span<const double> d) {
    last.assign(r.begin(), r.end());
    d_last.assign(d.begin(), d.end());
  });
  ASSERT_TRUE(s.run.result.stopped);
  const double tau = last[0];
  const auto names = runner::column_names(runner::UnitSystem::si, {});
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const double v_down = -last[col("altitudeRateWrtMsl_m_s")];  // m/s
  const double dtau_dh0 = d_last[col("time")];                 // s per ft
  EXPECT_NEAR(dtau_dh0, 0.3048 / v_down, 1e-3 * 0.3048 / v_down);
  const auto stop_time = [&](double h0) {
    simulator::Scenario sc = tight(runner::build_scenario(
        runner::parse_case(path, {{"stop.when", "altitudeMsl_ft below 29000"},
                                  {"initial.altitude_ft", montecarlo::exact_text(h0)}})));
    return simulator::run(sc, [](std::span<const double>) {}).result.t_final;
  };
  const double d1 = (stop_time(30020.0) - stop_time(29980.0)) / 40.0;
  const double d2 = (stop_time(30040.0) - stop_time(29960.0)) / 80.0;
  const double fd = (4.0 * d1 - d2) / 3.0;
  EXPECT_NEAR(dtau_dh0, fd, 1e-6 * fd);
  EXPECT_GT(tau, 7.0);
  EXPECT_NEAR(d_last[col("altitudeMsl_m")], 0.0, 1e-8 * 0.3048);
}

// Case 17: stage 1 burns its fuel at a fixed rate, so its burnout does not move with the coast
// time or the launch attitude; staging is the burnout plus the coast, and stage 2 then burns a
// fixed time, so both move one for one with the coast.
TEST(SensitivityEvents, Case17BurnoutAndStagingTimes) {
  auto d = event_time_derivatives("atmos_17", {"vehicle.coast_time_s", "initial.euler_deg[1]"});
  ASSERT_EQ(d.count("stage1_burnout"), 1u);
  ASSERT_EQ(d.count("staging_stage2_ignition"), 1u);
  ASSERT_EQ(d.count("stage2_burnout"), 1u);
  EXPECT_NEAR(d["stage1_burnout"][0], 0.0, 1e-9);
  EXPECT_NEAR(d["stage1_burnout"][1], 0.0, 1e-9);
  EXPECT_NEAR(d["staging_stage2_ignition"][0], 1.0, 1e-9);
  EXPECT_NEAR(d["staging_stage2_ignition"][1], 0.0, 1e-9);
  EXPECT_NEAR(d["stage2_burnout"][0], 1.0, 1e-9);
  EXPECT_NEAR(d["stage2_burnout"][1], 0.0, 1e-9);
}

// Case 17's stages burn at fixed rates from a start, so each burnout comes when its capacity C
// is used: tau = t_start + C / mdot and d(tau)/dC = 1 / mdot = (tau - t_start) / C, staging
// and stage 2 moving with stage 1's burnout. The capacities are DAVE-ML variables of the
// inertia model and the burnout thresholds read them, so offsetting one moves its event.
TEST(SensitivityEvents, Case17BurnoutsMoveWithTheFuelCapacities) {
  const Problem p = make_problem(runner::resolve_case_path("atmos_17"), {},
                                 {"twostage_inertia:stg1maxFuel", "twostage_inertia:stg2maxFuel"});
  const SensitivitySummary s = run(p, [](std::span<const double>, std::span<const double>) {});
  std::map<std::string, double> tau;
  for (const events::EventLogEntry& e : s.run.result.log) tau[e.name] = e.t;
  std::map<std::string, std::vector<double>> d;
  for (const auto& [name, v] : s.event_time_derivatives) d[name] = v;
  // The thresholds as the vehicle reads them: each stage's capacity, in kg.
  const auto events = p.nominal.vehicle->vehicle_events(p.nominal.dml_perturbations);
  ASSERT_EQ(events.size(), 3u);
  const double c1 = events[0].values_si.at(0), c2 = events[2].values_si.at(0);
  EXPECT_GT(c1, 1e5);
  EXPECT_GT(c2, 1e4);
  const double burn1 = tau.at("stage1_burnout");
  const double burn2 = tau.at("stage2_burnout") - tau.at("staging_stage2_ignition");
  ASSERT_EQ(d.count("stage1_burnout"), 1u);
  EXPECT_NEAR(d["stage1_burnout"][0], burn1 / c1, 1e-8 * burn1 / c1);
  EXPECT_NEAR(d["stage1_burnout"][1], 0.0, 1e-12);
  EXPECT_NEAR(d["staging_stage2_ignition"][0], burn1 / c1, 1e-8 * burn1 / c1);
  EXPECT_NEAR(d["staging_stage2_ignition"][1], 0.0, 1e-12);
  EXPECT_NEAR(d["stage2_burnout"][0], burn1 / c1, 1e-8 * burn1 / c1);
  EXPECT_NEAR(d["stage2_burnout"][1], burn2 / c2, 1e-8 * burn2 / c2);
}

TEST(SensitivityEvents, CommandEventTimeIsAParameter) {
  auto d = event_time_derivatives("atmos_13p1", {"event.altitude_step.time_s"});
  ASSERT_EQ(d.count("altitude_step"), 1u);
  EXPECT_NEAR(d["altitude_step"][0], 1.0, 1e-9);
}

// IDAS on the DAE formulation (the quaternion's norm as an algebraic constraint) and CVODES on
// the ODE are two discretisations of the same sensitivities: through case 17's burnout, coast
// and staging they agree to their tolerances. Per column, relative to the largest value of the
// column and of the other components of its vector (1e-6), at rtol = atol = 1e-12, with the
// floor of the finite-difference checks (1e-9 of the column's values) for the columns that are
// zero.
TEST(SensitivityMethods, IdasMatchesCvodesThroughCase17sEvents) {
  const std::string path = runner::resolve_case_path("atmos_17");
  const std::vector<std::string> params = {"vehicle.coast_time_s", "initial.euler_deg[1]"};
  const auto table = [&](solvers::Method m) {
    const auto finish = [m](simulator::Scenario sc) {
      sc.solver.method = m;
      return testing::tight(std::move(sc), 1e-12);
    };
    std::vector<std::vector<double>> rows, values;
    run(make_problem(path, {}, params, finish),
        [&](std::span<const double> r, std::span<const double> d) {
          rows.emplace_back(d.begin(), d.end());
          values.emplace_back(r.begin(), r.end());
        });
    return std::make_pair(rows, values);
  };
  const auto cvodes_run = table(solvers::Method::cvode_bdf);
  const auto& cvodes = cvodes_run.first;
  const auto& values = cvodes_run.second;
  const auto idas = table(solvers::Method::ida).first;
  ASSERT_EQ(cvodes.size(), idas.size());
  const Problem p = make_problem(path, {}, params);
  const auto names =
      runner::column_names(runner::UnitSystem::si, p.nominal.vehicle->extra_column_names());
  const std::size_t columns = names.size();
  for (std::size_t j = 0; j < params.size(); ++j) {
    for (std::size_t c = 0; c < columns; ++c) {
      double scale = 0.0, err = 0.0, value_scale = 1.0;
      for (std::size_t o = 0; o < columns; ++o) {
        if (testing::vector_of(names[o]) != testing::vector_of(names[c])) continue;
        for (const auto& r : cvodes) scale = std::max(scale, std::abs(r[j * columns + o]));
        for (const auto& r : values) value_scale = std::max(value_scale, std::abs(r[o]));
      }
      for (std::size_t k = 0; k < cvodes.size(); ++k) {
        err = std::max(err, std::abs(cvodes[k][j * columns + c] - idas[k][j * columns + c]));
      }
      EXPECT_LE(err, std::max(1e-6 * scale, 1e-9 * value_scale))
          << "d(" << names[c] << ")/d(" << params[j] << ")";
    }
  }
}

void expect_refused(const std::string& param, const std::string& why) {
  try {
    make_problem(runner::resolve_case_path("atmos_01"), {}, {param});
    ADD_FAILURE() << param << " was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--param " + param + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(why), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(SensitivityRefusals, NamesTheParameterAndWhy) {
  expect_refused("initial.no_such_key_ft", "");
  expect_refused("solver.rtol", "solver setting");
  expect_refused("case.end_time_s", "output grid");
  expect_refused("turbulence.wind_speed_ft_s", "turbulence");
  expect_refused("no_such_model:CD", "");
  expect_refused("cannonball_aero:NO_SUCH_VAR", "");
}

TEST(SensitivityRefusals, MethodsWithoutSensitivities) {
  const auto finish = [](simulator::Scenario sc) {
    sc.solver.method = solvers::Method::radau5;
    return sc;
  };
  const Problem p =
      make_problem(runner::resolve_case_path("atmos_01"), {}, {"initial.altitude_ft"}, finish);
  EXPECT_THROW(run(p, [](std::span<const double>, std::span<const double>) {}),
               solvers::SolverError);
}

}  // namespace
}  // namespace gnomon::sensitivity

namespace gnomon::sensitivity {
namespace {

// df/dp by AD (docs/sensitivity.md): the run parameters seeded as derivative directions through
// models::ParameterTangents give, for every parameter slot of the F-16 of case 13.1 (commands,
// trim stick and throttle, LQR references), the same d(ydot)/d(parameter) as central differences
// of the double right-hand side with that parameter moved. A vehicle that read a parameter as an
// AD constant would give 0 here.
// The same for the vehicle files' ComposedVehicle (the Navion glider), whose parameters
// are read by its bound sources.
std::size_t expect_parameter_tangents_match(const std::string& case_id,
                                            std::optional<std::size_t> flag_slot);

TEST(SensitivityParameterTangents, F16RightHandSideMatchesDifferences) {
  EXPECT_GT(expect_parameter_tangents_match("atmos_13p1", std::nullopt), 0u);
}

TEST(SensitivityParameterTangents, ComposedVehicleRightHandSideMatchesDifferences) {
  // The Navion glider: its elevator, aileron and rudder are parameters a trim sets.
  EXPECT_GT(expect_parameter_tangents_match("navion_glide", std::nullopt), 0u);
}

std::size_t expect_parameter_tangents_match(const std::string& case_id,
                                            std::optional<std::size_t> flag_slot) {
  const simulator::Scenario sc = runner::load_case(case_id);
  const models::Vehicle& vehicle = *sc.vehicle;
  models::VehicleRunState run = vehicle.make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const std::vector<double> y = simulator::initial_state(sc);
  const std::size_t n = y.size(), slots = run.parameters.size();
  EXPECT_GT(slots, 0u) << case_id;
  models::ParameterTangents tangents;
  tangents.d.assign(slots, 0.0);
  std::vector<AD> ya(n), yd(n);
  eom::Snapshot<AD> snap_ad;
  eom::Snapshot<double> snap;
  std::vector<double> fa(n), fb(n);
  std::size_t nonzero = 0;
  for (std::size_t k = 0; k < slots; ++k) {
    if (flag_slot && k == *flag_slot) continue;  // a flag
    std::fill(tangents.d.begin(), tangents.d.end(), 0.0);
    tangents.d[k] = 1.0;
    tangents.width = 1;
    run.parameter_tangents = &tangents;
    for (std::size_t i = 0; i < n; ++i) ya[i] = AD(y[i], Derivatives::Zero(1));
    eom::derivatives<AD>(sc.environment, vehicle, run, 0.0, ya, yd, snap_ad);
    run.parameter_tangents = nullptr;
    const double p = run.parameters[k];
    const double h = 1e-6 * std::max(std::abs(p), 1.0);
    run.parameters[k] = p + h;
    eom::derivatives<double>(sc.environment, vehicle, run, 0.0, y, fa, snap);
    run.parameters[k] = p - h;
    eom::derivatives<double>(sc.environment, vehicle, run, 0.0, y, fb, snap);
    run.parameters[k] = p;
    for (std::size_t i = 0; i < n; ++i) {
      const double fd = (fa[i] - fb[i]) / (2.0 * h);
      const double ad = yd[i].derivatives().size() ? yd[i].derivatives()[0] : 0.0;
      // Central differences of a smooth f at h = 1e-6: O(h^2) and rounding near 1e-9 relative.
      EXPECT_NEAR(ad, fd, 1e-6 * std::max(std::abs(fd), 1e-3))
          << case_id << ": slot " << k << ", state " << i;
      nonzero += fd != 0.0;
    }
  }
  return nonzero;
}

}  // namespace
}  // namespace gnomon::sensitivity

namespace gnomon::sensitivity {
namespace {

// Measurements behind docs/sensitivity.md's steps of case 13.1's FD check, not checks (they
// print and assert nothing, so they are disabled):
//   build/sensitivity/tests/sensitivity_test --gtest_also_run_disabled_tests
//       --gtest_filter='SensitivityStepStudy.*'
// The first prints case 13.1's sensitivities (aileron, roll moment, pitch angle at rows 0, 1,
// 27, 150) for relative steps 1e-3 ... 1e-7 of the perturbed scenarios (the trims' differences);
// the second the Richardson differences of whole runs at steps 0.01 ... 1 per parameter.
TEST(SensitivityStepStudy, DISABLED_SensitivitiesAgainstTheirRelativeStep) {
  const std::string path = runner::resolve_case_path("atmos_13p1");
  const auto tight = [](simulator::Scenario sc) { return testing::tight(std::move(sc), 1e-12); };
  const std::vector<runner::Override> base = {
      {"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}};
  for (const char* pname : {"initial.altitude_ft", "F16_inertia:vrsPositionOfCM"}) {
    for (double rel : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
      const Problem p = make_problem(path, base, {pname}, tight, rel);
      const Table t = run_table(p, runner::UnitSystem::si);
      std::printf("%s rel %g:", pname, rel);
      for (const char* col : {"d(aileronDeflection_deg)/d(", "d(aero_bodyMoment_Nm_L)/d(",
                              "d(eulerAngle_rad_Pitch)/d("}) {
        std::size_t c = 0;
        while (t.names[c].rfind(col, 0) != 0) ++c;
        for (std::size_t r : {0, 1, 27, 150}) std::printf(" %.9e", t.rows[r][c]);
        std::printf(" |");
      }
      std::printf("\n");
    }
  }
}

TEST(SensitivityStepStudy, DISABLED_WholeRunDifferencesAgainstTheirStep) {
  const std::string path = runner::resolve_case_path("atmos_13p1");
  const std::vector<runner::Override> base = {
      {"event.altitude_step.altitude_command_ft", "10013.5"}, {"trim.tolerance", "1e-12"}};
  const auto names = runner::column_names(
      runner::UnitSystem::si, runner::load_case("atmos_13p1").vehicle->extra_column_names());
  for (const char* pname :
       {"initial.altitude_ft", "F16_inertia:vrsPositionOfCM", "event.altitude_step.time_s"}) {
    for (double h : {0.01, 0.03, 0.1, 0.3, 1.0}) {
      const testing::FdRuns fd = testing::fd_runs(path, base, {pname, h}, 1e-12, 1.0);
      std::printf("%s h %g:", pname, h);
      for (const char* col : {"aero_bodyMoment_Nm_L", "aileronDeflection_deg",
                              "eulerAngle_rad_Pitch", "eiVelocity_m_s_X", "aero_bodyMoment_Nm_M"}) {
        std::size_t c = 0;
        while (names[c] != col) ++c;
        for (std::size_t k : {1, 27, 148, 169}) {
          const double d1 = (fd.plus[k][c] - fd.minus[k][c]) / (2.0 * h);
          const double d2 = (fd.plus2[k][c] - fd.minus2[k][c]) / (4.0 * h);
          std::printf(" %.7e", (4.0 * d1 - d2) / 3.0);
        }
        std::printf(" |");
      }
      std::printf("\n");
    }
  }
}
}  // namespace
}  // namespace gnomon::sensitivity
