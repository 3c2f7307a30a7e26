// Uncertain parameters of conformance/uncertainty.dml: names, bounds, the correlation matrix,
// and perturbed evaluations against hand values (see the file's comment for the nominal model).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "models/dml/model.hpp"

namespace gnomon::dml {
namespace {

const std::string kFile = std::string(GNOMON_DML_CONFORMANCE_DIR) + "/uncertainty.dml";

double y_at(const Model& m, const Perturbation* p, double x, double w) {
  std::vector<double> v = m.initial_values<double>();
  v[m.index("x")] = x;
  v[m.index("w")] = w;
  if (p) {
    m.evaluate(v, *p);
  } else {
    m.evaluate(v);
  }
  return v[m.index("y")];
}

TEST(Uncertainty, ParametersAreNamedModelColonTarget) {
  const Model m = Model::load(kFile);
  const auto& ps = m.uncertain_parameters();
  ASSERT_EQ(ps.size(), 3u + 4u + 4u);  // k1 k2 k3, T's four points, U's four points
  EXPECT_EQ(ps[m.parameter_index("uncertainty:k1")].target, "k1");
  const UncertainParameter& t10 = ps[m.parameter_index("uncertainty:T[1;0]")];
  EXPECT_EQ(t10.nominal, 2.0);
  EXPECT_EQ(t10.upper, 0.3);  // the third per-point bound, last index fastest
  EXPECT_EQ(ps[m.parameter_index("uncertainty:U[3]")].nominal, 3.0);
  EXPECT_THROW((void)m.parameter_index("uncertainty:T[2;0]"), std::out_of_range);
}

TEST(Uncertainty, BoundsFollowThePdfAndEffect) {
  const Model m = Model::load(kFile);
  const auto& ps = m.uncertain_parameters();
  const UncertainParameter& k1 = ps[m.parameter_index("uncertainty:k1")];
  EXPECT_EQ(k1.pdf, UncertainParameter::Pdf::kNormal);
  EXPECT_EQ(k1.num_sigmas, 3.0);
  EXPECT_TRUE(k1.symmetric);
  EXPECT_EQ(k1.lower, 0.3);
  EXPECT_EQ(k1.neutral_sample(), 0.0);
  const UncertainParameter& k2 = ps[m.parameter_index("uncertainty:k2")];
  EXPECT_FALSE(k2.symmetric);
  EXPECT_EQ(k2.lower, 5.0);
  EXPECT_EQ(k2.upper, 10.0);
  const UncertainParameter& k3 = ps[m.parameter_index("uncertainty:k3")];
  EXPECT_EQ(k3.pdf, UncertainParameter::Pdf::kUniform);
  EXPECT_EQ(k3.neutral_sample(), 1.0);
  EXPECT_EQ(k3.lower, 0.9);
  EXPECT_EQ(k3.upper, 1.1);
  EXPECT_EQ(ps[m.parameter_index("uncertainty:U[0]")].neutral_sample(), 1.0);  // absolute
}

TEST(Uncertainty, CorrelationMatrixBetweenVariablesAndBetweenTables) {
  const Model m = Model::load(kFile);
  const Correlation& c = m.correlation();
  ASSERT_EQ(c.members.size(), 5u);
  EXPECT_EQ(c.members[0], "uncertainty:k1");
  EXPECT_EQ(c.members[3], "uncertainty:T");
  EXPECT_EQ(c.members[4], "uncertainty:U");
  const auto at = [&](std::size_t i, std::size_t j) { return c.matrix[i * 5 + j]; };
  EXPECT_EQ(at(0, 1), 0.5);
  EXPECT_EQ(at(1, 0), 0.5);
  EXPECT_EQ(at(3, 4), 0.8);
  EXPECT_EQ(at(0, 2), 0.0);
  EXPECT_EQ(at(2, 2), 1.0);
}

TEST(Uncertainty, PerturbedEvaluationsMatchHandValues) {
  const Model m = Model::load(kFile);
  Perturbation p(m);
  EXPECT_EQ(y_at(m, &p, 0.5, 0.5), 12.0);           // neutral samples leave the model nominal
  p.set(m.parameter_index("uncertainty:k1"), 0.3);  // k1 = 5.3: y += 0.3 * 0.5
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.15);
  p.set(m.parameter_index("uncertainty:k2"), 10.0);  // k2 = 2 * 1.1: y += 0.2
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.35);
  p.set(m.parameter_index("uncertainty:k3"), 1.1);  // k3 = 4.4: y += 0.4
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.75);
  p.reset();
  // T[1;0] (x = 1, w = 0) + 0.1 moves f by 0.1 times that corner's weight (1/4 at the centre).
  p.set(m.parameter_index("uncertainty:T[1;0]"), 0.1);
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.025);
  // U[3] (1,1) absolute 3.5: g at (1,1) becomes 3.5; y = 5 + 2 + 4 + f(1,1)=3 + 3.5 (T[1;0]
  // has weight 0 there).
  p.set(m.parameter_index("uncertainty:U[3]"), 3.5);
  EXPECT_DOUBLE_EQ(y_at(m, &p, 1.0, 1.0), 17.5);
  // The model itself never changed.
  EXPECT_EQ(y_at(m, nullptr, 0.5, 0.5), 12.0);
  EXPECT_EQ(y_at(m, nullptr, 1.0, 1.0), 17.0);
}

TEST(Uncertainty, ConcurrentPerturbationsDoNotInterfere) {
  const Model m = Model::load(kFile);
  const std::size_t k1 = m.parameter_index("uncertainty:k1");
  std::vector<double> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      Perturbation p(m);
      p.set(k1, 0.1 * t);
      double y = 0.0;
      for (int i = 0; i < 2000; ++i) y = y_at(m, &p, 1.0, 0.0);
      results[static_cast<std::size_t>(t)] = y;
    });
  }
  for (auto& th : threads) th.join();
  // y(1, 0) = k1 + 2 + 4 + f(1,0)=2 + g(1,0)=2 = k1 + 10
  for (int t = 0; t < 4; ++t)
    EXPECT_DOUBLE_EQ(results[static_cast<std::size_t>(t)], 15.0 + 0.1 * t);
}

TEST(Uncertainty, AdCarriesTheMultiplicativeSlope) {
  const Model m = Model::load(kFile);
  Perturbation p(m);
  p.set(m.parameter_index("uncertainty:k1"), 0.3);
  std::vector<AD> v = m.initial_values<AD>();
  v[m.index("x")] = AD(0.5, 1, 0);
  v[m.index("w")] = AD(0.5, Derivatives::Zero(1));
  m.evaluate(v, p);
  // dy/dx = k1 + df/dx + dg/dx = 5.3 + 2 + 1
  EXPECT_DOUBLE_EQ(v[m.index("y")].derivatives()[0], 8.3);
}

}  // namespace
}  // namespace gnomon::dml

namespace gnomon::dml {
namespace {

// add_to_variable / add_to_table_point: offsets of any variable or table point, with or without
// an <uncertainty>. Nominal at x = w = 0.5: y = 5 x + 2 + 4 + f + g = 12 (the file's comment).
TEST(Offsets, ComputedConstantAndInputVariables) {
  const Model m = Model::load(kFile);
  Perturbation p(m);
  p.add_to_variable(m.index("y"), 0.25);  // computed: y itself
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.25);
  p.add_to_variable(m.index("y"), 0.25);  // offsets add up
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.5);
  p.reset();
  p.add_to_variable(m.index("k1"), 1.0);  // constant: k1 = 6, so y gains 1 * x
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.5);
  // A second evaluation does not add the constant's offset again.
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.5);
  p.reset();
  p.add_to_variable(m.index("x"), 0.1);  // declared input: x = 0.6, f = 2 x + w, g = 1 + x + w
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.0 + 0.1 * (5.0 + 2.0 + 1.0));
  EXPECT_DOUBLE_EQ(y_at(m, nullptr, 0.5, 0.5), 12.0);
}

TEST(Offsets, ConstantFromCallersStartValues) {
  const Model m = Model::load(kFile);
  std::vector<double> start = m.initial_values<double>();
  start[m.index("k2")] = 3.0;  // the caller's own override of k2 (file: 2)
  Perturbation p(m);
  p.add_to_variable(m.index("k2"), 0.5, start);
  std::vector<double> v = start;
  v[m.index("x")] = 0.5;
  v[m.index("w")] = 0.5;
  m.evaluate(v, p);
  EXPECT_DOUBLE_EQ(v[m.index("y")], 12.0 + 1.0 + 0.5);
}

TEST(Offsets, TablePoint) {
  const Model m = Model::load(kFile);
  std::size_t t = m.tables().size();
  for (std::size_t i = 0; i < m.tables().size(); ++i) {
    if (m.tables()[i].id == "T") t = i;
  }
  ASSERT_LT(t, m.tables().size());
  Perturbation p(m);
  p.add_to_table_point(t, 3, 1.0);  // T[1;1]: bilinear weight 0.25 at (0.5, 0.5)
  EXPECT_DOUBLE_EQ(y_at(m, &p, 0.5, 0.5), 12.25);
  EXPECT_DOUBLE_EQ(y_at(m, &p, 1.0, 1.0), 17.0 + 1.0);  // y(1,1) = 5 + 2 + 4 + 3 + 3, T[1;1] whole
  EXPECT_THROW(p.add_to_table_point(t, 4, 1.0), std::out_of_range);
  EXPECT_DOUBLE_EQ(y_at(m, nullptr, 0.5, 0.5), 12.0);
}

}  // namespace
}  // namespace gnomon::dml
