// A vehicle file with a DAVE-ML control-law state flown through the whole runner with every
// integrator: the state is integrated with the rigid body (the implicit methods through the AD
// Jacobian), and a case [event] sets the vehicle parameter that commands it. Against the closed
// form of the lag x' = (u - x) / 2: x(t) = u + (x0 - u) exp(-t / 2), u = 0.5 until t = 2, 1
// after.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "tests/support/lag_vehicle.hpp"
#include "tests/support/methods.hpp"

namespace gnomon::runner {
namespace {
namespace fs = std::filesystem;

class VehicleFileRun : public ::testing::TestWithParam<solvers::Method> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gnomon_vehicle_file_run_" + std::to_string(::getpid()) +
                                        "_" + test::method_test_name(GetParam()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "lag.dml") << testing_support::kLagLaw;
    std::ofstream(dir_ / "lag.vehicle") << testing_support::kLagVehicle;
    std::ofstream(dir_ / "lag.case") << testing_support::lag_case(
        "a lag law on a falling sphere", "[event step]\ntime_s = 2\ncommand = 1\n");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

double expected(double t) {
  const double x2 = 0.5 * (1.0 - std::exp(-1.0));
  return t <= 2.0 ? 0.5 * (1.0 - std::exp(-t / 2.0))
                  : 1.0 + (x2 - 1.0) * std::exp(-(t - 2.0) / 2.0);
}

TEST_P(VehicleFileRun, ControlLawStateFollowsItsClosedForm) {
  simulator::Scenario c = load_case((dir_ / "lag.case").string());
  c.solver.method = GetParam();
  const std::size_t lag = nasa_columns().size();  // the vehicle's first extra column
  double worst = 0.0;
  std::size_t rows = 0;
  simulator::run(c, [&](std::span<const double> row) {
    ASSERT_GT(row.size(), lag);
    ++rows;
    worst = std::max(worst, std::abs(row[lag] - expected(row[0])));
  });
  EXPECT_EQ(rows, 41u);
  // The solvers' default tolerances are 1e-12 relative and 1e-10 absolute.
  EXPECT_LE(worst, 1e-7) << solvers::method_name(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Methods, VehicleFileRun, ::testing::ValuesIn(test::all_methods()),
                         [](const auto& p) { return test::method_test_name(p.param); });

}  // namespace
}  // namespace gnomon::runner
