// The dispersion reader's syntax and errors, and the sampler's statistics against the
// distributions' closed-form moments (bounds of 5 standard errors, so a wrong transform fails).
#include "montecarlo/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "montecarlo/random.hpp"

namespace gnomon::montecarlo {
namespace {

DispersionSpec spec_of(const std::string& text) {
  return parse_dispersions(text, "d.ini", false);
}

std::string error_of(const std::string& text) {
  try {
    spec_of(text);
  } catch (const runner::CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(Dispersion, ReadsTheThreeDistributionsAndACorrelation) {
  const auto s = spec_of(
      "# comment\n[dispersion]\ninitial.altitude_ft = normal 100\n"
      "event.step.time_s = uniform 4 6 ; comment\nF16_inertia:vrsPositionOfCM = truncnormal 1 -2 "
      "2\n"
      "[correlation]\ninitial.altitude_ft F16_inertia:vrsPositionOfCM = -0.5\n");
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(s.parameters[0].distribution, Distribution::normal);
  EXPECT_EQ(s.parameters[0].sigma, 100.0);
  EXPECT_EQ(s.parameters[1].distribution, Distribution::uniform);
  EXPECT_EQ(s.parameters[1].low, 4.0);
  EXPECT_EQ(s.parameters[1].high, 6.0);
  EXPECT_EQ(s.parameters[2].distribution, Distribution::truncnormal);
  EXPECT_EQ(s.correlation(0, 2), -0.5);
  EXPECT_EQ(s.correlation(2, 0), -0.5);
  EXPECT_EQ(s.correlation(0, 1), 0.0);
  // The canonical text reads back to the same spec.
  EXPECT_EQ(spec_of(s.canonical()).canonical(), s.canonical());
}

TEST(Dispersion, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(error_of("[dispersion]\ninitial.altitude_ft = normal -1\n"),
            "d.ini:2: initial.altitude_ft: SIGMA must be positive");
  EXPECT_EQ(error_of("[dispersion]\na.b = uniform 2 1\n"), "d.ini:2: a.b: LOW must be below HIGH");
  EXPECT_EQ(error_of("[dispersion]\na.b = gamma 2\n"),
            "d.ini:2: a.b: \"gamma\" is not normal, uniform, truncnormal or per_run");
  EXPECT_EQ(error_of("[dispersion]\na.b = normal\n"), "d.ini:2: a.b: expected 'normal SIGMA'");
  EXPECT_EQ(error_of("[dispersion]\naltitude = normal 1\n"),
            "d.ini:2: altitude: not a parameter name SECTION.KEY or SECTION.KEY[i] (for example "
            "initial.altitude_ft, initial.velocity_ned_ft_s[0])");
  EXPECT_EQ(error_of("[dispersion]\na.b = per_run\n"),
            "d.ini:2: a.b: per_run applies to the integer seed turbulence.seed only");
  EXPECT_EQ(error_of("[dispersion]\nturbulence.seed = per_run\na.b = normal 1\n[correlation]\n"
                     "turbulence.seed a.b = 0.5\n"),
            "d.ini:5: turbulence.seed: a per_run seed has no correlation");
  EXPECT_EQ(error_of("[dispersion]\ndml_uncertainty = all\ndml_uncertainty = M\n"),
            "d.ini:3: dml_uncertainty given twice");
  EXPECT_EQ(error_of("[dispersion]\na.b = normal 1\na.b = normal 2\n"),
            "d.ini:3: a.b: given twice (first on line 2)");
  EXPECT_EQ(error_of("[case]\n"),
            "d.ini:1: [case]: a dispersion file has only [dispersion] and [correlation]");
  EXPECT_EQ(error_of("[dispersion]\na.b = normal 1\n[correlation]\na.b c.d = 0.1\n"),
            "d.ini:4: c.d: not a parameter of [dispersion]");
  EXPECT_EQ(
      error_of("[dispersion]\na.b = normal 1\nc.d = normal 1\n[correlation]\na.b c.d = 1.5\n"),
      "d.ini:5: a.b c.d: \"1.5\" is not a correlation in [-1, 1]");
}

TEST(Dispersion, RejectsACorrelationMatrixThatIsNotPositiveDefinite) {
  // Pairwise valid, jointly impossible: a ~ b, b ~ c strongly, and a ~ c strongly negative.
  EXPECT_EQ(error_of("[dispersion]\na.x = normal 1\nb.x = normal 1\nc.x = normal 1\n"
                     "[correlation]\na.x b.x = 0.9\nb.x c.x = 0.9\na.x c.x = -0.9\n"),
            "d.ini: [correlation]: the correlation matrix is not positive definite");
  EXPECT_EQ(error_of("[dispersion]\na.x = normal 1\nb.x = normal 1\n[correlation]\na.x b.x = 1\n"),
            "d.ini: [correlation]: the correlation matrix is not positive definite");
}

TEST(Random, DrawsArePureFunctionsOfSeedRunAndIndex) {
  EXPECT_EQ(uniform_open(run_seed(7, 3), 5), uniform_open(run_seed(7, 3), 5));
  EXPECT_NE(run_seed(7, 3), run_seed(7, 4));
  EXPECT_NE(run_seed(7, 3), run_seed(8, 3));
  // SplitMix64's published first output for seed 0 (Vigna's reference splitmix64.c).
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Random, NormalQuantileInvertsTheCdf) {
  for (const double z : {-5.0, -1.0, 0.0, 0.3, 2.5}) {
    EXPECT_NEAR(normal_quantile(normal_cdf(z)), z, 1e-12 * std::max(1.0, std::abs(z)));
  }
  EXPECT_NEAR(normal_cdf(1.959963984540054), 0.975, 1e-15);
}

struct Moments {
  double mean = 0, sd = 0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.sd += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(x.size() - 1));
  return m;
}

TEST(Sample, MomentsAndCorrelationMatchTheSpec) {
  auto s = spec_of(
      "[dispersion]\na.x = normal 2\nb.x = uniform 10 20\nc.x = truncnormal 1 -1 2\n"
      "[correlation]\na.x b.x = 0.6\n");
  for (auto& d : s.parameters) d.nominal = 0.0;
  s.parameters[1].nominal = 15.0;  // a uniform's range is absolute, its nominal unused
  const std::size_t n = 20000;
  std::vector<double> a, b, c;
  for (std::uint64_t k = 1; k <= n; ++k) {
    const auto v = sample(s, run_seed(42, k), k);
    a.push_back(v[0]);
    b.push_back(v[1]);
    c.push_back(v[2]);
    ASSERT_GE(v[1], 10.0);
    ASSERT_LE(v[1], 20.0);
    ASSERT_GE(v[2], -1.0);
    ASSERT_LE(v[2], 2.0);
  }
  const double rn = std::sqrt(static_cast<double>(n));
  const Moments ma = moments(a), mb = moments(b), mc = moments(c);
  EXPECT_NEAR(ma.mean, 0.0, 5 * 2.0 / rn);
  EXPECT_NEAR(ma.sd, 2.0, 5 * 2.0 / std::sqrt(2.0 * n));
  const double sd_u = 10.0 / std::sqrt(12.0);
  EXPECT_NEAR(mb.mean, 15.0, 5 * sd_u / rn);
  // The variance of a uniform's sample variance: (mu4 - sigma^4)/n with mu4 = 9/5 sigma^4.
  EXPECT_NEAR(mb.sd, sd_u, 5 * sd_u * std::sqrt(0.8 / n) / 2);
  // Truncated standard normal on [-1, 2]: mean (phi(a) - phi(b)) / Z.
  const auto phi = [](double z) { return std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi); };
  const double Z = normal_cdf(2.0) - normal_cdf(-1.0);
  const double mean_t = (phi(-1.0) - phi(2.0)) / Z;
  const double var_t = 1 + (-1.0 * phi(-1.0) - 2.0 * phi(2.0)) / Z - mean_t * mean_t;
  EXPECT_NEAR(mc.mean, mean_t, 5 * std::sqrt(var_t) / rn);
  EXPECT_NEAR(mc.sd, std::sqrt(var_t), 0.02 * std::sqrt(var_t));
  // A Gaussian copula with rho = 0.6 between a normal and a uniform gives the Pearson
  // correlation rho * sqrt(3/pi) (the normal's covariance with Phi(Z) is rho / (2 sqrt(pi))).
  double cov = 0;
  for (std::size_t i = 0; i < n; ++i) cov += (a[i] - ma.mean) * (b[i] - mb.mean);
  const double r = cov / static_cast<double>(n - 1) / (ma.sd * mb.sd);
  const double want = 0.6 * std::sqrt(3.0 / std::numbers::pi);
  EXPECT_NEAR(r, want, 5 * (1 - want * want) / rn);
}

TEST(Sample, RunZeroIsTheNominal) {
  auto s = spec_of("[dispersion]\na.x = normal 2\n");
  s.parameters[0].nominal = 31000.5;
  EXPECT_EQ(sample(s, run_seed(1, 0), 0), std::vector<double>{31000.5});
  EXPECT_EQ(as_overrides(s, {0.1})[0].value, "0.1");
  EXPECT_EQ(std::stod(as_overrides(s, {0.1 + 0.2})[0].value), 0.1 + 0.2);
}

}  // namespace
}  // namespace gnomon::montecarlo

namespace gnomon::montecarlo {
namespace {

// A table point's ';' is not a comment, list components combine into one override of the list,
// and dml_uncertainty is a list of names.
TEST(Dispersion, DaveMlNamesListComponentsAndSeeds) {
  const DispersionSpec spec = parse_dispersions(
      "[dispersion]\nM:T[1;2] = normal 0.5 ; a comment\nturbulence.seed = per_run\n"
      "dml_uncertainty = M:a, M:b all\n",
      "d.ini", false);
  ASSERT_EQ(spec.parameters.size(), 2u);
  EXPECT_EQ(spec.parameters[0].parameter, "M:T[1;2]");
  EXPECT_EQ(spec.parameters[1].distribution, Distribution::per_run_seed);
  EXPECT_EQ(spec.dml_uncertainty, (std::vector<std::string>{"M:a", "M:b", "all"}));
  EXPECT_TRUE(has_dml(spec));
  // Run 0 keeps the nominal; run k's seed is its run seed's top 53 bits.
  EXPECT_EQ(sample(spec, 0x123456789abcdef0u, 3)[1],
            static_cast<double>(0x123456789abcdef0u >> 11));

  DispersionSpec lists = parse_dispersions(
      "[dispersion]\ninitial.velocity_ned_ft_s[2] = normal 1\ninitial.velocity_ned_ft_s[0] = "
      "normal 1\n",
      "d.ini", false);
  EXPECT_EQ(lists.parameters[0].component, 2);
  for (auto& d : lists.parameters) d.list_words = {"400", "400", "0"};
  const auto o = as_overrides(lists, {-1.5, 401.25});
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].parameter, "initial.velocity_ned_ft_s");
  EXPECT_EQ(o[0].value, "401.25 400 -1.5");
}

}  // namespace
}  // namespace gnomon::montecarlo
