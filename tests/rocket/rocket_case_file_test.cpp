// [vehicle] type = twostage: every bad entry is one line naming the file, the line where there
// is one, and the problem.
#include <gtest/gtest.h>

#include <string>

#include "models/vehicles/twostage.hpp"
#include "scenario/vehicle_builders.hpp"

namespace gnomon::runner {
namespace {

const char* kGood =
    "[vehicle]\n"
    "type = twostage\n"
    "aero_model = twostage_aero.dml\n"
    "prop_model = twostage_prop.dml\n"
    "inertia_model = twostage_inertia.dml\n"
    "coast_time_s = 96.79\n";

// The parse and build phases of the [vehicle] section alone.
void read_and_build(const CaseFile& cf) {
  CaseSpec spec;
  spec.path = cf.path();
  spec.vehicle = read_vehicle(cf, "x", spec.initial);
  simulator::Scenario c;
  build_vehicle(spec, c);
}

std::string error_of(const std::string& extra) {
  try {
    const CaseFile cf = CaseFile::parse(std::string(kGood) + extra, "x.case");
    read_and_build(cf);
    cf.check_all_used();
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(RocketCaseFile, GoodVehicleBuilds) {
  EXPECT_EQ(error_of(""), "");
  EXPECT_EQ(error_of("aero_override = referenceArea 7.5\n"), "");
}

TEST(RocketCaseFile, BadEntriesNameTheLine) {
  EXPECT_NE(error_of("inertia_rate_moment = none\n").find("unknown key in [vehicle]"),
            std::string::npos);
  EXPECT_NE(error_of("aero_override = referenceAreaX 7\n").find("x.case:7: aero_override: "),
            std::string::npos);
  EXPECT_NE(error_of("inertia_override = totalMass 1\n").find("is computed by"), std::string::npos);
  EXPECT_NE(error_of("aero_override = referenceArea seven\n").find("x.case:7:"), std::string::npos);
}

TEST(RocketCaseFile, MissingOrWrongValues) {
  const CaseFile no_coast = CaseFile::parse(
      "[vehicle]\ntype = twostage\naero_model = twostage_aero.dml\n"
      "prop_model = twostage_prop.dml\ninertia_model = twostage_inertia.dml\n",
      "x.case");
  EXPECT_THROW(read_twostage(no_coast, "x"), CaseError);
  const CaseFile wrong_model = CaseFile::parse(
      "[vehicle]\ntype = twostage\naero_model = twostage_aero.dml\n"
      "prop_model = twostage_aero.dml\ninertia_model = twostage_inertia.dml\ncoast_time_s = 1\n",
      "x.case");
  try {
    read_and_build(wrong_model);
    FAIL() << "an aero model was accepted as the prop model";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x.case: [vehicle]: "), std::string::npos) << what;
    EXPECT_NE(what.find("twostage_aero.dml"), std::string::npos) << what;
    EXPECT_NE(what.find("stage1firing_flag"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gnomon::runner
