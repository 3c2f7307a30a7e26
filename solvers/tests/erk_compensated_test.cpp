// erk-compensated-specific: the tables' orders, the fixed-step grid and what compensated summation
// buys over ARKODE's ERKStep. The contract every method keeps is in conformance_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "solvers/integrator.hpp"
#include "solvers/tests/test_problems.hpp"

namespace gnomon::solvers {
namespace {

IntegratorOptions fixed(double h, const std::string& table = "") {
  IntegratorOptions o;
  o.method = Method::erk_compensated;
  o.fixed_step_s = h;
  o.arkode.table = table;
  return o;
}

double fixed_step_error(double h, const std::string& table) {
  auto integ = make_integrator(fixed(h, table), test::forced_decay());
  std::vector<double> y{1.0};
  integ->initialize(0.0, y);
  integ->set_stop_time(1.0);
  integ->advance(1.0, y);
  return std::abs(y[0] - test::forced_decay_exact(1.0));
}

void expect_order(const std::string& table, double order, double h0, double slack = 0.3) {
  const double e1 = fixed_step_error(h0, table);
  const double e2 = fixed_step_error(h0 / 2, table);
  EXPECT_NEAR(std::log2(e1 / e2), order, slack) << table << ": " << e1 << " " << e2;
}

TEST(ErkCompensatedOrder, TablesKeepTheirOrder) {
  expect_order("", 5.0, 0.1);  // Dormand-Prince
  // Between h = 0.25 and 0.125 the eighth order shows as 8.3 (at 0.125 and 0.0625 the error
  // meets the rounding): 0.5 still tells it from a seventh.
  expect_order("ARKODE_FEHLBERG_13_7_8", 8.0, 0.25, 0.5);
  expect_order("ARKODE_HEUN_EULER_2_1_2", 2.0, 0.01);
}

// A state of 6.4e6 (an Earth-centred position in metres) moving by 1.2e-4 a step: each addition
// rounds to the state's ulp (9.3e-10), in the same direction every step because the increment
// is the same. ARKODE's fixed step loses that each step; the compensation keeps it.
TEST(ErkCompensatedSummation, LongRunsDoNotAccumulateTheRounding) {
  constexpr double kStart = 6.4e6, kRate = 0.123456789, kStep = 1e-3, kEnd = 100.0;
  OdeSystem s;
  s.size = 1;
  s.rhs = [](double, std::span<const double>, std::span<double> f) {
    f[0] = kRate;
    return 0;
  };
  const auto error_of = [&](Method m) {
    IntegratorOptions o = fixed(kStep);
    o.method = m;
    auto integ = make_integrator(o, s);
    std::vector<double> y{kStart};
    integ->initialize(0.0, y);
    integ->set_stop_time(kEnd);
    integ->advance(kEnd, y);
    const long double exact = static_cast<long double>(kStart) +
                              static_cast<long double>(kRate) * static_cast<long double>(kEnd);
    return static_cast<double>(std::abs(static_cast<long double>(y[0]) - exact));
  };
  const double ulp = std::nextafter(kStart + kRate * kEnd, 1e300) - (kStart + kRate * kEnd);
  EXPECT_LE(error_of(Method::erk_compensated), ulp);
  // 1e5 steps: ARKODE's plain sums are off by thousands of ulps.
  EXPECT_GT(error_of(Method::arkode_erk), 1000.0 * ulp);
}

// Fixed steps lie on t0 + k h from the last (re)start, whatever the stop times: no drift from
// adding h again and again, and a stop between grid points is reached by a shortened step.
TEST(ErkCompensatedGrid, StepsLieOnTheGridAnchoredAtTheRestart) {
  auto integ = make_integrator(fixed(0.1), test::forced_decay());
  std::vector<double> y{1.0};
  integ->initialize(0.0, y);
  integ->set_stop_time(0.75);
  std::vector<double> times;
  for (int k = 0; k < 8; ++k) times.push_back(integ->step(y).t);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(times[k], (k + 1) * 0.1) << k;
  EXPECT_EQ(times[7], 0.75);
  // After a restart at the stop, the grid is 0.75 + k h.
  integ->reinitialize(0.75, y);
  integ->set_stop_time(2.0);
  EXPECT_EQ(integ->step(y).t, 0.75 + 0.1);
  EXPECT_EQ(integ->step(y).t, 0.75 + 2 * 0.1);
  // Without a restart, a later stop lets the steps return to the old grid.
  auto other = make_integrator(fixed(0.1), test::forced_decay());
  y = {1.0};
  other->initialize(0.0, y);
  other->set_stop_time(0.25);
  other->advance(0.25, y);
  other->set_stop_time(1.0);
  EXPECT_EQ(other->step(y).t, 3 * 0.1);
}

// Without an embedding there is no error estimate: such a table takes a fixed step only.
TEST(ErkCompensatedErrors, ATableWithoutEmbeddingNeedsAFixedStep) {
  IntegratorOptions o = fixed(0.01, "ARKODE_KNOTH_WOLKE_3_3");
  EXPECT_NO_THROW(make_integrator(o, test::forced_decay()));
  o.fixed_step_s = 0.0;
  try {
    make_integrator(o, test::forced_decay());
    FAIL();
  } catch (const SolverError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("erk-compensated: table 'ARKODE_KNOTH_WOLKE_3_3' has no "
                                          "embedded method for an adaptive step",
                                          0),
              0u)
        << e.what();
  }
}

TEST(ErkCompensatedErrors, UnknownTableIsOneLineWithHint) {
  try {
    make_integrator(fixed(0.1, "ARKODE_NO_SUCH_TABLE"), test::forced_decay());
    FAIL();
  } catch (const SolverError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(
        msg.rfind("erk-compensated: unknown explicit Butcher table 'ARKODE_NO_SUCH_TABLE'", 0), 0u)
        << msg;
    EXPECT_NE(msg.find("arkode_butcher_erk.h"), std::string::npos);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace gnomon::solvers
