// The metric on small tables whose answer is known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "validation/compare.hpp"

namespace gnomon::validation {
namespace {

using Curve = std::function<double(double)>;

// Samples each named curve at t = 0, dt, ... up to t_end (plus a per-sample time jitter).
Table make_table(const std::string& source, double dt, double t_end,
                 const std::vector<std::pair<std::string, Curve>>& curves, double jitter = 0.0) {
  Table t;
  t.source = source;
  t.names.push_back("time");
  t.columns.emplace_back();
  for (const auto& [name, f] : curves) {
    t.names.push_back(name);
    t.columns.emplace_back();
  }
  const auto n = static_cast<int>(std::floor(t_end / dt + 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double time = i * dt + (i > 0 ? jitter : 0.0);
    t.columns[0].push_back(time);
    for (std::size_t c = 0; c < curves.size(); ++c)
      t.columns[c + 1].push_back(curves[c].second(time));
  }
  return t;
}

Curve constant(double v) {
  return [v](double) { return v; };
}

const ColumnResult& column(const Report& r, const std::string& name) {
  for (const auto& c : r.columns) {
    if (c.column == name) return c;
  }
  throw std::runtime_error("column not in report: " + name);
}

TEST(Compare, OffsetByHalfTheSpreadGivesHalf) {
  std::vector<Table> parts;
  for (double off : {-10.0, 0.0, 10.0}) {
    parts.push_back(make_table("p", 0.1, 5.0, {{"altitudeMsl_ft", [off](double t) {
                                                  return 1000.0 - 16.0 * t * t + off;
                                                }}}));
  }
  const Table ours = make_table(
      "gnomon", 0.1, 5.0, {{"altitudeMsl_ft", [](double t) { return 1010.0 - 16.0 * t * t; }}});
  const Report r = compare("synthetic", ours, parts);
  ASSERT_EQ(r.columns.size(), 1u);
  const auto& c = r.columns[0];
  EXPECT_NEAR(c.r, 0.5, 1e-9);
  EXPECT_NEAR(c.max_error, 10.0, 1e-9);
  EXPECT_NEAR(c.max_spread, 20.0, 1e-9);
  EXPECT_EQ(c.participants, 3);
  EXPECT_TRUE(c.key);
  EXPECT_NEAR(r.t_end, 5.0, 1e-12);
  EXPECT_TRUE(r.inside());
  EXPECT_NEAR(r.max_key_r(), 0.5, 1e-9);
}

TEST(Compare, OutsideWhenBeyondTheSpread) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"latitude_deg", constant(1.0)}}),
                           make_table("b", 0.1, 1.0, {{"latitude_deg", constant(1.1)}})};
  const Table ours = make_table("gnomon", 0.1, 1.0, {{"latitude_deg", constant(1.3)}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_NEAR(column(r, "latitude_deg").r, 2.5, 1e-9);  // |1.3 - 1.05| / 0.1
  EXPECT_FALSE(r.inside());
}

TEST(Compare, CrossingCurvesKeepTheRunningMaximumSpread) {
  // Spread |3 - 2t| is 0 at t = 1.5; the envelope stays at its earlier width 3.
  std::vector<Table> parts{
      make_table("a", 0.1, 3.0, {{"feVelocity_ft_s_X", [](double t) { return t; }}}),
      make_table("b", 0.1, 3.0, {{"feVelocity_ft_s_X", [](double t) { return 3.0 - t; }}})};
  const Table ours = make_table("gnomon", 0.1, 3.0, {{"feVelocity_ft_s_X", constant(2.25)}});
  const Report report = compare("synthetic", ours, parts);
  const auto& c = column(report, "feVelocity_ft_s_X");
  EXPECT_NEAR(c.r, 0.25, 1e-9);
  EXPECT_NEAR(c.max_spread, 3.0, 1e-9);
}

TEST(Compare, RunningMaximumDoesNotLookAhead) {
  // Before t = 1 the participants agree, so the floor (1e-3 ft) is the envelope there.
  std::vector<Table> parts{
      make_table("a", 0.1, 2.0, {{"altitudeMsl_ft", constant(0.0)}}),
      make_table("b", 0.1, 2.0,
                 {{"altitudeMsl_ft", [](double t) { return t < 0.95 ? 0.0 : 10.0; }}})};
  const Table ours = make_table("gnomon", 0.1, 2.0, {{"altitudeMsl_ft", constant(0.01)}});
  const Report report = compare("synthetic", ours, parts);
  const auto& c = column(report, "altitudeMsl_ft");
  EXPECT_NEAR(c.r, 10.0, 1e-6);  // 0.01 ft / 1e-3 ft
  EXPECT_NEAR(c.t_worst, 0.0, 1e-12);
}

TEST(Compare, LongitudeWrapsAt180) {
  // Unwrapped against the first: 179.95, 180.05, 179.99 -> median 179.99, spread 0.1.
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"longitude_deg", constant(179.95)}}),
                           make_table("b", 0.1, 1.0, {{"longitude_deg", constant(-179.95)}}),
                           make_table("c", 0.1, 1.0, {{"longitude_deg", constant(179.99)}})};
  const Table ours = make_table("gnomon", 0.1, 1.0, {{"longitude_deg", constant(-179.96)}});
  const Report report = compare("synthetic", ours, parts);
  const auto& c = column(report, "longitude_deg");
  EXPECT_NEAR(c.max_spread, 0.1, 1e-9);
  EXPECT_NEAR(c.max_error, 0.05, 1e-9);
  EXPECT_NEAR(c.r, 0.5, 1e-6);
}

TEST(Compare, YawAndRollWrapButPitchDoesNot) {
  std::vector<Table> parts;
  for (double v : {179.0, -179.0}) {
    parts.push_back(make_table("p", 0.1, 1.0,
                               {{"eulerAngle_deg_Yaw", constant(v)},
                                {"eulerAngle_deg_Roll", constant(v)},
                                {"eulerAngle_deg_Pitch", constant(v / 2.0)}}));
  }
  const Table ours = make_table("gnomon", 0.1, 1.0,
                                {{"eulerAngle_deg_Yaw", constant(180.0)},
                                 {"eulerAngle_deg_Roll", constant(-180.0)},
                                 {"eulerAngle_deg_Pitch", constant(0.0)}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_NEAR(column(r, "eulerAngle_deg_Yaw").max_spread, 2.0, 1e-9);
  EXPECT_NEAR(column(r, "eulerAngle_deg_Yaw").r, 0.0, 1e-9);
  EXPECT_NEAR(column(r, "eulerAngle_deg_Roll").r, 0.0, 1e-9);
  EXPECT_NEAR(column(r, "eulerAngle_deg_Pitch").max_spread, 179.0, 1e-9);
}

TEST(Compare, EvenCountMedianIsMeanOfMiddleTwo) {
  std::vector<Table> parts;
  for (double v : {0.0, 1.0, 3.0, 10.0}) {
    parts.push_back(make_table("p", 0.1, 1.0, {{"altitudeMsl_ft", constant(v)}}));
  }
  const auto at = [&](double ours_value) {
    return column(
        compare("s", make_table("gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(ours_value)}}),
                parts),
        "altitudeMsl_ft");
  };
  EXPECT_NEAR(at(2.0).r, 0.0, 1e-12);  // median (1 + 3) / 2
  EXPECT_NEAR(at(7.0).r, 0.5, 1e-12);  // 5 / spread 10
  EXPECT_NEAR(at(-3.0).r, 0.5, 1e-12);
}

TEST(Compare, ResamplesJitteredAndFineParticipants) {
  // Linear curves, so interpolation is exact; jitter below 1e-6 s snaps, above it interpolates.
  const Curve line_a = [](double t) { return 100.0 + 3.0 * t; };
  const Curve line_b = [](double t) { return 104.0 + 3.0 * t; };
  std::vector<Table> parts{make_table("fine", 0.01, 2.0, {{"mach", line_a}}, 9e-7),
                           make_table("float32", 0.1, 2.0, {{"mach", line_b}}, -6e-6)};
  // Our rows fall between grid points, so we are interpolated too and the report says so.
  const Table ours =
      make_table("gnomon", 0.05, 2.0, {{"mach", [](double t) { return 103.0 + 3.0 * t; }}}, 1e-3);
  const Report r = compare("synthetic", ours, parts);
  const auto& c = column(r, "mach");
  EXPECT_FALSE(c.key);
  EXPECT_NEAR(c.max_spread, 4.0, 1e-6);
  // Snapping the 9e-7 s jitter of the fine file moves its value by 3 * 9e-7.
  EXPECT_NEAR(c.r, 0.25, 1e-5);  // |103 - 102| / 4
  // The float32 file ends 6e-6 s short of 2.0 s and still covers the last grid point.
  EXPECT_NEAR(r.t_end, 2.0, 1e-12);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("ours interpolated") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Compare, StopsAtParticipantsCommonEndAndOption) {
  std::vector<Table> parts{
      make_table("short", 0.1, 20.0, {{"altitudeMsl_ft", constant(0.0)}}),
      make_table("long", 0.1, 30.0,
                 {{"altitudeMsl_ft", [](double t) { return t <= 20.0 ? 2.0 : 100.0; }}})};
  const Table ours = make_table(
      "gnomon", 0.1, 25.0, {{"altitudeMsl_ft", [](double t) { return t < 20.05 ? 1.0 : 1e6; }}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_NEAR(r.t_end, 20.0, 1e-12);
  EXPECT_NEAR(column(r, "altitudeMsl_ft").r, 0.0, 1e-12);

  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.verdict(), Verdict::inside);

  CompareOptions opt;
  opt.t_end = 10.0;
  EXPECT_NEAR(compare("synthetic", ours, parts, opt).t_end, 10.0, 1e-12);
}

TEST(Compare, ARunThatEndsEarlyIsIncompleteNotInside) {
  // Ours is the median wherever it exists, so every point it has would score r = 0.
  std::vector<Table> parts{make_table("a", 0.1, 20.0, {{"altitudeMsl_ft", constant(0.0)}}),
                           make_table("b", 0.1, 30.0, {{"altitudeMsl_ft", constant(2.0)}})};
  const Table ours = make_table("gnomon", 0.1, 4.9, {{"altitudeMsl_ft", constant(1.0)}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_NEAR(r.t_end, 20.0, 1e-12);  // the participants' common end, not ours
  EXPECT_NEAR(r.ours_end, 4.9, 1e-12);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.verdict(), Verdict::incomplete);
  EXPECT_FALSE(r.inside());
  EXPECT_FALSE(r.r_w_goal_met());
  EXPECT_NEAR(column(r, "altitudeMsl_ft").r, 0.0, 1e-12);
  // 50 of the 201 grid points are ours (0 to 4.9 s); the other 151 count as outside.
  EXPECT_NEAR(column(r, "altitudeMsl_ft").inside_fraction, 50.0 / 201.0, 1e-12);
  EXPECT_EQ(verdict_text(r), "INCOMPLETE (ends at t = 4.9 s of 20 s)");
  std::ostringstream out;
  print_report(out, r);
  EXPECT_NE(out.str().find("\nsynthetic: INCOMPLETE (ends at t = 4.9 s of 20 s)\n"),
            std::string::npos)
      << out.str();

  // Ending a hair (float jitter) before the common end is complete.
  Table almost = make_table("gnomon", 0.1, 20.0, {{"altitudeMsl_ft", constant(1.0)}});
  almost.columns[0].back() -= 5e-6;
  EXPECT_EQ(compare("synthetic", almost, parts).verdict(), Verdict::inside);

  // A trajectory that starts late is incomplete too.
  Table late = make_table("gnomon", 0.1, 20.0, {{"altitudeMsl_ft", constant(1.0)}});
  for (auto& col : late.columns) col.erase(col.begin(), col.begin() + 20);
  const Report rl = compare("synthetic", late, parts);
  EXPECT_EQ(rl.verdict(), Verdict::incomplete);
  EXPECT_EQ(verdict_text(rl), "INCOMPLETE (starts at t = 2 s, not 0)");
}

TEST(Compare, WindowedRatioForgetsATransientMoreThanFiveSecondsBack) {
  // a = 0; b = 1 except 10 from t = 1.0 to 2.0 s. Median b / 2, spread b. Ours is the median
  // until 6.9 s and 1.7 from 7.0 s: error 1.2 against the median 0.5.
  const Curve b = [](double t) { return t > 0.95 && t < 2.05 ? 10.0 : 1.0; };
  std::vector<Table> parts{make_table("a", 0.1, 20.0, {{"feVelocity_ft_s_X", constant(0.0)}}),
                           make_table("b", 0.1, 20.0, {{"feVelocity_ft_s_X", b}})};
  const Table ours =
      make_table("gnomon", 0.1, 20.0,
                 {{"feVelocity_ft_s_X", [&b](double t) { return t < 6.95 ? b(t) / 2.0 : 1.7; }}});
  const Report r = compare("synthetic", ours, parts);
  const auto& c = column(r, "feVelocity_ft_s_X");
  // r: the running maximum keeps the transient's 10 for the rest of the run.
  EXPECT_NEAR(c.r, 0.12, 1e-12);
  EXPECT_NEAR(c.t_worst, 7.0, 1e-12);
  // r_w: at 7.0 s the window [2.0, 12.0] still holds the 10; from 7.1 s the widest spread is 1.
  EXPECT_NEAR(c.r_w, 1.2, 1e-12);
  EXPECT_NEAR(c.t_worst_w, 7.1, 1e-12);
  EXPECT_EQ(r.verdict(), Verdict::inside);  // the verdict stays on r
  EXPECT_FALSE(r.r_w_goal_met());
  ASSERT_NE(r.worst_key_r_w(), nullptr);
  EXPECT_EQ(r.worst_key_r_w()->column, "feVelocity_ft_s_X");
  // Inside [0, b] up to 6.9 s (70 points); 1.7 > 1 from 7.0 s to 20 s (131 points) is outside.
  EXPECT_NEAR(c.inside_fraction, 70.0 / 201.0, 1e-12);
}

TEST(Compare, WindowedRatioLooksFiveSecondsAhead) {
  // b = 1 except 10 from 15.0 to 16.0 s; ours is the median b / 2 except 1.7 (1.2 off) at one
  // grid time.
  const Curve b = [](double t) { return t > 14.95 && t < 16.05 ? 10.0 : 1.0; };
  std::vector<Table> parts{make_table("a", 0.1, 20.0, {{"altitudeMsl_ft", constant(0.0)}}),
                           make_table("b", 0.1, 20.0, {{"altitudeMsl_ft", b}})};
  const auto spike_at = [&](double t_spike) {
    const Table ours =
        make_table("gnomon", 0.1, 20.0, {{"altitudeMsl_ft", [&b, t_spike](double t) {
                                            return std::abs(t - t_spike) < 0.05 ? 1.7 : b(t) / 2.0;
                                          }}});
    return column(compare("synthetic", ours, parts), "altitudeMsl_ft");
  };
  // At 10.0 s the window [5.0, 15.0] reaches the 10 that r has not seen yet.
  EXPECT_NEAR(spike_at(10.0).r, 1.2, 1e-12);
  EXPECT_NEAR(spike_at(10.0).r_w, 0.12, 1e-12);
  // At 9.9 s it does not.
  EXPECT_NEAR(spike_at(9.9).r_w, 1.2, 1e-12);
  EXPECT_NEAR(spike_at(9.9).t_worst_w, 9.9, 1e-12);
  // One of 201 points is outside [0, b].
  EXPECT_NEAR(spike_at(10.0).inside_fraction, 200.0 / 201.0, 1e-12);
}

TEST(Compare, WindowedRatioAndInsideFractionUseTheFloor) {
  // The participants agree exactly: the band is the floor, 1e-3 ft, centred on them.
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(100.0)}}),
                           make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(100.0)}})};
  // 4e-4 ft off for t < 0.45 s (5 points), 6e-4 ft off after (6 points).
  const Table ours =
      make_table("gnomon", 0.1, 1.0,
                 {{"altitudeMsl_ft", [](double t) { return t < 0.45 ? 100.0004 : 99.9994; }}});
  const Report report = compare("synthetic", ours, parts);
  const auto& c = column(report, "altitudeMsl_ft");
  EXPECT_NEAR(c.r, 0.6, 1e-9);    // 6e-4 / 1e-3
  EXPECT_NEAR(c.r_w, 0.6, 1e-9);  // the same floor
  // Within +-5e-4 ft of 100: the first five points.
  EXPECT_NEAR(c.inside_fraction, 5.0 / 11.0, 1e-12);
}

TEST(Compare, InsideFractionCountsPointsWithinMinMax) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"mach", constant(0.0)}}),
                           make_table("b", 0.1, 1.0, {{"mach", constant(2.0)}}),
                           make_table("c", 0.1, 1.0, {{"mach", constant(0.5)}})};
  // 0, 0.5, 2 -> [0, 2]. Ours 1.9 for t < 0.35 s (4 points), 2.1 after (7 points).
  const Table ours =
      make_table("gnomon", 0.1, 1.0, {{"mach", [](double t) { return t < 0.35 ? 1.9 : 2.1; }}});
  const Report report = compare("synthetic", ours, parts);
  const auto& c = column(report, "mach");
  EXPECT_NEAR(c.inside_fraction, 4.0 / 11.0, 1e-12);
  EXPECT_NEAR(c.r, 1.6 / 2.0, 1e-12);  // |2.1 - median 0.5| / spread 2
}

TEST(Compare, InsideFractionUnwrapsAngles) {
  // Unwrapped: 179.95 and 180.05. -179.99 is 180.01, inside; 179.9 is outside.
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"longitude_deg", constant(179.95)}}),
                           make_table("b", 0.1, 1.0, {{"longitude_deg", constant(-179.95)}})};
  const auto fraction = [&](double ours_value) {
    return column(compare("s", make_table("g", 0.1, 1.0, {{"longitude_deg", constant(ours_value)}}),
                          parts),
                  "longitude_deg")
        .inside_fraction;
  };
  EXPECT_NEAR(fraction(-179.99), 1.0, 1e-12);
  EXPECT_NEAR(fraction(179.9), 0.0, 1e-12);
}

TEST(Compare, SummaryOfNonKeyAndSingleParticipantColumns) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0,
                                      {{"altitudeMsl_ft", constant(0.0)},
                                       {"eiPosition_ft_X", constant(0.0)},
                                       {"eiPosition_ft_Y", constant(0.0)},
                                       {"gePosition_ft_X", constant(0.0)}}),
                           make_table("b", 0.1, 1.0,
                                      {{"altitudeMsl_ft", constant(1.0)},
                                       {"eiPosition_ft_X", constant(1.0)},
                                       {"eiPosition_ft_Y", constant(1.0)}})};
  const Table ours = make_table("gnomon", 0.1, 1.0,
                                {{"altitudeMsl_ft", constant(0.7)},
                                 {"eiPosition_ft_X", constant(3.0)},
                                 {"eiPosition_ft_Y", constant(1.0)},
                                 {"gePosition_ft_X", constant(5.0)}});
  const Report r = compare("atmos_xx", ours, parts);
  const auto over = r.non_key_over_one();
  ASSERT_EQ(over.size(), 1u);
  EXPECT_EQ(over[0]->column, "eiPosition_ft_X");  // 2.5; eiPosition_ft_Y is 0.5
  const auto single = r.not_judged();
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0]->column, "gePosition_ft_X");  // r = 5 / 1e-3, but one participant
  EXPECT_TRUE(r.r_w_goal_met());                    // altitude r_w = 0.2 / 1
  std::ostringstream out;
  print_report(out, r);
  const std::string s = out.str();
  EXPECT_NE(s.find("summary: max key r = 0.2 on altitudeMsl_ft at t = 0.0 s\n"), std::string::npos)
      << s;
  EXPECT_NE(s.find("summary: max key r_w = 0.2 on altitudeMsl_ft at t = 0.0 s; goal r_w <= 1 on "
                   "every key column: met\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("summary: lowest key inside fraction = 1.000 on altitudeMsl_ft\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("summary: non-key columns with r > 1: 1 (eiPosition_ft_X 2.5)\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("summary: not judged (one participant): gePosition_ft_X\n"), std::string::npos)
      << s;
}

TEST(Compare, OnlyParticipantsWithTheColumnContribute) {
  std::vector<Table> parts{
      make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}, {"mach", constant(0.5)}}),
      make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(2.0)}}),
      make_table("c", 0.1, 1.0, {{"altitudeMsl_ft", constant(4.0)}, {"mach", constant(0.7)}})};
  const Table ours =
      make_table("gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(2.0)}, {"mach", constant(0.65)}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_EQ(column(r, "altitudeMsl_ft").participants, 3);
  EXPECT_EQ(column(r, "mach").participants, 2);
  EXPECT_NEAR(column(r, "mach").r, 0.25, 1e-9);  // median 0.6, spread 0.2
}

TEST(Compare, SingleParticipantKeyColumnIsReportedButNotJudged) {
  std::vector<Table> parts{
      make_table("a", 0.1, 1.0,
                 {{"altitudeMsl_ft", constant(0.0)}, {"latitude_deg", constant(1.0)}}),
      make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(1.0)}})};
  const Table ours = make_table(
      "gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.75)}, {"latitude_deg", constant(2.0)}});
  const Report r = compare("synthetic", ours, parts);
  const auto& lat = column(r, "latitude_deg");
  EXPECT_EQ(lat.participants, 1);
  EXPECT_NEAR(lat.r, 1.0 / 1e-9, 1.0);  // floor-dominated
  EXPECT_FALSE(r.judged(lat));
  EXPECT_TRUE(r.inside());
  EXPECT_NEAR(r.max_key_r(), 0.25, 1e-12);
  std::ostringstream out;
  print_report(out, r);
  EXPECT_NE(out.str().find("key (single participant)"), std::string::npos);

  // With nothing judged, nothing is shown to be inside.
  const Report only_single = compare("synthetic", ours, {parts[0]});
  EXPECT_FALSE(only_single.inside());
  EXPECT_TRUE(std::isnan(only_single.max_key_r()));
}

TEST(Compare, MissingKeyColumnInOursFails) {
  std::vector<Table> parts{
      make_table("a", 0.1, 1.0,
                 {{"altitudeMsl_ft", constant(0.0)}, {"latitude_deg", constant(0.0)}}),
      make_table("b", 0.1, 1.0,
                 {{"altitudeMsl_ft", constant(1.0)}, {"latitude_deg", constant(0.0)}})};
  const Table ours = make_table("gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.5)}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_TRUE(std::isinf(column(r, "latitude_deg").r));
  EXPECT_FALSE(r.inside());
}

TEST(Compare, NonFiniteOursIsOutside) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}}),
                           make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(1.0)}})};
  const Table ours =
      make_table("gnomon", 0.1, 1.0,
                 {{"altitudeMsl_ft", [](double t) { return t > 0.5 ? std::nan("") : 0.5; }}});
  const Report r = compare("synthetic", ours, parts);
  EXPECT_TRUE(std::isinf(column(r, "altitudeMsl_ft").r));
  EXPECT_NEAR(column(r, "altitudeMsl_ft").t_worst, 0.6, 1e-12);
  EXPECT_FALSE(r.inside());
}

TEST(Compare, RejectsTablesWithoutIncreasingTime) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}})};
  Table no_time;
  no_time.source = "gnomon";
  no_time.names = {"altitudeMsl_ft"};
  no_time.columns = {{1.0}};
  EXPECT_THROW(compare("s", no_time, parts), ValidationError);
  Table backwards = make_table("gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}});
  backwards.columns[0][3] = backwards.columns[0][2] - 0.01;
  try {
    compare("s", backwards, parts);
    FAIL() << "expected ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("gnomon: time decreases at data row 4"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(compare("s", parts[0], {}), ValidationError);
}

TEST(Compare, RepeatedTimeRowIsAccepted) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}}),
                           make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(1.0)}})};
  Table ours = make_table("gnomon", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.5)}});
  ours.columns[0].insert(ours.columns[0].begin() + 5, ours.columns[0][5]);
  ours.columns[1].insert(ours.columns[1].begin() + 5, 0.5);
  EXPECT_NEAR(column(compare("s", ours, parts), "altitudeMsl_ft").r, 0.0, 1e-12);
}

TEST(PrintReport, TableAndVerdict) {
  std::vector<Table> parts{make_table("a", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.0)}}),
                           make_table("b", 0.1, 1.0, {{"altitudeMsl_ft", constant(1.0)}})};
  std::ostringstream in_out, out_out;
  print_report(
      in_out,
      compare("atmos_xx", make_table("g", 0.1, 1.0, {{"altitudeMsl_ft", constant(0.7)}}), parts));
  print_report(
      out_out,
      compare("atmos_xx", make_table("g", 0.1, 1.0, {{"altitudeMsl_ft", constant(3.0)}}), parts));
  EXPECT_NE(in_out.str().find("altitudeMsl_ft"), std::string::npos);
  EXPECT_NE(in_out.str().find("atmos_xx: INSIDE the envelope (max key r = 0.2 on altitudeMsl_ft)"),
            std::string::npos)
      << in_out.str();
  EXPECT_NE(
      out_out.str().find("atmos_xx: OUTSIDE the envelope (max key r = 2.5 on altitudeMsl_ft)"),
      std::string::npos)
      << out_out.str();
}

}  // namespace
}  // namespace gnomon::validation

namespace gnomon::validation {
namespace {

TEST(PrintReport, ARatioNearOneIsNeverShownAsOne) {
  EXPECT_EQ(ratio_text(0.734), "0.734");
  EXPECT_EQ(ratio_text(1.0), "1");
  EXPECT_EQ(ratio_text(1.0004), "1.0004");
  EXPECT_EQ(ratio_text(0.99996), "0.99996");
  EXPECT_EQ(ratio_text(1.00000086), "1.00000086");
  EXPECT_EQ(ratio_text(1.17), "1.17");
}

}  // namespace
}  // namespace gnomon::validation
