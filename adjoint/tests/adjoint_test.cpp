// The adjoint gradient against closed forms and against forward sensitivities (the
// sensitivity/ library: another method, the same derivatives).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "adjoint/gradient.hpp"
#include "adjoint/problem.hpp"
#include "adjoint/trim.hpp"
#include "models/trim/level_flight.hpp"
#include "scenario/case_file.hpp"
#include "scenario/dml_parameters.hpp"
#include "sensitivity/run.hpp"
#include "sensitivity/tests/fd_check.hpp"
#include "simulator/output_columns.hpp"
#include "tests/support/lag_vehicle.hpp"
#include "tests/support/temp_dir.hpp"

namespace gnomon::adjoint {
namespace {

std::string case_path(const std::string& id) {
  return runner::resolve_case_path(id);
}

// The row of a forward-sensitivity run at time t: d(column)/dp_j, SI per the parameter's unit.
// As the reference, the sensitivities' error control runs at the state's own tolerances, not
// at the default's ten times looser ones (sensitivity::Problem::tolerance_factor).
// t < 0: the last row (a stop, whose time depends on the run's own steps).
std::vector<double> forward_at(sensitivity::Problem problem, std::size_t column, double t) {
  problem.tolerance_factor = 1.0;
  std::vector<double> out;
  const std::size_t columns = simulator::num_output_columns(*problem.nominal.vehicle);
  sensitivity::run(problem, [&](std::span<const double> row, std::span<const double> d) {
    if (t >= 0.0 && std::abs(row[0] - t) > 1e-9) return;
    out.clear();
    for (std::size_t j = 0; j < problem.parameters.size(); ++j)
      out.push_back(d[j * columns + column]);
  });
  return out;
}

void expect_close(const std::vector<std::string>& names, const std::vector<double>& adjoint,
                  const std::vector<double>& forward, double rel, double floor) {
  ASSERT_EQ(adjoint.size(), forward.size());
  double scale = 0.0;
  for (const double f : forward) scale = std::max(scale, std::abs(f));
  for (std::size_t j = 0; j < adjoint.size(); ++j) {
    EXPECT_NEAR(adjoint[j], forward[j], std::max(rel * std::abs(forward[j]), floor * scale))
        << names[j];
  }
}

// Case 17's adjoint gradients by `names` against forward sensitivities, objective by objective,
// each through at least one vehicle event.
void expect_case17_matches_forward(const std::vector<std::string>& names,
                                   const std::vector<std::string>& objectives) {
  const sensitivity::Problem forward = sensitivity::make_problem(case_path("atmos_17"), {}, names);
  for (const std::string& objective : objectives) {
    SCOPED_TRACE(objective);
    const GradientProblem p =
        make_problem(case_path("atmos_17"), {}, objective, names, runner::UnitSystem::si, false);
    const GradientResult g = gradient(p);
    EXPECT_GE(g.segments, 2u);
    const std::vector<double> f = forward_at(forward, p.objective.column, p.objective.time_s);
    expect_close(names, g.gradient, f, 1e-6, 1e-9);
  }
}

// Case 2's brick spun about its body x axis only, which points north along the Earth's axis at
// the equator: torque-free rotation about a principal axis stays one, and the roll relative to
// NED grows as (p - omega_E) t, so d(roll(T))/d(p0) = T and d(roll(T))/d(roll0) = 1 exactly.
TEST(AdjointGradient, SpinAboutOnePrincipalAxisIsLinear) {
  const std::vector<runner::Override> set = {{"initial.body_rate_deg_s", "10 0 0"}};
  const GradientProblem p = make_problem(case_path("atmos_02"), set, "eulerAngle_deg_Roll@4",
                                         {"initial.body_rate_deg_s[0]", "initial.euler_deg[2]"},
                                         runner::UnitSystem::nasa, false);
  const GradientResult g = gradient(p);
  EXPECT_NEAR(g.gradient[0], 4.0, 4e-7);  // deg per deg/s: s; 1e-7 relative
  EXPECT_NEAR(g.gradient[1], 1.0, 1e-7);
}

// Case 9's cannonball: its drag coefficient (a DAVE-ML variable, through the tap) and its launch
// conditions (through the perturbed scenarios), for three columns at two times.
TEST(AdjointGradient, Case9MatchesForwardSensitivities) {
  const std::vector<std::string> names = {"cannonball_aero:CD", "initial.altitude_ft",
                                          "initial.velocity_ned_ft_s[1]",
                                          "initial.velocity_ned_ft_s[2]"};
  const sensitivity::Problem forward = sensitivity::make_problem(case_path("atmos_09"), {}, names);
  for (const std::string objective : {"altitudeMsl_m@12", "trueAirspeed_m_s@25"}) {
    const GradientProblem p =
        make_problem(case_path("atmos_09"), {}, objective, names, runner::UnitSystem::si, false);
    const GradientResult g = gradient(p);
    const std::vector<double> f = forward_at(forward, p.objective.column, p.objective.time_s);
    SCOPED_TRACE(objective);
    expect_close(names, g.gradient, f, 1e-6, 1e-9);
  }
}

// Forward sensitivities of case 13.1 by DAVE-ML parameters with its trim held: the perturbed
// scenarios are the nominal with the parameter offset, not re-trimmed.
sensitivity::Problem held_trim_problem(const simulator::Scenario& nominal,
                                       const std::vector<std::string>& names) {
  sensitivity::Problem fp;
  fp.nominal = nominal;
  for (const std::string& name : names) {
    sensitivity::Parameter par;
    par.name = name;
    par.step = sensitivity::kRelativeStep;
    fp.parameters.push_back(par);
    sensitivity::PerturbedScenarios ps{nominal, nominal};
    ps.plus.dml_perturbations = runner::make_perturbations(*nominal.vehicle, {{name, par.step}});
    ps.minus.dml_perturbations = runner::make_perturbations(*nominal.vehicle, {{name, -par.step}});
    fp.perturbed.push_back(std::move(ps));
  }
  return fp;
}

// A random sample of F16_aero's table points (most of them among those the run reads) and cm:
// the altitude at t = 12 s of case 13.1 as bundled, and, with a 0.5 ft altitude step that
// saturates no control (the bundled 100 ft step holds the elevator at its limit for a few
// tenths of a second, a kink neither method differentiates), the pitch rate at 12 s and the
// altitude at 20 s. Every objective lies after the step's command event. The pitch rate by
// Cm0_table_def[1;3] is resolved by neither method below 2e-6 of itself: at the case's
// tolerances (rtol 1e-12, atol 1e-10) and at rtol = atol = 1e-12 and 1e-13 the adjoint
// gives 1.59413116, 1.59412970 and 1.59413089e-4, forward sensitivities 1.59412938, 1.59413023
// and 1.59413259e-4 (2026-12-17), so that objective is held to 3e-6, the others to 1e-6
// (docs/adjoint.md, Checks).
TEST(AdjointGradient, Case13p1TablePointsMatchForwardSensitivities) {
  GradientProblem all = make_problem(case_path("atmos_13p1"), {}, "altitudeMsl_m@12",
                                     {"F16_aero:*"}, runner::UnitSystem::si, true);
  // F16_aero's 18 tables: CX and Cm0 5 x 12, CZ0 12, Cl0 and Cn0 7 x 12, nine damping
  // derivatives 12 each, four control derivatives 7 x 12.
  ASSERT_EQ(all.names.size(), 2u * 60 + 12 + 2 * 84 + 9 * 12 + 4 * 84);
  const GradientResult g_all = gradient(all);
  std::vector<std::size_t> read, unread;
  for (std::size_t j = 0; j < g_all.gradient.size(); ++j) {
    (g_all.gradient[j] != 0.0 ? read : unread).push_back(j);
  }
  ASSERT_GT(read.size(), 20u);
  std::mt19937 rng(19);
  std::shuffle(read.begin(), read.end(), rng);
  std::shuffle(unread.begin(), unread.end(), rng);
  std::vector<std::string> names = {"F16_aero:cm"};
  for (std::size_t k = 0; k < 8; ++k) names.push_back(all.names[read[k]]);
  for (std::size_t k = 0; k < 2; ++k) names.push_back(all.names[unread[k]]);

  const std::vector<runner::Override> small_step = {
      {"event.altitude_step.altitude_command_ft", "10013.5"}};
  const std::vector<std::pair<std::vector<runner::Override>, std::string>> runs = {
      {{}, "altitudeMsl_m@12"},
      {small_step, "bodyAngularRateWrtEi_rad_s_Pitch@12"},
      {small_step, "altitudeMsl_m@20"}};
  for (const auto& [set, objective] : runs) {
    SCOPED_TRACE(objective + (set.empty() ? "" : " (0.5 ft step)"));
    const GradientProblem p =
        make_problem(case_path("atmos_13p1"), set, objective, names, runner::UnitSystem::si, true);
    const GradientResult g = gradient(p);
    const sensitivity::Problem forward = held_trim_problem(p.nominal, names);
    const std::vector<double> f = forward_at(forward, p.objective.column, p.objective.time_s);
    const bool pitch_rate = objective.starts_with("bodyAngularRate");
    expect_close(names, g.gradient, f, pitch_rate ? 3e-6 : 1e-6, 1e-9);
    if (!set.empty()) continue;
    // The sample's components are the full gradient's: the other points change nothing.
    std::vector<double> from_all;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = std::find(all.names.begin(), all.names.end(), names[k]);
      from_all.push_back(it == all.names.end()
                             ? g.gradient[k]
                             : g_all.gradient[static_cast<std::size_t>(it - all.names.begin())]);
    }
    expect_close(names, g.gradient, from_all, 1e-6, 1e-9);
  }
}

// Case 13.1 re-trimmed: forward sensitivities re-trim their perturbed scenarios, the adjoint
// adds the trim's term -(R_z^-T dJ/dz)^T R_p to the gradient with the trim held. The sample:
// points the trim point reads (where the trim's term is large), other points the run reads, a
// point never read, F16_aero:cm and the CG (a static model's variable), with the 0.5 ft step
// (no saturation), for the altitude at 20 s. (The pitch rate at 12 and 20 s and the altitude at
// 12 s are not checked here: there the held gradient itself misses forward sensitivities by up
// to 5e-6 at some of these points, docs/adjoint.md "Checks".)
//
// The autopilot brings a re-trimmed F-16 back to the same path, so the held gradient and the
// trim's term nearly cancel (the altitude at 20 s by CZ0's points: -52 m and +52 m for a sum of
// -0.01 m). Each of the two is checked to 1e-6 relative (floor 1e-9 of the largest), and their
// sum to 1e-6 of itself or 1e-8 of the two terms it sums, whichever is larger (quadratures
// good to 1e-8 cannot give a 5 000-fold cancellation to 1e-6 of its result).
TEST(AdjointGradient, Case13p1RetrimmedMatchesForwardSensitivities) {
  const std::vector<runner::Override> set = {{"event.altitude_step.altitude_command_ft", "10013.5"},
                                             {"trim.tolerance", "1e-12"}};
  const std::string objective0 = "altitudeMsl_m@20";
  const GradientProblem held_all = make_problem(case_path("atmos_13p1"), set, objective0,
                                                {"F16_aero:*"}, runner::UnitSystem::si, true);
  const GradientProblem retrim_all = make_problem(case_path("atmos_13p1"), set, objective0,
                                                  {"F16_aero:*"}, runner::UnitSystem::si, false);
  ASSERT_FALSE(held_all.retrim);
  ASSERT_TRUE(retrim_all.retrim);
  const std::vector<double> g_held_all = gradient(held_all).gradient;
  const std::vector<double> g_retrim_all = gradient(retrim_all).gradient;
  ASSERT_EQ(g_retrim_all.size(), retrim_all.names.size());
  // The two backward passes take their own steps, so a point the trim does not read changes by
  // the integration's error only; the trim's term changes the others by far more.
  std::vector<std::size_t> at_trim, read, unread;
  for (std::size_t j = 0; j < g_held_all.size(); ++j) {
    const double a = g_retrim_all[j], b = g_held_all[j];
    const double change = std::abs(a - b);
    if (a == 0.0 && b == 0.0) {
      unread.push_back(j);
    } else if (change > 0.5 * std::abs(b)) {
      at_trim.push_back(j);
    } else if (change < 1e-3 * std::abs(b)) {
      read.push_back(j);
    }
  }
  // The trim point reads 2 or 4 points of each longitudinal table.
  ASSERT_GE(at_trim.size(), 10u);
  ASSERT_GE(read.size(), 4u);
  ASSERT_GE(unread.size(), 1u);
  std::mt19937 rng(13);
  std::shuffle(at_trim.begin(), at_trim.end(), rng);
  std::shuffle(read.begin(), read.end(), rng);
  std::shuffle(unread.begin(), unread.end(), rng);
  std::vector<std::string> names = {"F16_aero:cm", "F16_inertia:vrsPositionOfCM"};
  for (std::size_t k = 0; k < 6; ++k) names.push_back(retrim_all.names[at_trim[k]]);
  for (std::size_t k = 0; k < 3; ++k) names.push_back(retrim_all.names[read[k]]);
  names.push_back(retrim_all.names[unread[0]]);

  const sensitivity::Problem forward =
      sensitivity::make_problem(case_path("atmos_13p1"), set, names);
  {
    const std::string& objective = objective0;
    SCOPED_TRACE(objective);
    const GradientProblem p =
        make_problem(case_path("atmos_13p1"), set, objective, names, runner::UnitSystem::si, false);
    const GradientProblem held =
        make_problem(case_path("atmos_13p1"), set, objective, names, runner::UnitSystem::si, true);
    const std::vector<double> g = gradient(p).gradient;
    const std::vector<double> g_held = gradient(held).gradient;
    const std::vector<double> f = forward_at(forward, p.objective.column, p.objective.time_s);
    const std::vector<double> f_held =
        forward_at(held_trim_problem(p.nominal, names), p.objective.column, p.objective.time_s);
    ASSERT_EQ(f.size(), names.size());
    ASSERT_EQ(f_held.size(), names.size());
    std::vector<double> term(names.size()), f_term(names.size());
    double parts = 0.0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      term[k] = g[k] - g_held[k];
      f_term[k] = f[k] - f_held[k];
      parts = std::max(parts, std::abs(f_held[k]) + std::abs(f_term[k]));
    }
    expect_close(names, g_held, f_held, 1e-6, 1e-9);
    expect_close(names, term, f_term, 1e-6, 1e-9);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const double sum = std::abs(f_held[k]) + std::abs(f_term[k]);
      EXPECT_NEAR(g[k], f[k], std::max({1e-6 * std::abs(f[k]), 1e-8 * sum, 1e-9 * parts}))
          << names[k];
    }
    // The trim's term is no rounding: at the points the trim reads it is most of the held
    // gradient (dropping it fails the checks above by orders of magnitude).
    for (std::size_t k = 2; k < 8; ++k) {
      EXPECT_GT(std::abs(f_term[k]), 1e-3 * std::abs(f_held[k])) << names[k];
    }
  }
}

// The Navion's gliding turn, trimmed for steady flight (seven unknowns: attitude, bank, the
// three controls, the airspeed), re-trimmed by its aerodynamic constants: the adjoint's trim
// term (R_z by the trim's own differences) against Richardson-extrapolated central differences
// of whole re-trimmed runs (offsets 1e-4 and 2e-4, trims to 1e-13, runs at rtol = atol =
// 1e-13), and forward sensitivities against the same (until their perturbed scenarios were
// put on the trim's tangent they differenced re-trims, and the bank at 30 s by Clda was 2.7e-5
// off). The term is most of the gradient at these parameters: the gradient with the trim held
// misses by far more.
TEST(AdjointGradient, SteadyTurnRetrimmedMatchesWholeRunDifferences) {
  const std::vector<std::string> names = {
      "navion_aero:CLalpha", "navion_aero:Cmalpha", "navion_aero:Clbeta", "navion_aero:Cnr",
      "navion_aero:CDref",   "navion_aero:Cmde",    "navion_aero:Clda"};
  const std::vector<runner::Override> set = {{"trim.tolerance", "1e-13"}};
  const std::string path = case_path("navion_turn");
  const auto tight = [](simulator::Scenario sc) {
    return sensitivity::testing::tight(std::move(sc), 1e-13);
  };
  const sensitivity::Problem forward = sensitivity::make_problem(path, set, names);
  std::vector<sensitivity::testing::FdRuns> runs;
  for (const std::string& name : names) {
    runs.push_back(sensitivity::testing::fd_runs(path, set, {name, 1e-4}, tight, 1.0));
  }
  for (const auto& [objective, row] :
       std::vector<std::pair<std::string, std::size_t>>{{"altitudeMsl_m@60", 600},
                                                        {"eulerAngle_rad_Roll@30", 300},
                                                        {"trueAirspeed_m_s@60", 600}}) {
    SCOPED_TRACE(objective);
    const GradientProblem p =
        make_problem(path, set, objective, names, runner::UnitSystem::si, false);
    ASSERT_TRUE(p.retrim);
    ASSERT_EQ(trim_unknowns(p), 7u);
    const std::vector<double> g = gradient(p).gradient;
    std::vector<double> fd;
    for (const auto& r : runs) {
      ASSERT_NEAR(r.plus.at(row)[0], p.objective.time_s, 1e-9);
      const std::size_t c = p.objective.column;
      const double d1 = (r.plus[row][c] - r.minus[row][c]) / 2e-4;
      const double d2 = (r.plus2[row][c] - r.minus2[row][c]) / 4e-4;
      fd.push_back((4.0 * d1 - d2) / 3.0);
    }
    expect_close(names, g, fd, 1e-6, 1e-9);
    // Forward sensitivities, their perturbed scenarios on the trim's tangent (sensitivity/
    // parameters.cpp), the same.
    expect_close(names, forward_at(forward, p.objective.column, p.objective.time_s), fd, 1e-6,
                 1e-9);
    const GradientProblem held =
        make_problem(path, set, objective, names, runner::UnitSystem::si, true);
    const std::vector<double> g_held = gradient(held).gradient;
    double largest = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      largest = std::max(largest, std::abs(g[k] - g_held[k]));
      scale = std::max(scale, std::abs(fd[k]));
    }
    EXPECT_GT(largest, 1e-3 * scale);
  }
}

// read_by_trim against the residual itself: every F16_aero point whose offset moves the level
// trim's residual at case 13.1's solution is among those it names, and it names few of the 744
// (the trim point reads 2 or 4 points of each table), so add_trim_term's differences of the
// others, exactly zero, are not taken.
TEST(AdjointTrim, ReadByTrimNamesEveryPointTheResidualReads) {
  const GradientProblem p = make_problem(case_path("atmos_13p1"), {}, "altitudeMsl_m@20",
                                         {"F16_aero:*"}, runner::UnitSystem::si, false);
  ASSERT_TRUE(p.retrim);
  const std::vector<std::uint8_t> read = read_by_trim(p);
  ASSERT_EQ(read.size(), p.names.size());
  const simulator::Scenario& sc = p.nominal;
  const Eigen::Vector3d z(sc.trim->pitch_rad, sc.trim->controls.at(0), sc.trim->controls.at(1));
  const auto refs = sc.vehicle->dml_models();
  const auto residual = [&](const DmlParameter& d, double offset) {
    models::Perturbations per = sc.dml_perturbations;
    per.resize(refs.size());
    auto own = per[d.slot] ? std::make_shared<dml::Perturbation>(*per[d.slot])
                           : std::make_shared<dml::Perturbation>(*refs[d.slot].model);
    own->add_to_table_point(d.index, d.flat, offset);
    per[d.slot] = std::move(own);
    return trim::evaluate_level_trim(sc.environment, *sc.vehicle, sc.vehicle_parameters, sc.initial,
                                     z, per)
        .residual;
  };
  std::size_t named = 0, moving = 0;
  for (std::size_t j = 0; j < p.names.size(); ++j) {
    ASSERT_TRUE(p.is_dml[j]);
    const DmlParameter& d = p.dml[p.where[j]];
    const bool moves = residual(d, 1e-3) != residual(d, -1e-3);
    named += read[j];
    moving += moves ? 1 : 0;
    if (moves) {
      EXPECT_TRUE(read[j]) << p.names[j];
    }
  }
  EXPECT_GE(moving, 18u);
  EXPECT_LE(named, 4u * 18);
}

// Case parameters of case 13.1 through their perturbed scenarios: the initial altitude (which
// re-trims), the step's command and its time (whose derivative moves the command event: the
// jump term lambda^T (f- - f+) dtau/dp).
TEST(AdjointGradient, Case13p1CaseParametersMatchForwardSensitivities) {
  const std::vector<runner::Override> set = {{"event.altitude_step.altitude_command_ft", "10013.5"},
                                             {"trim.tolerance", "1e-12"}};
  // The F-16's CG was a case key here (vehicle.cg_percent_mac) until issue 16 removed the
  // compiled F-16; it is now the DAVE-ML parameter F16_inertia:vrsPositionOfCM, checked with the
  // re-trimmed DAVE-ML parameters above, so the initial north velocity (which re-trims) takes
  // its place.
  const std::vector<std::string> names = {
      "initial.altitude_ft", "event.altitude_step.altitude_command_ft",
      "event.altitude_step.time_s", "initial.velocity_ned_ft_s[0]"};
  const sensitivity::Problem forward =
      sensitivity::make_problem(case_path("atmos_13p1"), set, names);
  for (const std::string objective : {"altitudeMsl_m@12", "eulerAngle_rad_Pitch@8"}) {
    SCOPED_TRACE(objective);
    const GradientProblem p =
        make_problem(case_path("atmos_13p1"), set, objective, names, runner::UnitSystem::si, false);
    const GradientResult g = gradient(p);
    const std::vector<double> f = forward_at(forward, p.objective.column, p.objective.time_s);
    expect_close(names, g.gradient, f, 1e-6, 1e-9);
  }
}

// Case 17 through its vehicle events: stage 1's burnout (a state event: the fuel used reaches
// the capacity), the staging a coast time later (scheduled) and, for the objectives at 190 s,
// stage 2 burning. The launch conditions move the trajectory across the events; the coast time
// moves the staging (the scheduled event's time term, carried back to the burnout that
// scheduled it) and everything after it.
TEST(AdjointGradient, Case17AcrossBurnoutAndStagingMatchesForwardSensitivities) {
  expect_case17_matches_forward(
      {"initial.euler_deg[1]", "initial.velocity_ned_ft_s[1]", "vehicle.coast_time_s",
       "initial.altitude_m"},
      {"bodyAngularRateWrtEi_rad_s_Pitch@100", "altitudeMsl_m@190", "trueAirspeed_m_s@190"});
}

// DAVE-ML parameters of case 17 across stage-1 burnout (its time moves with the stage-1 thrust
// and Isp, through the fuel flow) and staging: the propulsion model's constants (the tap seeds
// them), an aero table's points, the inertia model's constants. The stage-1 capacity also moves
// the burnout's threshold, which the vehicle's events read through the run's perturbations: its
// jump carries g_p and h_p (ReverseProducts::find_event_params).
TEST(AdjointGradient, Case17DmlParametersAcrossEventsMatchForwardSensitivities) {
  expect_case17_matches_forward(
      {"twostage_prop:stg1maxThrust", "twostage_prop:stg1isp", "twostage_aero:CD_table_def[5]",
       "twostage_aero:Cm_table_def[1]", "twostage_inertia:stg1burnoutIyy",
       "twostage_inertia:stg2igniteMass", "twostage_inertia:stg1maxFuel"},
      {"altitudeMsl_m@190", "bodyAngularRateWrtEi_rad_s_Pitch@100"});
}

// The vehicle file's own columns (read from the AD passes at the objective's time, as NASA's):
// the mass after stage 2's burn, the stage-2 fuel used while it burns and the thrust then, which
// the stage-2 thrust constant sets directly (an explicit derivative of 1).
TEST(AdjointGradient, Case17VehicleColumnsMatchForwardSensitivities) {
  expect_case17_matches_forward(
      {"twostage_prop:stg1maxThrust", "twostage_prop:stg2maxThrust",
       "twostage_inertia:stg2igniteMass", "initial.euler_deg[1]", "vehicle.coast_time_s"},
      {"mass_kg@190", "stage2_fuel_used_kg@150", "thrust_N@150"});
}

// An objective at the stop, where the run ends at tau(p) (case 9's cannonball climbing through
// 10 500 ft, about 20.6 s): the adjoint's terminal condition carries the time's move, against
// forward sensitivities' last row, which is shifted by it. The stop's own column does not move
// at all, and the stop time itself is an objective there.
TEST(AdjointGradient, AtAStopMatchesForwardSensitivities) {
  const std::vector<runner::Override> set = {{"stop.when", "altitudeMsl_ft above 10500"}};
  const std::vector<std::string> names = {"cannonball_aero:CD", "initial.altitude_ft",
                                          "initial.velocity_ned_ft_s[2]",
                                          "initial.velocity_ned_ft_s[0]"};
  const sensitivity::Problem forward = sensitivity::make_problem(case_path("atmos_09"), set, names);
  for (const std::string objective :
       {"longitude_rad@stop", "time@stop", "eulerAngle_rad_Pitch@stop", "trueAirspeed_m_s@stop"}) {
    SCOPED_TRACE(objective);
    const GradientProblem p =
        make_problem(case_path("atmos_09"), set, objective, names, runner::UnitSystem::si, false);
    ASSERT_TRUE(p.objective.at_stop);
    EXPECT_GT(p.objective.time_s, 20.0);
    const GradientResult g = gradient(p);
    const std::vector<double> f = forward_at(forward, p.objective.column, -1.0);
    expect_close(names, g.gradient, f, 1e-6, 1e-9);
  }
  const GradientProblem own = make_problem(case_path("atmos_09"), set, "altitudeMsl_m@stop", names,
                                           runner::UnitSystem::si, false);
  for (const double d : gradient(own).gradient) EXPECT_EQ(d, 0.0);
}

// Case 1's drop through 29 000 ft: d(tau)/d(h0) = 1 / v at the stop to 1e-3 (uniform gravity,
// SensitivityEvents.StopTimeOfADropMatchesTheClosedForm).
TEST(AdjointGradient, StopTimeOfADropMatchesTheClosedForm) {
  const std::vector<runner::Override> set = {{"stop.when", "altitudeMsl_ft below 29000"}};
  const GradientProblem p = make_problem(case_path("atmos_01"), set, "time@stop",
                                         {"initial.altitude_ft"}, runner::UnitSystem::si, false);
  const GradientProblem v = make_problem(case_path("atmos_01"), set, "altitudeRateWrtMsl_m_s@stop",
                                         {"initial.altitude_ft"}, runner::UnitSystem::si, false);
  const double dtau_dh0 = gradient(p).gradient.at(0);  // s per ft
  const double v_down = -gradient(v).value;            // m/s
  EXPECT_NEAR(dtau_dh0, 0.3048 / v_down, 1e-3 * 0.3048 / v_down);
}

TEST(AdjointProblem, RefusesBadInput) {
  const auto refused = [](const std::string& objective, const std::vector<std::string>& params,
                          const std::string& needle, bool hold = false) {
    try {
      make_problem(case_path("atmos_09"), {}, objective, params, runner::UnitSystem::nasa, hold);
      ADD_FAILURE() << "accepted " << objective;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  refused("frobnicate_ft@1", {"initial.altitude_ft"}, "no column 'frobnicate_ft'");
  refused("altitudeMsl_ft@31", {"initial.altitude_ft"}, "outside the run");
  refused("altitudeMsl_ft@-1", {"initial.altitude_ft"}, "outside the run");
  refused("altitudeMsl_ft@soon", {"initial.altitude_ft"}, "is not a time");
  refused("altitudeMsl_ft", {"initial.altitude_ft"}, "COLUMN@TIME");
  refused("altitudeMsl_ft@1", {"initial.frob_ft"}, "--params");
  refused("altitudeMsl_ft@1", {"cannonball_aero:nope"}, "no variable 'nope'");
  refused("altitudeMsl_ft@1", {"nope_aero:*"}, "no DAVE-ML model 'nope_aero'");
  refused("altitudeMsl_ft@1", {"initial.altitude_ft", "initial.altitude_ft"}, "given twice");
  refused("altitudeMsl_ft@stop", {"initial.altitude_ft"}, "does not stop");
  refused("time@3", {"initial.altitude_ft"}, "time@stop");
  // The level trim (case 13.1) and the steady-flight trim (the Navion's turn) re-trim.
  EXPECT_TRUE(make_problem(case_path("atmos_13p1"), {}, "altitudeMsl_ft@1", {"F16_aero:cm"},
                           runner::UnitSystem::nasa, false)
                  .retrim);
  EXPECT_TRUE(make_problem(case_path("navion_turn"), {}, "altitudeMsl_ft@1", {"navion_aero:sref"},
                           runner::UnitSystem::nasa, false)
                  .retrim);
  EXPECT_FALSE(make_problem(case_path("atmos_13p1"), {}, "altitudeMsl_ft@1", {"F16_aero:cm"},
                            runner::UnitSystem::nasa, true)
                   .retrim);
}

// A vehicle event that sets a run parameter from a DAVE-ML variable: at t = 2 s the lag law's
// command becomes its constant k. Forward sensitivities carry d(command)/dk = 1 from the event
// on, and x' = (u - x) / 2 gives dx(4)/dk = 1 - exp(-1); the adjoint refuses k in one line.
TEST(AdjointProblem, AnEventSettingARunParameterFromAModel) {
  const testing_support::TempDir dir("gnomon_adjoint_event");
  dir.write("lag.dml", testing_support::kLagLaw);
  dir.write("lag.vehicle", std::string(testing_support::kLagVehicle) +
                               "[event step]\nwhen = time >= 2\nset = parameter.command law.k\n");
  const std::string path = dir.write(
      "lag.case",
      testing_support::lag_case("a lag law whose command a vehicle event sets from its constant"));
  const sensitivity::Problem forward = sensitivity::make_problem(path, {}, {"lag:k"});
  const std::size_t lag = simulator::num_output_columns(*forward.nominal.vehicle) - 1;
  const std::vector<double> f = forward_at(forward, lag, 4.0);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0], 1.0 - std::exp(-1.0), 1e-7);
  const GradientProblem p =
      make_problem(path, {}, "lag@4", {"lag:k"}, runner::UnitSystem::si, false);
  try {
    (void)gradient(p);
    ADD_FAILURE() << "the adjoint took lag:k";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--params lag:k: moves the value the event step sets a run parameter to"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace gnomon::adjoint
