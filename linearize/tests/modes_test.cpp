// Mode figures from their definitions, and the names given by structure on matrices with known
// eigenvalues.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "linearize/modes.hpp"

namespace gnomon::linearize {
namespace {

TEST(Modes, FiguresOfAnOscillatoryMode) {
  const Mode m = make_mode("x", {-1.0, 2.0});
  EXPECT_DOUBLE_EQ(m.frequency_rad_s, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(*m.damping, 1.0 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(*m.period_s, std::numbers::pi);
  EXPECT_DOUBLE_EQ(*m.time_to_half_or_double_s, std::log(2.0));
}

TEST(Modes, FiguresOfRealAndZeroModes) {
  const Mode unstable = make_mode("x", {0.5, 0.0});
  EXPECT_DOUBLE_EQ(*unstable.damping, -1.0);
  EXPECT_FALSE(unstable.period_s);
  EXPECT_DOUBLE_EQ(*unstable.time_to_half_or_double_s, 2.0 * std::log(2.0));
  const Mode zero = make_mode("x", {0.0, 0.0});
  EXPECT_FALSE(zero.damping);
  EXPECT_FALSE(zero.time_to_half_or_double_s);
}

// A 2x2 block with eigenvalues s +- i w.
void pair(Eigen::MatrixXd& a, int k, double s, double w) {
  a(k, k) = s;
  a(k, k + 1) = w;
  a(k + 1, k) = -w;
  a(k + 1, k + 1) = s;
}

LinearModel aircraft_model(double coupling) {
  LinearModel m;
  for (const char* n : {"u", "w", "q", "theta", "altitude", "v", "p", "r", "phi", "psi"}) {
    m.states.push_back({n, ""});
  }
  m.A = Eigen::MatrixXd::Zero(10, 10);
  pair(m.A, 0, -0.01, 0.07);  // phugoid
  pair(m.A, 2, -2.0, 3.0);    // short period
  m.A(4, 4) = -1e-4;          // height
  pair(m.A, 5, -0.3, 2.5);    // Dutch roll
  m.A(7, 7) = -0.02;          // spiral
  m.A(8, 8) = -3.0;           // roll subsidence
  m.A(9, 9) = 0.0;            // heading
  m.A(2, 6) = coupling;       // q from p
  m.A(6, 2) = coupling;       // p from q
  return m;
}

TEST(Modes, NamesByStructureWhenDecoupled) {
  const ModeAnalysis a = analyse_modes(aircraft_model(0.0), true);
  ASSERT_TRUE(a.decoupled);
  ASSERT_EQ(a.modes.size(), 7u);  // 3 longitudinal, 4 lateral
  const auto find = [&](const char* n) {
    for (const Mode& m : a.modes) {
      if (m.name == n) return m.eigenvalue;
    }
    ADD_FAILURE() << "no mode " << n;
    return std::complex<double>{};
  };
  EXPECT_EQ(find("short period"), std::complex<double>(-2.0, 3.0));
  EXPECT_EQ(find("phugoid"), std::complex<double>(-0.01, 0.07));
  EXPECT_EQ(find("height"), std::complex<double>(-1e-4, 0.0));
  EXPECT_EQ(find("Dutch roll"), std::complex<double>(-0.3, 2.5));
  EXPECT_EQ(find("roll subsidence"), std::complex<double>(-3.0, 0.0));
  EXPECT_EQ(find("spiral"), std::complex<double>(-0.02, 0.0));
  EXPECT_EQ(find("heading"), std::complex<double>(0.0, 0.0));
}

TEST(Modes, StrongCouplingIsNotSplit) {
  const ModeAnalysis a = analyse_modes(aircraft_model(1.0), true);
  EXPECT_TRUE(a.aircraft_split);
  EXPECT_FALSE(a.decoupled);
  EXPECT_GT(a.coupling_shift, kCouplingTolerance);
  for (const Mode& m : a.modes) EXPECT_EQ(m.name.rfind("mode (", 0), 0u) << m.name;
}

}  // namespace
}  // namespace gnomon::linearize
