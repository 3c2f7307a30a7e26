// Dryden turbulence as the run loop integrates it: the forming filters (models/environment/
// turbulence.hpp) driven by the held noise that events/piecewise_noise.hpp changes at every
// sample time, integrated by a SUNDIALS method between the samples. Over many seeds the gust
// standard deviation must be sigma (to 5 %) and the one-sided spectrum the Dryden spectrum (to
// 10 %, Welch-averaged, over the decade of frequency centred on the break frequency V / L).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <vector>

#include "models/environment/turbulence.hpp"
#include "simulator/piecewise_noise.hpp"
#include "simulator/run_loop.hpp"

namespace gnomon::environment {
namespace {

constexpr double kSigma = 2.0;       // m/s
constexpr double kScale = 10.0;      // m, all three components
constexpr double kAirspeed = 100.0;  // m/s: break frequency a = V / L = 10 rad/s
constexpr double kSample = 0.01;     // s: a dt = 0.1 (the held noise costs 0.08 % of variance)
constexpr double kOutput = 0.01;     // s: Nyquist 314 rad/s, far above the decade tested
constexpr double kDuration = 100.0;  // s per seed: 1000 filter time constants
constexpr int kSeeds = 24;

// The gust time series (u, v, w) of one run.
std::vector<Vec3<double>> simulate(std::uint64_t seed, double duration_s = kDuration) {
  Turbulence c;
  c.model = TurbulenceModel::dryden;
  c.sigma_m_s = kSigma;
  c.scale_length_m = kScale;
  c.sample_interval_s = kSample;
  c.seed = seed;
  const DrydenParameters<double> p = dryden_parameters(c, 1000.0);

  solvers::OdeSystem sys;
  sys.size = kTurbulenceStates;
  sys.rhs = [p](double, std::span<const double> x, std::span<double> xdot) {
    dryden_derivatives(p, kAirspeed, x, xdot);
    return 0;
  };
  solvers::IntegratorOptions o;
  o.method = solvers::Method::arkode_erk;
  o.rtol = 1e-9;
  o.atol = 1e-12;
  events::RunLoop loop(o, sys);
  events::PiecewiseNoise noise;
  noise.name = "turbulence_sample";
  noise.interval_s = kSample;
  noise.offset = kGustNoise;
  noise.count = 3;
  noise.sample = [c](std::uint64_t k, std::span<double> out) { dryden_noise_sample(c, k, out); };
  events::add_piecewise_noise(loop, noise);

  const auto x0 = dryden_initial_states(c);
  std::vector<Vec3<double>> out;
  events::RunOptions ro;
  ro.t_end = duration_s;
  ro.output_interval = kOutput;
  loop.run(ro, std::vector<double>(x0.begin(), x0.end()),
           [&](double, std::span<const double> y, bool is_event) {
             if (!is_event) out.push_back(dryden_gust_body(p, y));
           });
  return out;
}

// The Dryden one-sided spectra in rad/s (MIL-F-8785C, temporal form).
double dryden_longitudinal(double w) {
  const double x = kScale * w / kAirspeed;
  return kSigma * kSigma * 2.0 * kScale / (std::numbers::pi * kAirspeed) / (1.0 + x * x);
}
double dryden_lateral(double w) {
  const double x = kScale * w / kAirspeed;
  return kSigma * kSigma * kScale / (std::numbers::pi * kAirspeed) * (1.0 + 3.0 * x * x) /
         ((1.0 + x * x) * (1.0 + x * x));
}

class TurbulenceStatistics : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::vector<std::vector<Vec3<double>>>();
    for (int s = 0; s < kSeeds; ++s) runs_->push_back(simulate(1000 + s));
  }
  static void TearDownTestSuite() {
    delete runs_;
    runs_ = nullptr;
  }
  static std::vector<std::vector<Vec3<double>>>* runs_;
};
std::vector<std::vector<Vec3<double>>>* TurbulenceStatistics::runs_ = nullptr;

TEST_F(TurbulenceStatistics, StandardDeviationIsSigma) {
  for (int k = 0; k < 3; ++k) {
    double sum2 = 0.0, sum = 0.0;
    std::size_t n = 0;
    for (const auto& run : *runs_) {
      for (const auto& g : run) {
        sum += g(k);
        sum2 += g(k) * g(k);
        ++n;
      }
    }
    const double mean = sum / static_cast<double>(n);
    const double sd = std::sqrt(sum2 / static_cast<double>(n) - mean * mean);
    SCOPED_TRACE(k);
    // 24 000 filter time constants of data: the estimate's own scatter is about 0.5 %.
    EXPECT_NEAR(sd / kSigma, 1.0, 0.05);
    EXPECT_NEAR(mean / kSigma, 0.0, 0.05);
  }
}

// Welch: Hann-windowed segments of 512 samples, half overlapping, periodograms averaged over
// every segment of every run, then over the DFT bins inside each quarter decade of the decade
// [a / sqrt(10), a sqrt(10)]; the model spectrum is averaged over the same bins.
TEST_F(TurbulenceStatistics, SpectrumIsDrydenOverADecadeAroundTheBreak) {
  constexpr std::size_t kSegment = 512;
  const double dw = 2.0 * std::numbers::pi / (kSegment * kOutput);
  const double a = kAirspeed / kScale;
  const double w_lo = a / std::sqrt(10.0), w_hi = a * std::sqrt(10.0);
  std::vector<std::size_t> bins;
  for (std::size_t b = 1; b < kSegment / 2; ++b) {
    const double w = static_cast<double>(b) * dw;
    if (w >= w_lo && w <= w_hi) bins.push_back(b);
  }
  std::vector<double> window(kSegment);
  double w2 = 0.0;
  for (std::size_t i = 0; i < kSegment; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / kSegment);
    w2 += window[i] * window[i];
  }
  // Twiddles per bin, computed once.
  std::vector<std::vector<std::complex<double>>> twiddle(bins.size());
  for (std::size_t j = 0; j < bins.size(); ++j) {
    for (std::size_t i = 0; i < kSegment; ++i) {
      twiddle[j].push_back(window[i] *
                           std::polar(1.0, -dw * static_cast<double>(bins[j] * i) * kOutput));
    }
  }
  std::vector<Eigen::Vector3d> psd(bins.size(), Eigen::Vector3d::Zero());
  std::size_t segments = 0;
  for (const auto& run : *runs_) {
    for (std::size_t start = 0; start + kSegment <= run.size(); start += kSegment / 2) {
      ++segments;
      for (std::size_t j = 0; j < bins.size(); ++j) {
        for (int k = 0; k < 3; ++k) {
          std::complex<double> x = 0.0;
          for (std::size_t i = 0; i < kSegment; ++i) x += twiddle[j][i] * run[start + i](k);
          psd[j](k) += std::norm(x);
        }
      }
    }
  }
  // One-sided in rad/s: integrates to the variance over [0, pi / dt].
  const double scale =
      2.0 * kOutput / (2.0 * std::numbers::pi * w2 * static_cast<double>(segments));
  for (int q = 0; q < 4; ++q) {
    const double lo = w_lo * std::pow(10.0, q / 4.0), hi = w_lo * std::pow(10.0, (q + 1) / 4.0);
    Eigen::Vector3d measured = Eigen::Vector3d::Zero(), model = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t j = 0; j < bins.size(); ++j) {
      const double w = static_cast<double>(bins[j]) * dw;
      if (w < lo || w >= hi) continue;
      measured += psd[j] * scale;
      model += Eigen::Vector3d(dryden_longitudinal(w), dryden_lateral(w), dryden_lateral(w));
      ++n;
    }
    ASSERT_GT(n, 0);
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE(testing::Message() << "component " << k << ", " << lo << "-" << hi << " rad/s");
      EXPECT_NEAR(measured(k) / model(k), 1.0, 0.10);
    }
  }
}

TEST(Turbulence, OneSeedIsBitwiseRepeatableAndTwoSeedsDiffer) {
  const auto a = simulate(7, 5.0), b = simulate(7, 5.0), c = simulate(8, 5.0);
  ASSERT_EQ(a.size(), b.size());
  bool any_difference = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(a[i](k), b[i](k)) << i;
      any_difference = any_difference || a[i](k) != c[i](k);
    }
  }
  EXPECT_TRUE(any_difference);
  // Not merely different: uncorrelated (|r| well under 4 / sqrt(n) for independent series).
  double sab = 0.0, saa = 0.0, scc = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += a[i](2) * c[i](2);
    saa += a[i](2) * a[i](2);
    scc += c[i](2) * c[i](2);
  }
  EXPECT_LT(std::abs(sab / std::sqrt(saa * scc)), 0.5);
}

TEST(Turbulence, NoiseSamplesAreStandardNormal) {
  double s1 = 0.0, s2 = 0.0, s4 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = standard_normal(42, static_cast<std::uint64_t>(k), 1);
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.01);  // 4.5 standard errors
  EXPECT_NEAR(s2 / n, 1.0, 0.015);
  EXPECT_NEAR(s4 / n, 3.0, 0.1);  // kurtosis of a normal
}

}  // namespace
}  // namespace gnomon::environment
