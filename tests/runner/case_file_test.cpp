#include "scenario/case_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/units.hpp"

namespace gnomon::runner {
namespace {

std::string error_of(const std::string& text, auto&& use) {
  try {
    const CaseFile cf = CaseFile::parse(text, "x.case");
    use(cf);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseFile, ReadsQuantitiesInAnyDeclaredUnit) {
  const CaseFile cf = CaseFile::parse(
      "# comment\n[initial]\naltitude_ft = 30000   ; trailing comment\nlatitude_rad = 0.5\n"
      "velocity_ned_kt = 1 2 3\n",
      "x.case");
  EXPECT_DOUBLE_EQ(*cf.quantity("initial", "altitude", Dimension::length), 30000 * units::ft);
  EXPECT_DOUBLE_EQ(*cf.quantity("initial", "latitude", Dimension::angle), 0.5);
  const auto v = *cf.quantity_list("initial", "velocity_ned", Dimension::speed, 3);
  EXPECT_DOUBLE_EQ(v[2], 3 * units::knot);
  EXPECT_NO_THROW(cf.check_all_used());
}

TEST(CaseFile, UnknownKeyNamesFileLineAndKey) {
  const auto msg = error_of("[initial]\naltitude_ft = 1\n\nbogus = 2\n", [](const CaseFile& cf) {
    cf.quantity("initial", "altitude", Dimension::length);
    cf.check_all_used();
  });
  EXPECT_EQ(msg, "x.case:4: bogus: unknown key in [initial]");
}

TEST(CaseFile, MonteCarloSectionsAreLeftToTheMonteCarloReader) {
  // "A B = RHO" is no key = value line; a single run reads neither section.
  const auto msg = error_of(
      "[dispersion]\ninitial.altitude_ft = normal 100\n[correlation]\na.b c.d = 0.5\n"
      "[initial]\naltitude_ft = 1\nbogus = 2\n",
      [](const CaseFile& cf) {
        cf.quantity("initial", "altitude", Dimension::length);
        cf.check_all_used();
      });
  EXPECT_EQ(msg, "x.case:7: bogus: unknown key in [initial]");
}

TEST(CaseFile, MissingRequiredKey) {
  const auto msg = error_of("[initial]\n", [](const CaseFile& cf) {
    cf.required_quantity("initial", "altitude", Dimension::length);
  });
  EXPECT_NE(msg.find("x.case: [initial]: missing required key altitude_ft"), std::string::npos)
      << msg;
}

TEST(CaseFile, BadValuesAndCounts) {
  EXPECT_EQ(
      error_of("[initial]\naltitude_ft = 3e\n",
               [](const CaseFile& cf) { cf.quantity("initial", "altitude", Dimension::length); }),
      "x.case:2: altitude_ft: \"3e\" is not a finite number");
  EXPECT_EQ(error_of("[i]\nv_ft_s = 1 2\n",
                     [](const CaseFile& cf) { cf.quantity_list("i", "v", Dimension::speed, 3); }),
            "x.case:2: v_ft_s: expected 3 numbers, got 2");
  EXPECT_EQ(error_of("[i]\nh_ft = nan\n",
                     [](const CaseFile& cf) { cf.quantity("i", "h", Dimension::length); }),
            "x.case:2: h_ft: \"nan\" is not a finite number");
}

TEST(CaseFile, SameQuantityTwiceOrInTwoUnits) {
  EXPECT_EQ(error_of("[i]\nh_ft = 1\nh_ft = 2\n",
                     [](const CaseFile& cf) { cf.quantity("i", "h", Dimension::length); }),
            "x.case:3: h_ft: given twice (first on line 2)");
  EXPECT_EQ(error_of("[i]\nh_ft = 1\nh_m = 2\n",
                     [](const CaseFile& cf) { cf.quantity("i", "h", Dimension::length); }),
            "x.case:3: h_m: the same quantity is also given on line 2");
}

TEST(CaseFile, SyntaxErrors) {
  const auto nothing = [](const CaseFile&) {};
  EXPECT_EQ(error_of("[case\n", nothing), "x.case:1: section header without a closing ']'");
  EXPECT_EQ(error_of("[case]\njust words\n", nothing),
            "x.case:2: expected 'key = value', got \"just words\"");
  EXPECT_EQ(error_of("key = 1\n", nothing), "x.case:1: key: key outside any [section]");
  EXPECT_EQ(error_of("[a]\n[a]\n", nothing), "x.case:2: section [a] appears twice");
  EXPECT_EQ(error_of(std::string("[a]\nk = 1\0\n", 11), nothing),
            "x.case:2: binary data in a case file");
}

TEST(CaseFile, NamedSections) {
  const CaseFile cf = CaseFile::parse("[event a]\ntime_s = 1\n[event b]\ntime_s = 2\n", "x.case");
  const auto names = cf.section_names("event");
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[1], "b");
  EXPECT_DOUBLE_EQ(*cf.quantity("event", "time", Dimension::time, "b"), 2.0);
}

TEST(CaseFile, MissingFile) {
  try {
    CaseFile::load("/nonexistent/atmos.case");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/atmos.case: no such case file");
  }
}

// Values set from outside (--set, Monte Carlo, Python) replace the file's, in any unit, and are
// checked as the file's own; errors name the setting instead of a line.
TEST(CaseFileSet, ReplacesTheQuantityInAnyUnit) {
  CaseFile cf = CaseFile::parse("[initial]\naltitude_m = 100\nlatitude_deg = 10\n", "x.case");
  cf.set("initial.altitude_ft", "1000", "initial.altitude_ft = 1000");
  EXPECT_DOUBLE_EQ(*cf.quantity("initial", "altitude", Dimension::length), 1000 * units::ft);
  EXPECT_DOUBLE_EQ(*cf.quantity("initial", "latitude", Dimension::angle), 10 * units::deg);
  EXPECT_NO_THROW(cf.check_all_used());
}

TEST(CaseFileSet, AddsSectionsAndNamedEventKeys) {
  CaseFile cf = CaseFile::parse("[event step]\ntime_s = 1\nthrottle = 0.5\n", "x.case");
  cf.set("solver.rtol", "1e-8", "solver.rtol = 1e-8");
  cf.set("event.step.throttle", "0.75", "event.step.throttle = 0.75");
  EXPECT_TRUE(cf.has_section("solver"));
  EXPECT_DOUBLE_EQ(*cf.number("solver", "rtol"), 1e-8);
  EXPECT_DOUBLE_EQ(*cf.number("event", "throttle", "step"), 0.75);
  // A different key with a unit is not the same quantity: altitude_command_ft stays.
  CaseFile cf2 = CaseFile::parse("[vehicle]\naltitude_command_ft = 5\n", "x.case");
  cf2.set("vehicle.altitude_ft", "1", "vehicle.altitude_ft = 1");
  EXPECT_DOUBLE_EQ(*cf2.quantity("vehicle", "altitude_command", Dimension::length), 5 * units::ft);
}

TEST(CaseFileSet, ErrorsNameTheSetting) {
  CaseFile cf = CaseFile::parse("[initial]\naltitude_ft = 1\n", "x.case");
  cf.set("initial.altitude_ft", "high", "initial.altitude_ft = high");
  try {
    cf.quantity("initial", "altitude", Dimension::length);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.case: initial.altitude_ft = high: \"high\" is not a finite number");
  }
  const auto set_error = [&](const std::string& name, const std::string& value) {
    try {
      cf.set(name, value, name + " = " + value);
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(set_error("altitude_ft", "1"),
            "x.case: altitude_ft = 1: \"altitude_ft\" is not SECTION.KEY (for example "
            "initial.altitude_ft)");
  EXPECT_EQ(set_error("event.throttle", "1"),
            "x.case: event.throttle = 1: \"event.throttle\" is not event.NAME.KEY");
  EXPECT_EQ(set_error("initial.altitude_ft", " "), "x.case: initial.altitude_ft =  : empty value");
  EXPECT_EQ(set_error("initial.alt itude", "1"),
            "x.case: initial.alt itude = 1: \"initial.alt itude\" is not a valid parameter name");
}

}  // namespace
}  // namespace gnomon::runner
