// ARKODE-specific: the order of the default tables, tables by name and their errors. The
// contract every method keeps is in conformance_test.cpp.
#include <gtest/gtest.h>

// arkode_butcher.h uses FILE without including its header.
#include <cstdio>

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include <cmath>
#include <set>

#include "solvers/butcher_tables.hpp"
#include "solvers/integrator.hpp"
#include "solvers/tests/test_problems.hpp"

namespace gnomon::solvers {
namespace {

double fixed_step_error(Method m, double h) {
  IntegratorOptions o;
  o.method = m;
  o.fixed_step_s = h;
  // Tight, so the implicit stages are solved far below the truncation error.
  o.rtol = 1e-13;
  o.atol = 1e-15;
  auto integ = make_integrator(o, test::forced_decay());
  std::vector<double> y{1.0};
  integ->initialize(0.0, y);
  integ->set_stop_time(1.0);
  integ->advance(1.0, y);
  return std::abs(y[0] - test::forced_decay_exact(1.0));
}

void expect_order(Method m, double order, double h0) {
  const double e1 = fixed_step_error(m, h0);
  const double e2 = fixed_step_error(m, h0 / 2);
  const double e3 = fixed_step_error(m, h0 / 4);
  EXPECT_NEAR(std::log2(e1 / e2), order, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e3), order, 0.3) << e2 << " " << e3;
}

TEST(ArkodeOrder, ErkDefaultTableIsFifthOrder) {
  expect_order(Method::arkode_erk, 5.0, 0.1);
}

TEST(ArkodeOrder, EsdirkDefaultTableIsFifthOrder) {
  expect_order(Method::arkode_esdirk, 5.0, 0.1);
}

TEST(ArkodeOrder, ErkTableByName) {
  IntegratorOptions o;
  o.method = Method::arkode_erk;
  o.arkode.table = "ARKODE_HEUN_EULER_2_1_2";
  o.fixed_step_s = 0.01;
  auto integ = make_integrator(o, test::forced_decay());
  std::vector<double> y{1.0};
  integ->initialize(0.0, y);
  integ->advance(2.0, y);
  const double err = std::abs(y[0] - test::forced_decay_exact(2.0));
  // Second order at h = 0.01: far worse than the default table, far better than Euler.
  EXPECT_GT(err, 1e-7);
  EXPECT_LT(err, 1e-4);
}

// The names Gnomon checks --table against are every table ARKODE 6.4 has, each loading as the
// kind its list says.
TEST(ArkodeTables, TheListsNameEveryTableOfArkode) {
  std::set<int> erk, dirk;
  for (const auto& t : erk_table_names()) {
    erk.insert(t.id);
    ARKodeButcherTable b = ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(t.id));
    ASSERT_NE(b, nullptr) << t.name;
    ARKodeButcherTable_Free(b);
  }
  for (const auto& t : dirk_table_names()) {
    dirk.insert(t.id);
    ARKodeButcherTable b = ARKodeButcherTable_LoadDIRK(static_cast<ARKODE_DIRKTableID>(t.id));
    ASSERT_NE(b, nullptr) << t.name;
    ARKodeButcherTable_Free(b);
  }
  for (int id = ARKODE_MIN_ERK_NUM; id <= ARKODE_MAX_ERK_NUM; ++id)
    EXPECT_TRUE(erk.count(id)) << id;
  for (int id = ARKODE_MIN_DIRK_NUM; id <= ARKODE_MAX_DIRK_NUM; ++id) {
    EXPECT_TRUE(dirk.count(id)) << id;
  }
  EXPECT_EQ(erk.size(), erk_table_names().size()) << "an ERK table listed twice";
  EXPECT_EQ(dirk.size(), dirk_table_names().size()) << "a DIRK table listed twice";
  EXPECT_NE(
      find_butcher_table(butcher_tables_of(Method::erk_compensated), "ARKODE_FEHLBERG_13_7_8"),
      nullptr);
  EXPECT_EQ(find_butcher_table(butcher_tables_of(Method::arkode_esdirk), "ARKODE_FEHLBERG_13_7_8"),
            nullptr);
  EXPECT_TRUE(butcher_tables_of(Method::cvode_bdf).empty());
  EXPECT_TRUE(erk_table_has_embedding(
      *find_butcher_table(erk_table_names(), "ARKODE_DORMAND_PRINCE_7_4_5")));
  EXPECT_FALSE(
      erk_table_has_embedding(*find_butcher_table(erk_table_names(), "ARKODE_KNOTH_WOLKE_3_3")));
}

TEST(ArkodeErrors, UnknownTableIsOneLineWithHint) {
  IntegratorOptions o;
  o.method = Method::arkode_erk;
  o.arkode.table = "ARKODE_NO_SUCH_TABLE";
  ::testing::internal::CaptureStderr();
  try {
    make_integrator(o, test::forced_decay());
    FAIL();
  } catch (const SolverError& e) {
    // ARKODE's own loader by name would have printed "[ARKODE ERROR] ..." (butcher_tables.hpp).
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("arkode-erk: unknown explicit Butcher table 'ARKODE_NO_SUCH_TABLE'", 0), 0u)
        << msg;
    EXPECT_NE(msg.find("arkode_butcher_erk.h"), std::string::npos);
  }
  o.method = Method::arkode_esdirk;
  o.arkode.table = "ARKODE_DORMAND_PRINCE_7_4_5";  // explicit table given to the implicit method
  EXPECT_THROW(make_integrator(o, test::forced_decay()), SolverError);
}

}  // namespace
}  // namespace gnomon::solvers
