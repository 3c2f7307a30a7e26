// evaluate must not allocate, for double and AD alike: it runs inside every right-hand-side call
// and every AD pass (Jacobians, sensitivities). Counted by replacing the global operator new for
// this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <vector>

#include "models/dml/tests/model_runner.hpp"
#include "tests/support/count_allocations.hpp"

namespace gnomon::dml {
namespace {

template <class T>
long allocations_during_evaluate(const char* file) {
  const Model m = Model::load(test::data_file(file));
  std::vector<T> v = m.initial_values<T>();
  if constexpr (!std::is_same_v<T, double>) {
    for (T& x : v) x.derivatives() = Derivatives::Ones(8);  // 8 directions, as a pass seeds
  }
  m.evaluate(v);  // warm
  const long before = gnomon::test::allocations();
  for (int i = 0; i < 10; ++i) m.evaluate(v);
  return gnomon::test::allocations() - before;
}

TEST(Allocation, DoubleEvaluationAllocatesNothing) {
  EXPECT_EQ(allocations_during_evaluate<double>("F16_aero.dml"), 0);
  EXPECT_EQ(allocations_during_evaluate<double>("F16_gnc.dml"), 0);
  EXPECT_EQ(allocations_during_evaluate<double>("twostage_inertia.dml"), 0);
}

TEST(Allocation, AdEvaluationAllocatesNothing) {
  EXPECT_EQ(allocations_during_evaluate<AD>("F16_aero.dml"), 0);
  EXPECT_EQ(allocations_during_evaluate<AD>("F16_gnc.dml"), 0);
  EXPECT_EQ(allocations_during_evaluate<AD>("twostage_inertia.dml"), 0);
}

// The adjoint's chained tap pass (AdjointTap::chain) on every table of F16_aero: the value-only
// copy and the rows live in the tap and keep their capacity.
TEST(Allocation, ChainedTapEvaluationAllocatesNothingOnceWarm) {
  const Model m = Model::load(test::data_file("F16_aero.dml"));
  AdjointTap tap;
  std::vector<std::uint8_t> seeded(m.variables().size(), 0);
  for (const TableInfo& t : m.tables()) seeded[m.index(t.output)] = 1;
  Perturbation p(m);
  p.set_tap(&tap, &seeded, 0);
  std::vector<AD> v = m.initial_values<AD>();
  const auto evaluate = [&] {
    for (AD& x : v) x.derivatives() = Derivatives::Ones(26);  // 17 states, 9 outputs
    tap.clear();
    tap.recording = true;
    tap.chain = true;
    tap.output_direction = 17;
    m.evaluate(v, p);
  };
  evaluate();  // warm
  ASSERT_EQ(tap.seeds.size(), m.tables().size());
  ASSERT_FALSE(tap.overflow);
  const long before = gnomon::test::allocations();
  for (int i = 0; i < 10; ++i) evaluate();
  EXPECT_EQ(gnomon::test::allocations() - before, 0);
}

TEST(Allocation, CounterSeesAllocations) {
  // If this reads 0 the counter is not wired in.
  const long before = gnomon::test::allocations();
  auto* kept = new std::vector<double>(16);
  EXPECT_GT(gnomon::test::allocations() - before, 0);
  delete kept;
}

}  // namespace
}  // namespace gnomon::dml
