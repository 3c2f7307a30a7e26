// The F-16 cases run in-process at their default settings (CVODE BDF): inside the envelope of
// NASA's participants on every key column, command steps at their exact times, no jump through
// the date line and the pole, and a clear error where no trim exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "scenario/case_file.hpp"
#include "scenario/validate_case.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {

struct CaseRun {
  simulator::Scenario c;
  simulator::RunSummary summary;
  validation::Table ours;
};

CaseRun run_case_to_table(const std::string& id) {
  CaseRun r{load_case(id), {}, {}};
  r.ours = run_to_table(r.c, &r.summary);
  return r;
}

const std::vector<double>& column(const validation::Table& t, const std::string& name) {
  const auto* c = t.find(name);
  if (!c) throw std::runtime_error("no column " + name);
  return *c;
}

// The verdict each F-16 case gets under the one set of conventions of docs/conventions.md, and
// for a case outside, the one key column that is outside (README, "Results"). A case must not
// drift inside or outside, nor onto another column, without the README changing with it.
struct Expected {
  const char* id;
  std::vector<std::string> outside_on;  // empty: inside the envelope
};

const Expected kExpected[] = {
    {"atmos_11", {}},
    {"atmos_12", {}},
    // Each holds its own trim KEAS, 0.0019 kt above the 287.98 KEAS the participants hold.
    {"atmos_13p1", {"feVelocity_ft_s_X"}},
    {"atmos_13p2", {"feVelocity_ft_s_X"}},
    {"atmos_13p3", {"trueAirspeed_nmi_h", "feVelocity_ft_s_X"}},
    // ... and its cross-track loop is closed from t = 0.
    {"atmos_13p4", {"trueAirspeed_nmi_h", "feVelocity_ft_s_X"}},
    {"atmos_15", {}},
    // Starts level-keeping, pitch rate -V_N / R relative to the Earth; the median starts at 0.
    {"atmos_16", {"bodyAngularRateWrtEi_deg_s_Pitch"}},
};

const Expected& expected(const std::string& id) {
  for (const auto& e : kExpected) {
    if (id == e.id) return e;
  }
  throw std::out_of_range("no expected verdict for " + id);
}

void expect_verdict(const std::string& id, const validation::Report& rep,
                    const std::string& printed) {
  const Expected& e = expected(id);
  if (e.outside_on.empty()) {
    EXPECT_TRUE(rep.inside()) << printed;
    EXPECT_LE(rep.max_key_r(), 1.0);
    return;
  }
  EXPECT_FALSE(rep.inside()) << printed;
  std::vector<std::string> outside;
  for (const auto& c : rep.columns) {
    if (rep.judged(c) && !(c.r <= 1.0)) outside.push_back(c.column);
  }
  EXPECT_EQ(outside, e.outside_on) << printed;
}

class Envelope : public ::testing::TestWithParam<std::string> {};

TEST_P(Envelope, VerdictOnEveryKeyColumn) {
  CaseRun r = run_case_to_table(GetParam());
  const validation::Report rep =
      validation::compare(r.c.reference_id, r.ours, participants(r.c.reference_id));
  std::ostringstream os;
  validation::print_report(os, rep);
  std::cout << os.str() << "wall time " << r.summary.wall_time_s << " s\n";
  if (r.c.trim) std::cout << "trim pitch " << r.c.trim->pitch_rad << " rad\n";
  expect_verdict(GetParam(), rep, os.str());
}

INSTANTIATE_TEST_SUITE_P(Cases, Envelope,
                         ::testing::Values("atmos_11", "atmos_12", "atmos_13p1", "atmos_13p2",
                                           "atmos_13p3", "atmos_13p4", "atmos_15", "atmos_16"),
                         [](const auto& param_info) { return param_info.param; });

// The closed-loop cases with the implicit methods too, each at its defaults: the same verdicts.
class ClosedLoopEachSolver
    : public ::testing::TestWithParam<std::tuple<std::string, solvers::Method>> {};

TEST_P(ClosedLoopEachSolver, SameVerdict) {
  simulator::Scenario c = load_case(std::get<0>(GetParam()));
  c.solver.method = std::get<1>(GetParam());
  simulator::RunSummary summary;
  const validation::Table ours = run_to_table(c, &summary);
  const validation::Report rep =
      validation::compare(c.reference_id, ours, participants(c.reference_id));
  std::ostringstream os;
  validation::print_report(os, rep);
  expect_verdict(std::get<0>(GetParam()), rep, os.str());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ClosedLoopEachSolver,
    ::testing::Combine(::testing::Values("atmos_13p1", "atmos_13p2", "atmos_13p3", "atmos_13p4",
                                         "atmos_15", "atmos_16"),
                       ::testing::Values(solvers::Method::arkode_esdirk, solvers::Method::ida,
                                         solvers::Method::radau5)),
    [](const auto& param_info) {
      return std::get<0>(param_info.param) + "_" +
             test::method_test_name(std::get<1>(param_info.param));
    });

struct Step {
  const char* id;
  double t_s;
  const char* parameter;
};

class CommandStep : public ::testing::TestWithParam<Step> {};

// The step lands in the event log at exactly its time, and the run loop stops there.
TEST_P(CommandStep, LoggedAtItsExactTime) {
  const Step& s = GetParam();
  CaseRun r = run_case_to_table(s.id);
  ASSERT_EQ(r.summary.result.log.size(), 1u);
  const auto& e = r.summary.result.log.front();
  EXPECT_EQ(e.t, s.t_s);
  EXPECT_NE(e.note.find(s.parameter), std::string::npos) << e.note;
}

INSTANTIATE_TEST_SUITE_P(Cases, CommandStep,
                         ::testing::Values(Step{"atmos_13p1", 5.0, "altitude_command"},
                                           Step{"atmos_13p2", 5.0, "keas_command"},
                                           Step{"atmos_13p3", 15.0, "base_course_command"},
                                           Step{"atmos_13p4", 20.0, "lateral_offset"}),
                         [](const auto& param_info) { return std::string(param_info.param.id); });

// Where longitude or yaw wraps through +-180 deg, no other column moves more than it does on the
// rows either side: the navigator's and the track loop's own wrapping leave nothing behind.
void expect_smooth_through_wraps(const std::string& id, int expected_wraps) {
  CaseRun r = run_case_to_table(id);
  const auto& lon = column(r.ours, "longitude_deg");
  const auto& yaw = column(r.ours, "eulerAngle_deg_Yaw");
  int wraps = 0;
  for (std::size_t i = 2; i + 2 < lon.size(); ++i) {
    const bool wrap = std::abs(lon[i + 1] - lon[i]) > 180 || std::abs(yaw[i + 1] - yaw[i]) > 180;
    if (!wrap) continue;
    ++wraps;
    for (std::size_t k = 0; k < r.ours.names.size(); ++k) {
      const std::string& n = r.ours.names[k];
      if (n == "longitude_deg" || n == "eulerAngle_deg_Yaw") continue;
      const auto& x = r.ours.columns[k];
      const double here = std::abs(x[i + 1] - x[i]);
      const double around = std::max(std::abs(x[i] - x[i - 1]), std::abs(x[i + 2] - x[i + 1]));
      // Columns that barely move (side force, aileron) show the integrator's noise at the solver
      // tolerance; a wrap bug moves a column by a good part of its range, far above this floor.
      double scale = 0.0;
      for (double v : x) scale = std::max(scale, std::abs(v));
      EXPECT_LE(here, 2.0 * around + 1e-6 * scale + 1e-9)
          << id << ": " << n << " jumps at t = " << r.ours.columns[0][i];
    }
  }
  EXPECT_EQ(wraps, expected_wraps) << id;
}

TEST(Wraps, PoleCircleCrossesTheDateLineSmoothly) {
  expect_smooth_through_wraps("atmos_15", 1);
}

TEST(Wraps, EquatorCircleCrossesDateLineAndYawWrapSmoothly) {
  expect_smooth_through_wraps("atmos_16", 3);
}

// No level-flight trim at 60 ft/s at sea level: one line naming the case file, the trim and the
// unknown that saturated.
TEST(Trim, ImpossibleTrimIsAClearError) {
  const std::string path = std::string(GNOMON_TEST_DIR) + "/data/no_trim_60fps.case";
  try {
    load_case(path);
    FAIL() << "expected CaseError";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("[trim]"), std::string::npos) << m;
    EXPECT_NE(m.find("saturated"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// The trim sets the initial pitch and feeds the control law: case 11 starts where sim_05 does.
TEST(Trim, CaseStartsFromTheTrim) {
  const simulator::Scenario c = load_case("atmos_11");
  EXPECT_NEAR(c.initial.euler_rad[1] * 180.0 / 3.14159265358979323846, 2.638926, 1e-5);
  ASSERT_TRUE(c.trim.has_value());
  EXPECT_EQ(c.trim->pitch_rad, c.initial.euler_rad[1]);
  EXPECT_GT(c.trim->iterations, 0);
}

}  // namespace
}  // namespace gnomon::runner
