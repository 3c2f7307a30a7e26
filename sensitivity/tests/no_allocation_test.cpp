// The sensitivity right-hand side allocates nothing (docs/sensitivity.md, "How the derivatives
// are computed"): the AD pass of a vehicle composed from DAVE-ML models and the whole
// sensitivity right-hand side CVODES calls, counted by replacing the global operator new
// (tests/support/count_allocations.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "models/eom/system.hpp"
#include "scenario/scenario_builder.hpp"
#include "sensitivity/tangent.hpp"
#include "tests/support/count_allocations.hpp"

namespace gnomon::sensitivity {
namespace {

// Counts the allocations of f's second call (the first may size work vectors once).
template <class F>
long allocations_of(F f) {
  f();
  const long before = gnomon::test::allocations();
  f();
  return gnomon::test::allocations() - before;
}

// The Navion glider (vehicles/navion.vehicle): DAVE-ML aero and inertia models, a trim that
// sets its control parameters, so that a sensitivity by the initial altitude reaches f through
// them (the parameters' tangents) as well as through the state.
constexpr const char* kCase = "navion_glide";

TEST(SensitivityNoAllocation, TheCounterCounts) {
  std::vector<std::vector<double>*> kept;
  kept.reserve(2);
  EXPECT_EQ(allocations_of([&] { kept.push_back(new std::vector<double>(8)); }), 2);
  for (auto* v : kept) delete v;
}

TEST(SensitivityNoAllocation, ComposedVehicleAdRightHandSide) {
  const simulator::Scenario sc = runner::load_case(kCase);
  const models::VehicleRunState run =
      sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const std::vector<double> y = simulator::initial_state(sc);
  const std::size_t n = y.size();
  std::vector<AD> ya(n), yd(n);
  for (std::size_t i = 0; i < n; ++i) {
    ya[i] = AD(y[i], Derivatives::Zero(static_cast<Eigen::Index>(n)));
    ya[i].derivatives()[static_cast<Eigen::Index>(i)] = 1.0;
  }
  eom::Snapshot<AD> snap;
  EXPECT_EQ(allocations_of(
                [&] { eom::derivatives<AD>(sc.environment, *sc.vehicle, run, 0.0, ya, yd, snap); }),
            0);
}

TEST(SensitivityNoAllocation, SensitivityRightHandSide) {
  const Problem p =
      make_problem(runner::resolve_case_path(kCase), {},
                   {"initial.altitude_m", "initial.velocity_ned_m_s[0]", "navion_aero:CLalpha"});
  const simulator::Scenario& sc = p.nominal;
  models::VehicleRunState run =
      sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  const std::vector<double> y0 = simulator::initial_state(sc);
  Tangent tangent(p, run);
  tangent.attach(run);
  const simulator::SensitivityRun r = tangent.make_run(y0);
  const std::size_t n = y0.size(), np = p.parameters.size();
  std::vector<double> ydot(n), s(r.system.s0), sdot(n * np);
  std::vector<const double*> sc_ptr(np);
  std::vector<double*> sdot_ptr(np);
  for (std::size_t j = 0; j < np; ++j) {
    sc_ptr[j] = s.data() + j * n;
    sdot_ptr[j] = sdot.data() + j * n;
  }
  EXPECT_EQ(allocations_of([&] { r.system.rhs(0.5, y0, ydot, sc_ptr, sdot_ptr); }), 0);
}

}  // namespace
}  // namespace gnomon::sensitivity
