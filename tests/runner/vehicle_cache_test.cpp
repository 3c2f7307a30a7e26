// A VehicleCache shares a loaded vehicle between scenarios of equal vehicle configuration only,
// and a scenario built with the shared vehicle runs exactly as one that loaded its own.
#include "scenario/vehicle_cache.hpp"

#include <gtest/gtest.h>

#include "scenario/scenario_builder.hpp"
#include "simulator/run.hpp"

namespace gnomon::runner {
namespace {

std::vector<double> final_row(const simulator::Scenario& sc) {
  std::vector<double> last;
  simulator::run(sc, [&](std::span<const double> row) { last.assign(row.begin(), row.end()); });
  return last;
}

TEST(VehicleCache, SharesOnlyEqualConfigurationsAndChangesNoResult) {
  VehicleCache cache;
  const std::vector<Override> shorter = {{"case.end_time_s", "2"}};
  const CaseSpec a = parse_case("atmos_13p1", shorter);
  std::vector<Override> other_altitude = shorter;
  other_altitude.push_back({"initial.altitude_ft", "10100"});
  const CaseSpec b = parse_case("atmos_13p1", other_altitude);
  std::vector<Override> other_cg = shorter;
  other_cg.push_back({"vehicle.inertia_override", "vrsPositionOfCM 26"});
  const CaseSpec c = parse_case("atmos_13p1", other_cg);

  const simulator::Scenario sa = build_scenario(a, &cache);
  const simulator::Scenario sb = build_scenario(b, &cache);
  const simulator::Scenario sc = build_scenario(c, &cache);
  EXPECT_EQ(sa.vehicle.get(), sb.vehicle.get());  // the initial state is not the vehicle's
  EXPECT_NE(sa.vehicle.get(), sc.vehicle.get());  // the CG is
  // Re-trimmed at its own altitude, with the shared vehicle, as if it had loaded its own.
  EXPECT_NE(sa.trim->pitch_rad, sb.trim->pitch_rad);
  const simulator::Scenario sb_own = build_scenario(b);
  EXPECT_EQ(sb.trim->pitch_rad, sb_own.trim->pitch_rad);
  EXPECT_EQ(final_row(sb), final_row(sb_own));
}

}  // namespace
}  // namespace gnomon::runner
