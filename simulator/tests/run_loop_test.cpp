#include "simulator/run_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/methods.hpp"

namespace gnomon::events {
namespace {

using solvers::IntegratorOptions;
using solvers::Method;
using solvers::OdeSystem;

constexpr double kG = 9.81;

// y = [height, vertical velocity] under constant gravity.
OdeSystem falling_ball() {
  OdeSystem s;
  s.size = 2;
  s.rhs = [](double, std::span<const double> y, std::span<double> yd) {
    yd[0] = y[1];
    yd[1] = -kG;
    return 0;
  };
  return s;
}

// y = [position, velocity], no force: velocity steps are visible as kinks in position.
OdeSystem free_particle() {
  OdeSystem s;
  s.size = 2;
  s.rhs = [](double, std::span<const double> y, std::span<double> yd) {
    yd[0] = y[1];
    yd[1] = 0.0;
    return 0;
  };
  return s;
}

IntegratorOptions tight(Method m) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  return o;
}

struct Row {
  double t;
  std::vector<double> y;
  bool is_event;
};

Observer recorder(std::vector<Row>& rows) {
  return [&rows](double t, std::span<const double> y, bool ev) {
    rows.push_back({t, {y.begin(), y.end()}, ev});
  };
}

StateEvent floor_bounce(double restitution) {
  StateEvent e;
  e.name = "bounce";
  e.g = [](double, std::span<const double> y) { return y[0]; };
  e.direction = -1;
  e.apply = [restitution](EventContext& c) { c.y[1] = -restitution * c.y[1]; };
  return e;
}

class Bounce : public ::testing::TestWithParam<Method> {};

TEST_P(Bounce, MatchesAnalyticBounceTimes) {
  RunLoop loop(tight(GetParam()), falling_ball());
  const double e = 0.8;
  loop.add_state_event(floor_bounce(e));
  std::vector<Row> rows;
  const std::vector<double> y0{10.0, 0.0};
  const RunResult r = loop.run({0.0, 9.0, 0.5}, y0, recorder(rows));
  const double t1 = std::sqrt(2.0 * 10.0 / kG);
  std::vector<double> expected{t1};
  double v = kG * t1;
  for (int k = 1; k < 5; ++k) {
    v *= e;
    expected.push_back(expected.back() + 2.0 * v / kG);
  }
  ASSERT_EQ(r.log.size(), 5u);
  EXPECT_EQ(r.num_events, 5);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(r.log[k].name, "bounce");
    EXPECT_NEAR(r.log[k].t, expected[k], 1e-9) << "bounce " << k;
  }
  // Grid rows stay on the exact grid despite the restarts.
  std::vector<double> grid;
  for (const Row& row : rows)
    if (!row.is_event) grid.push_back(row.t);
  ASSERT_EQ(grid.size(), 19u);
  for (std::size_t k = 0; k < grid.size(); ++k) EXPECT_EQ(grid[k], 0.5 * static_cast<double>(k));
  EXPECT_GT(r.stats.steps, 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, Bounce, ::testing::Values(Method::cvode_bdf, Method::arkode_erk));

TEST(RunLoop, TimeEventOffGridKeepsOutputsOnGrid) {
  RunLoop loop(tight(Method::cvode_bdf), free_particle());
  loop.add_time_event({"kick", 0.123, [](EventContext& c) {
                         c.y[1] += 1.0;
                         c.note = "v +1";
                       }});
  std::vector<Row> rows;
  const std::vector<double> y0{0.0, 0.5};
  const RunResult r = loop.run({0.0, 1.0, 0.1}, y0, recorder(rows));
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_EQ(r.log[0].t, 0.123);
  EXPECT_EQ(r.log[0].note, "v +1");
  int k = 0;
  for (const Row& row : rows) {
    const double exact = 0.5 * row.t + std::max(0.0, row.t - 0.123);
    if (row.is_event) {
      EXPECT_EQ(row.t, 0.123);
      EXPECT_NEAR(row.y[0], 0.5 * 0.123, 1e-10);
      continue;
    }
    EXPECT_EQ(row.t, 0.1 * k) << k;  // t0 + k * dt by multiplication, bit for bit
    EXPECT_NEAR(row.y[0], exact, 1e-9) << row.t;
    ++k;
  }
  EXPECT_EQ(k, 11);  // 0, 0.1, ..., 1.0: t_end on the grid is included
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_FALSE(rows[1].is_event);
  EXPECT_TRUE(rows[2].is_event);
  EXPECT_DOUBLE_EQ(rows[2].y[1], 0.5);  // before the kick
  EXPECT_DOUBLE_EQ(rows[3].y[1], 1.5);  // after
  EXPECT_NEAR(r.y_final[0], 0.5 + 0.877, 1e-9);
  EXPECT_EQ(r.t_final, 1.0);
}

// A change at t holds from t on: the grid row at an event's own time shows the state after it.
TEST(RunLoop, GridRowAtAnEventTimeShowsTheStateAfterIt) {
  for (const Method m : {Method::cvode_bdf, Method::arkode_erk, Method::radau5}) {
    RunLoop loop(tight(m), free_particle());
    loop.add_time_event({"kick", 0.5, [](EventContext& c) { c.y[1] += 1.0; }});
    std::vector<Row> rows;
    const std::vector<double> y0{0.0, 0.5};
    loop.run({0.0, 1.0, 0.1}, y0, recorder(rows));
    int grid_rows_at_kick = 0;
    for (const Row& row : rows) {
      if (row.is_event || row.t != 0.5) continue;
      ++grid_rows_at_kick;
      EXPECT_DOUBLE_EQ(row.y[1], 1.5);
      EXPECT_NEAR(row.y[0], 0.25, 1e-10);
    }
    EXPECT_EQ(grid_rows_at_kick, 1);
  }
}

TEST(RunLoop, EventsCloseTogetherFireInTimeThenNameOrder) {
  RunLoop loop(tight(Method::cvode_bdf), free_particle());
  std::vector<std::string> order;
  auto mark = [&order](std::string tag, double dv) {
    return [&order, tag, dv](EventContext& c) {
      order.push_back(tag);
      c.y[1] += dv;
    };
  };
  loop.add_time_event({"b", 0.5, mark("b@0.5", 1.0)});
  loop.add_time_event({"a", 0.500001, mark("a@0.500001", 10.0)});
  loop.add_time_event({"z", 0.3, mark("z@0.3", 100.0)});
  loop.add_time_event({"y", 0.3, mark("y@0.3", 1000.0)});
  std::vector<Row> rows;
  const std::vector<double> y0{0.0, 0.0};
  const RunResult r = loop.run({0.0, 1.0, 0.25}, y0, recorder(rows));
  EXPECT_EQ(order, (std::vector<std::string>{"y@0.3", "z@0.3", "b@0.5", "a@0.500001"}));
  ASSERT_EQ(r.log.size(), 4u);
  EXPECT_EQ(r.log[2].t, 0.5);
  EXPECT_EQ(r.log[3].t, 0.500001);
  const double x = 1100.0 * 0.7 + 1.0 * 0.5 + 10.0 * (1.0 - 0.500001);
  EXPECT_NEAR(r.y_final[0], x, 1e-8 * x);
}

TEST(RunLoop, TimeEventAtARootIsHandledInTimeOrder) {
  RunLoop loop(tight(Method::cvode_bdf), falling_ball());
  const double t1 = std::sqrt(2.0 * 10.0 / kG);
  loop.add_state_event(floor_bounce(0.5));
  int kicks = 0;
  loop.add_time_event({"kick", t1, [&kicks](EventContext&) { ++kicks; }});
  loop.add_time_event({"before", t1 - 1e-6, [](EventContext&) {}});
  const std::vector<double> y0{10.0, 0.0};
  const RunResult r = loop.run({0.0, 2.0, 0.1}, y0, [](double, std::span<const double>, bool) {});
  ASSERT_EQ(r.log.size(), 3u);
  EXPECT_EQ(r.log[0].name, "before");
  EXPECT_EQ(kicks, 1);
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    EXPECT_GE(r.log[i].t, r.log[i - 1].t);
    EXPECT_NEAR(r.log[i].t, t1, 1e-9);
  }
  // Bounced exactly once: rising at half the impact speed.
  const double t = 2.0 - t1;
  const double v_up = 0.5 * kG * t1;
  EXPECT_NEAR(r.y_final[1], v_up - kG * t, 1e-8);
}

TEST(RunLoop, HandlerSchedulesALaterEvent) {
  RunLoop loop(tight(Method::cvode_bdf), free_particle());
  loop.add_time_event({"burnout", 0.2, [&loop](EventContext& c) {
                         c.y[1] += 1.0;
                         loop.schedule_time_event(
                             {"ignition", c.t + 0.35, [](EventContext& c2) { c2.y[1] += 2.0; }});
                       }});
  const std::vector<double> y0{0.0, 0.0};
  const RunResult r = loop.run({0.0, 1.0, 0.1}, y0, [](double, std::span<const double>, bool) {});
  ASSERT_EQ(r.log.size(), 2u);
  EXPECT_EQ(r.log[1].name, "ignition");
  EXPECT_DOUBLE_EQ(r.log[1].t, 0.55);
  EXPECT_NEAR(r.y_final[0], 1.0 * 0.8 + 2.0 * 0.45, 1e-9);
}

TEST(RunLoop, OnceEventFiresOnceAndBothDirectionEventDoesNotRetrigger) {
  RunLoop loop(tight(Method::cvode_bdf), falling_ball());
  StateEvent bounce = floor_bounce(0.8);
  bounce.direction = 0;  // both: the jump must not make it fire again on the way up
  loop.add_state_event(bounce);
  StateEvent half;
  half.name = "half-height";
  half.g = [](double, std::span<const double> y) { return y[0] - 5.0; };
  half.once = true;
  loop.add_state_event(half);
  const std::vector<double> y0{10.0, 0.0};
  const RunResult r = loop.run({0.0, 4.0, 0.5}, y0, [](double, std::span<const double>, bool) {});
  // 5 m crossed at sqrt(10/g) = 1.0096 s, then floor at 1.428 s and 3.713 s.
  ASSERT_EQ(r.log.size(), 3u);
  EXPECT_EQ(r.log[0].name, "half-height");
  EXPECT_EQ(r.log[1].name, "bounce");
  EXPECT_EQ(r.log[2].name, "bounce");
}

TEST(RunLoop, SolverFailureKeepsRowsObservedSoFar) {
  OdeSystem s = free_particle();
  s.rhs = [](double t, std::span<const double> y, std::span<double> yd) {
    yd[0] = y[1];
    yd[1] = t > 0.55 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    return 0;
  };
  IntegratorOptions o = tight(Method::cvode_bdf);
  // A linear solution lets CVODE take huge steps; keep them short so the failure comes soon
  // after 0.55 s and the rows before it must all have been delivered.
  o.max_step_s = 0.01;
  RunLoop loop(o, s);
  std::vector<Row> rows;
  const std::vector<double> y0{0.0, 1.0};
  try {
    loop.run({0.0, 1.0, 0.1}, y0, recorder(rows));
    FAIL() << "expected SolverError";
  } catch (const solvers::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("cvode-bdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
  }
  ASSERT_GE(rows.size(), 6u);
  EXPECT_EQ(rows[5].t, 0.5);
  EXPECT_NEAR(rows[5].y[0], 0.5, 1e-10);
}

// The output grid never reaches the integrator: a bouncing ball with a kick in between ends in
// the same state to the last bit, and its events fire at the same times, whether it keeps a row
// every 0.1 s, every 1 s, or (an interval beyond its end and an observer that drops all) none.
class OutputGrid : public ::testing::TestWithParam<Method> {};

TEST_P(OutputGrid, RowsKeptDoNotChangeTheStatesOrTheEventTimes) {
  auto fly = [this](double output_interval, bool keep) {
    RunLoop loop(tight(GetParam()), falling_ball());
    loop.add_state_event(floor_bounce(0.8));
    loop.add_time_event({"kick", 2.345, [](EventContext& c) { c.y[1] += 3.0; }});
    std::vector<Row> rows;
    const Observer drop = [](double, std::span<const double>, bool) {};
    const std::vector<double> y0{10.0, 0.0};
    const RunResult r = loop.run({0.0, 5.0, output_interval}, y0, keep ? recorder(rows) : drop);
    std::vector<double> times;
    for (const EventLogEntry& e : r.log) times.push_back(e.t);
    return std::make_pair(r.y_final, times);
  };
  const auto fine = fly(0.1, true);
  const auto coarse = fly(1.0, true);
  const auto none = fly(1e9, false);
  ASSERT_GE(fine.second.size(), 3u);  // two bounces and the kick at least
  EXPECT_EQ(fine.first, coarse.first);
  EXPECT_EQ(fine.first, none.first);
  EXPECT_EQ(fine.second, coarse.second);
  EXPECT_EQ(fine.second, none.second);
}

INSTANTIATE_TEST_SUITE_P(Methods, OutputGrid, ::testing::ValuesIn(test::all_methods()),
                         [](const auto& param_info) {
                           return test::method_test_name(param_info.param);
                         });

}  // namespace
}  // namespace gnomon::events
