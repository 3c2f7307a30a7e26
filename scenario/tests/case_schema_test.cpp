// The case-file schema against the readers: every key a bundled case uses is in the table,
// every key and allowed value in the table is read by some case that parses (so the table lists
// nothing the readers ignore), and what the table does not allow is refused with its message.
#include "scenario/case_schema.hpp"

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "scenario/case_spec.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "solvers/registry.hpp"

namespace gnomon::runner {
namespace {

namespace fs = std::filesystem;

using testing_support::TempDir;

std::vector<std::string> bundled_case_paths() {
  std::vector<std::string> out;
  for (const auto& [id, title] : bundled_cases()) out.push_back(resolve_case_path(id));
  for (const auto& [id, title] : example_cases()) out.push_back(resolve_case_path(id));
  return out;
}

// Which keys (section + key) and which choice values the cases that parsed use.
struct Coverage {
  std::set<std::pair<std::string, std::string>> keys;
  std::set<std::string> values;  // "section.key=value"

  static std::string id(const KeySchema& k) {
    return std::string(k.section) + "." + std::string(k.key);
  }
  void add(const std::string& path, const std::vector<Override>& overrides) {
    CaseFile cf = CaseFile::load(path);
    for (const Override& o : overrides) cf.set(o.parameter, o.value, o.parameter);
    for (const CaseEntry& e : cf.entries()) {
      const KeySchema* k = find_key(e.section, e.key);
      if (!k) continue;
      keys.emplace(std::string(k->section), std::string(k->key));
      if (k->kind == ValueKind::choice) values.insert(id(*k) + "=" + e.value);
    }
  }
};

TEST(CaseSchema, EveryKeyOfTheBundledCasesIsInTheSchema) {
  const auto paths = bundled_case_paths();
  ASSERT_GE(paths.size(), 20u);
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    const CaseFile cf = CaseFile::load(path);
    for (const CaseEntry& e : cf.entries()) {
      const SectionSchema* s = find_section(e.section);
      ASSERT_NE(s, nullptr) << "[" << e.section << "]";
      if (find_key(e.section, e.key)) continue;
      // Beside [vehicle] file = ..., the keys are the vehicle file's (its reader checks them).
      if (e.section == "vehicle" && cf.text("vehicle", "file")) continue;
      EXPECT_FALSE(s->other_keys.empty()) << path << ":" << e.line << ": " << e.key;
    }
    EXPECT_NO_THROW(parse_case(path));
  }
}

// Every key of the table, and every allowed value, is read by a case that parse_case accepts
// (check_all_used() refuses a key no reader asked for): the bundled cases plus the synthetic ones
// below for what they do not use.
TEST(CaseSchema, ListsOnlyWhatTheReadersRead) {
  const TempDir tmp("gnomon_case_schema");
  const std::string atmosphere_csv =
      tmp.write("atmosphere.csv",
                "altitude_m,temperature_K,pressure_Pa,density_kg_m3\n0,288.15,101325,1.225\n"
                "10000,223.25,26500,0.4135\n");
  const std::string wind_csv = tmp.write(
      "wind.csv", "altitude_ft,wind_north_kt,wind_east_kt,wind_down_kt\n0,0,10,0\n1000,0,20,0\n");
  const std::string gfc = data_dir() + "/models/environment/tests/data/hand.gfc";

  using O = std::vector<Override>;
  const std::vector<std::pair<std::string, O>> synthetic = {
      {"atmos_01", {{"case.description", "a dropped sphere"}, {"case.reference", "atmos_02"}}},
      {"atmos_01", {{"initial.body_rate_frame", "eci"}}},
      {"atmos_06", {{"vehicle.type", "file"}}},
      {"atmos_01", {{"solver.method", "cvode-bdf"}, {"solver.max_step_s", "0.5"}}},
      {"atmos_01", {{"solver.method", "arkode-erk"}, {"solver.rtol", "1e-8"}}},
      {"atmos_01", {{"solver.method", "arkode-esdirk"}, {"solver.atol", "1e-8"}}},
      {"atmos_01", {{"solver.method", "ida"}}},
      {"atmos_01", {{"solver.method", "radau5"}}},
      {"atmos_01", {{"solver.method", "erk-compensated"}}},
      {"atmos_01", {{"solver.method", "cvode-adams"}}},
      {"atmos_01",
       {{"environment.atmosphere", "us1976"}, {"environment.temperature_offset_K", "15"}}},
      {"atmos_01",
       {{"environment.atmosphere", "table"},
        {"environment.atmosphere_table", atmosphere_csv},
        {"environment.gamma", "1.4"}}},
      {"atmos_01", {{"environment.wind_table", wind_csv}, {"environment.wind_table_scale", "1.5"}}},
      {"atmos_01", {{"environment.wind_ned_kt", "0 5 0"}}},
      {"atmos_01", {{"turbulence.model", "none"}}},
      {"atmos_01",
       {{"turbulence.model", "dryden"},
        {"turbulence.intensity", "light"},
        {"turbulence.wind_speed_20ft_kt", "10"}}},
      {"atmos_01", {{"turbulence.model", "dryden"}, {"turbulence.intensity", "severe"}}},
      {"atmos_01",
       {{"turbulence.model", "dryden"},
        {"turbulence.sigma_m_s", "1"},
        {"turbulence.scale_length_m", "500"},
        {"turbulence.sample_interval_s", "0.05"},
        {"turbulence.seed", "7"}}},
      {"atmos_01",
       {{"planet.preset", "wgs84"},
        {"planet.shape", "ellipsoid"},
        {"planet.equatorial_radius_m", "6378137"},
        {"planet.flattening", "0.003"},
        {"planet.rotation_rate_rad_s", "7e-5"},
        {"planet.gravity", "j2"},
        {"planet.j2", "1e-3"},
        {"planet.gm_m3_s2", "3.986e14"},
        {"planet.ground_altitude_m", "10"}}},
      {"atmos_01",
       {{"planet.preset", "mars"}, {"planet.shape", "sphere"}, {"planet.radius_km", "3390"}}},
      {"atmos_01",
       {{"planet.shape", "flat"},
        {"planet.gravity", "uniform"},
        {"planet.uniform_gravity_m_s2", "9.8"}}},
      {"atmos_01", {{"planet.gravity", "point_mass"}}},
      {"atmos_01", {{"planet.gravity", "zonal"}, {"planet.zonal", "1.08e-3 -2.5e-6"}}},
      {"atmos_01",
       {{"planet.gravity", "harmonics"},
        {"planet.harmonics_file", gfc},
        {"planet.harmonics_degree", "2"}}},
      {"atmos_01", {{"stop.when", "altitudeMsl_ft below 100"}, {"stop.ground_impact", "false"}}},
      {"atmos_11", {{"trim.tolerance", "1e-9"}, {"trim.max_iterations", "20"}}},
      {"navion_turn",
       {{"trim.airspeed_m_s", "40"}, {"trim.hold", "rudder"}, {"trim.free", "flight_path_angle"}}},
      {"navion_turn", {{"trim.free", "airspeed"}}},
      {"atmos_17",
       {{"vehicle.prop_override", "stg1isp 361"},
        {"vehicle.inertia_override", "vrsStg1igniteXCG 16.9"},
        {"vehicle.aero_override", "referenceArea 7.5"}}},
  };
  Coverage covered;
  for (const std::string& path : bundled_case_paths()) {
    ASSERT_NO_THROW(parse_case(path)) << path;
    covered.add(path, {});
  }
  for (const auto& [id, overrides] : synthetic) {
    std::string what = id;
    for (const auto& o : overrides) what += " " + o.parameter + "=" + o.value;
    try {
      parse_case(id, overrides);
    } catch (const CaseError& e) {
      ADD_FAILURE() << what << ": " << e.what();
      continue;
    }
    covered.add(resolve_case_path(id), overrides);
  }
  for (const KeySchema& k : case_keys()) {
    EXPECT_TRUE(covered.keys.count({std::string(k.section), std::string(k.key)}))
        << "[" << k.section << "] " << k.key << ": no parsed case uses it";
    for (const auto& v : k.allowed) {
      EXPECT_TRUE(covered.values.count(Coverage::id(k) + "=" + std::string(v)))
          << "[" << k.section << "] " << k.key << " = " << v << ": no parsed case uses it";
    }
  }
}

// An override is in the model's own units, so it needs no SI factor: F16_control's altitude
// gain is in deg_ft, which has none, and was refused until 2026-12-17 because the check looked
// the variable up as an SI port. The override must also change the flight.
TEST(CaseSchema, AnOverrideNeedsNoSiConversionAndTakesEffect) {
  const auto final_altitude = [](const std::vector<Override>& o) {
    const simulator::Scenario sc = build_scenario(parse_case("atmos_13p1", o));
    const auto names = column_names(UnitSystem::si, sc.vehicle->extra_column_names());
    const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), "altitudeMsl_m") -
                                            names.begin());
    double altitude = 0.0;
    simulator::run(sc, [&](std::span<const double> r) { altitude = r[k]; });
    return altitude;
  };
  const double nominal = final_altitude({});
  double weaker = 0.0;
  ASSERT_NO_THROW(weaker =
                      final_altitude({{"vehicle.control_override", "thetaCmdAltErrGain -0.02"}}));
  EXPECT_GT(std::abs(weaker - nominal), 0.1) << "the 100 ft climb, captured more slowly";
}

TEST(CaseSchema, MethodsAreTheSolverRegistry) {
  const KeySchema* method = find_key("solver", "method");
  ASSERT_NE(method, nullptr);
  std::vector<std::string> table(method->allowed.begin(), method->allowed.end());
  std::vector<std::string> registry;
  for (const auto& m : solvers::registered_methods()) registry.emplace_back(m.name);
  EXPECT_EQ(table, registry);
}

TEST(CaseSchema, TableIsWellFormed) {
  std::set<std::pair<std::string_view, std::string_view>> seen;
  for (const KeySchema& k : case_keys()) {
    SCOPED_TRACE(std::string(k.section) + "." + std::string(k.key));
    EXPECT_NE(find_section(k.section), nullptr);
    EXPECT_TRUE(seen.emplace(k.section, k.key).second) << "listed twice";
    EXPECT_FALSE(k.default_value.empty());
    EXPECT_FALSE(k.description.empty());
    EXPECT_EQ(k.kind == ValueKind::choice, !k.allowed.empty());
    // A one-word default of a choice is one of its values ("none" means absent).
    if (k.kind == ValueKind::choice && k.default_value != kRequired && k.default_value != "none" &&
        k.default_value.find(' ') == std::string_view::npos) {
      EXPECT_NE(std::find(k.allowed.begin(), k.allowed.end(), k.default_value), k.allowed.end());
    }
    if (!k.applies.key.empty()) {
      const KeySchema* owner = find_key(k.applies.section, k.applies.key);
      ASSERT_NE(owner, nullptr);
      for (const auto& v : k.applies.values) {
        EXPECT_NE(std::find(owner->allowed.begin(), owner->allowed.end(), v), owner->allowed.end());
      }
    }
  }
  for (const SectionSchema& s : case_sections()) EXPECT_FALSE(s.description.empty()) << s.name;
}

constexpr const char* kGood =
    "[case]\ntitle = t\nend_time_s = 1\n"               // lines 1-3
    "[initial]\nlatitude_deg = 0\nlongitude_deg = 0\n"  // 4-6
    "altitude_ft = 1000\n"                              // 7
    "[vehicle]\nfile = vehicles/brick.vehicle\n"        // 8-9
    "aero_model = none\n"                               // 10
    "inertia_model = brick_inertia.dml\n";              // 11

// The message parse_case gives for the case `text`, the folder cut off ("" if it parses).
std::string error_of(const std::string& text) {
  const TempDir tmp("gnomon_case_schema");
  const std::string path = tmp.write("x.case", text);
  try {
    parse_case(path);
  } catch (const CaseError& e) {
    std::string m = e.what();
    if (m.starts_with(tmp.dir())) m = m.substr(tmp.dir().size());
    return m;
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(CaseSchema, TheBaseCaseParses) {
  EXPECT_EQ(error_of(kGood), "");
}

TEST(CaseSchema, AMisspeltKeyIsRefusedWithTheNearestKey) {
  EXPECT_EQ(error_of(with("altitude_ft", "altitud_ft")),
            "x.case:7: altitud_ft: unknown key in [initial]; did you mean altitude_ft?");
  // Beside file = ..., the vehicle file's keys are the candidates.
  EXPECT_EQ(error_of(with("[vehicle]\n", "[vehicle]\ninertia_modle = x\n"))
                .rfind("x.case:9: inertia_modle: not a key for ", 0),
            0u);
  EXPECT_NE(error_of(with("[vehicle]\n", "[vehicle]\ninertia_modle = x\n"))
                .find("; did you mean inertia_model?"),
            std::string::npos);
  EXPECT_EQ(error_of(with("title = t\n", "title = t\nspeed = 3\n")),
            "x.case:3: speed: unknown key in [case] (gnomon help case-file lists the keys)");
}

TEST(CaseSchema, TheSchemaSpeaksBeforeTheReaders) {
  // latitude is missing too, which [initial]'s reader would report; the misspelling comes first.
  EXPECT_EQ(error_of(with("latitude_deg = 0\nlongitude_deg = 0\naltitude_ft",
                          "longitude_deg = 0\naltitud_ft")),
            "x.case:6: altitud_ft: unknown key in [initial]; did you mean altitude_ft?");
}

TEST(CaseSchema, AValueOutsideTheAllowedOnesIsRefused) {
  EXPECT_EQ(error_of(std::string(kGood) + "[environment]\natmosphere = isa\n"),
            "x.case:13: atmosphere: \"isa\" is not one of us1976, exponential, table, none");
  EXPECT_EQ(error_of(std::string(kGood) + "[initial2]\n"),
            "x.case:12: [initial2]: unknown section (known: [case], [initial], [vehicle], [trim], "
            "[solver], [environment], [turbulence], [planet], [stop], [dispersion], [correlation], "
            "[event NAME])");
  EXPECT_EQ(error_of(std::string(kGood) + "[stop]\nground_impact = yes\n"),
            "x.case:13: ground_impact: \"yes\" is not one of true, false");
  EXPECT_EQ(error_of(with("file = vehicles/brick.vehicle", "type = glider")),
            "x.case:9: type: \"glider\" is not one of file");
  // A key that depends on the type, before the bad type: the type is the error.
  EXPECT_EQ(error_of(with("file = vehicles/brick.vehicle",
                          "file = vehicles/brick.vehicle\ntype = glider")),
            "x.case:10: type: \"glider\" is not one of file");
}

TEST(CaseSchema, AQuantityNeedsOneOfItsUnits) {
  EXPECT_EQ(error_of(with("altitude_ft", "altitude")),
            "x.case:7: altitude: needs a unit: altitude_ft, altitude_m, altitude_km or "
            "altitude_nmi");
  EXPECT_EQ(error_of(with("altitude_ft", "altitude_yd")),
            "x.case:7: altitude_yd: \"yd\" is not a unit of altitude (altitude_ft, altitude_m, "
            "altitude_km or altitude_nmi)");
  // A unit of another dimension is not one of this quantity's.
  EXPECT_EQ(error_of(with("end_time_s", "end_time_ft")),
            "x.case:3: end_time_ft: \"ft\" is not a unit of end_time (end_time_s)");
}

TEST(CaseSchema, AKeyOfAnotherVehicleOrModelIsRefused) {
  // Beside file = ..., the vehicle file says which keys exist (the brick has no parameters).
  const std::string not_a_key = "not a key for ";
  EXPECT_EQ(error_of(std::string(kGood) + "coast_time_s = 3\n")
                .rfind("x.case:12: coast_time_s: " + not_a_key, 0),
            0u);
  EXPECT_EQ(error_of(std::string(kGood) + "autopilot = on\n")
                .rfind("x.case:12: autopilot: " + not_a_key, 0),
            0u);
  EXPECT_EQ(error_of(std::string(kGood) + "[environment]\nscale_height_m = 3\n"),
            "x.case:13: scale_height_m: only with atmosphere = exponential (this case has us1976)");
  // [trim] is the vehicle files' (docs/trim-general.md).
  EXPECT_EQ(error_of(std::string(kGood) + "[trim]\n"), "");
}

// The compiled F-16 (type = f16) was removed in issue 16: a case that still names it gets one
// line at the type's line saying which file to fly instead, before any of its old keys is
// reported as unknown.
TEST(CaseSchema, TheRemovedCompiledF16NamesItsVehicleFile) {
  const std::string m =
      error_of(with("file = vehicles/brick.vehicle\naero_model = none\ninertia_model = "
                    "brick_inertia.dml",
                    "type = f16\naero_model = F16_aero.dml\nprop_model = F16_prop.dml\n"
                    "inertia_model = F16_inertia.dml\ncontrol_model = F16_control.dml\n"
                    "cg_percent_mac = 25"));
  EXPECT_EQ(m.rfind("x.case:9: type: ", 0), 0u) << m;
  EXPECT_NE(m.find("use file = vehicles/f16.vehicle"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(CaseSchema, SectionNamesAreWhereTheyBelong) {
  EXPECT_EQ(error_of(std::string(kGood) + "[event]\ntime_s = 1\n"),
            "x.case:12: [event]: needs a name: [event NAME]");
  EXPECT_EQ(error_of(std::string(kGood) + "[solver fast]\n"),
            "x.case:12: [solver fast]: [solver] takes no name");
}

TEST(CaseSchema, NumbersAreChecked) {
  EXPECT_EQ(error_of(with("altitude_ft = 1000", "altitude_ft = 1e")),
            "x.case:7: altitude_ft: \"1e\" is not a finite number");
  EXPECT_EQ(error_of(with("altitude_ft = 1000", "altitude_ft = 1000\nvelocity_ned_ft_s = 1 2")),
            "x.case:8: velocity_ned_ft_s: expected 3 numbers, got 2");
  EXPECT_EQ(error_of(std::string(kGood) + "[turbulence]\nmodel = dryden\nseed = 1.5\n"),
            "x.case:14: seed: \"1.5\" is not a whole number");
}

TEST(CaseSchema, EventKeysAreVehicleParametersResolvedLater) {
  // The schema lets any key but time through: which are parameters is known only once the
  // vehicle is built (scenario_builder.cpp refuses an unknown one there).
  const std::string text =
      std::string(kGood) + "[event step]\ntime_s = 0.5\naltitude_command_ft = 3\n";
  EXPECT_EQ(error_of(text), "");
  EXPECT_EQ(error_of(std::string(kGood) + "[event step]\ntime = 0.5\nx = 3\n"),
            "x.case:13: time: needs a unit: time_s");
}

// The documented default is what the reader does without the key: a case with the key set to
// the table's default reads the same as the case without it.
TEST(CaseSchema, DocumentedDefaultsAreTheReadersDefaults) {
  const TempDir tmp("gnomon_case_schema");
  const std::string sphere = tmp.write("sphere.case", kGood);
  const std::string turbulent = tmp.write(
      "turbulent.case", std::string(kGood) + "[turbulence]\nmodel = dryden\nintensity = light\n");
  const std::string f16 =
      tmp.write("f16.case", with("file = vehicles/brick.vehicle\naero_model = none\ninertia_model "
                                 "= brick_inertia.dml",
                                 "file = vehicles/f16.vehicle\n[trim]"));
  using Read = std::function<double(const CaseSpec&)>;
  const auto trim_options = [](const CaseSpec& c) {
    return std::get<FileVehicleSpec>(c.vehicle).trim->options;
  };
  const std::vector<std::tuple<std::string, std::string, Read>> checks = {
      {sphere, "case.output_interval", [](const CaseSpec& c) { return c.output_interval_s; }},
      {sphere, "initial.velocity_ned",
       [](const CaseSpec& c) { return c.initial.velocity_ned_m_s.norm(); }},
      {sphere, "initial.euler", [](const CaseSpec& c) { return c.initial.euler_rad.norm(); }},
      {sphere, "initial.body_rate",
       [](const CaseSpec& c) { return c.initial.body_rate_rad_s.norm(); }},
      {sphere, "initial.body_rate_frame",
       [](const CaseSpec& c) { return double(int(c.initial.body_rate_frame)); }},
      {sphere, "solver.method", [](const CaseSpec& c) { return double(int(c.solver.method)); }},
      {sphere, "solver.rtol", [](const CaseSpec& c) { return c.solver.rtol; }},
      {sphere, "solver.atol", [](const CaseSpec& c) { return c.solver.atol; }},
      {sphere, "solver.max_step", [](const CaseSpec& c) { return c.solver.max_step_s; }},
      {sphere, "environment.atmosphere",
       [](const CaseSpec& c) { return double(int(c.environment.atmosphere.model)); }},
      {sphere, "environment.temperature_offset_K",
       [](const CaseSpec& c) { return c.environment.atmosphere.temperature_offset_K; }},
      {sphere, "environment.wind_ned",
       [](const CaseSpec& c) { return c.environment.wind.ned_m_s.norm(); }},
      {sphere, "environment.wind_shear_ned",
       [](const CaseSpec& c) { return c.environment.wind.shear_ned_per_m.norm(); }},
      {sphere, "planet.preset", [](const CaseSpec& c) { return c.environment.planet.gm_m3_s2; }},
      {sphere, "planet.ground_altitude",
       [](const CaseSpec& c) { return c.environment.planet.ground_altitude_m; }},
      {sphere, "stop.ground_impact", [](const CaseSpec& c) { return double(c.stops.size()); }},
      {turbulent, "turbulence.sample_interval",
       [](const CaseSpec& c) { return c.environment.turbulence.sample_interval_s; }},
      {turbulent, "turbulence.seed",
       [](const CaseSpec& c) { return double(c.environment.turbulence.seed); }},
      {f16, "trim.tolerance", [&](const CaseSpec& c) { return trim_options(c).tolerance; }},
      {f16, "trim.max_iterations",
       [&](const CaseSpec& c) { return double(trim_options(c).max_iterations); }},
  };
  for (const auto& [path, name, read] : checks) {
    SCOPED_TRACE(name);
    const auto dot = name.find('.');
    const KeySchema* k = nullptr;
    for (const KeySchema& key : case_keys()) {
      if (key.section == name.substr(0, dot) && key.key == name.substr(dot + 1)) k = &key;
    }
    ASSERT_NE(k, nullptr);
    // The default as written in the table, without a trailing unit word or remark ("0.1 s",
    // "0 (no limit)"); a quantity is written in its SI unit.
    std::string value(k->default_value);
    if (k->kind != ValueKind::numbers) value = value.substr(0, value.find(' '));
    std::string key = name;
    if (k->dimension != Dimension::none) {
      for (const auto& u : unit_suffixes(k->dimension)) {
        if (u.si == 1.0) {
          key += std::string("_") + u.suffix;
          break;
        }
      }
    }
    const double absent = read(parse_case(path));
    const double given = read(parse_case(path, {{key, value}}));
    EXPECT_EQ(absent, given) << key << " = " << value;
  }
}

TEST(CaseSchema, AnOverrideIsCheckedAsTheFilesOwnValues) {
  const TempDir tmp("gnomon_case_schema");
  const std::string path = tmp.write("x.case", kGood);
  try {
    parse_case(path, {{"solver.method", "rk4"}});
    ADD_FAILURE() << "solver.method = rk4 was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        path +
            ": solver.method = rk4: \"rk4\" is not one of cvode-bdf, cvode-adams, arkode-erk, "
            "arkode-esdirk, ida, radau5, erk-compensated");
  }
}

}  // namespace
}  // namespace gnomon::runner
