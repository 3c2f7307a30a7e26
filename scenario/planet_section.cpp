#include "scenario/planet_section.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "models/environment/gfc.hpp"
#include "simulator/output_columns.hpp"

namespace gnomon::runner {
namespace {

constexpr const char* kPlanet = "planet";

// The entry of a quantity whatever its unit suffix, for error messages.
const CaseEntry* entry_of(const CaseFile& cf, const std::string& base) {
  for (const CaseEntry* e : cf.entries_in(kPlanet)) {
    if (e->key == base || e->key.starts_with(base + "_")) return e;
  }
  return nullptr;
}

[[noreturn]] void fail_at(const CaseFile& cf, const std::string& base, const std::string& what) {
  if (const CaseEntry* e = entry_of(cf, base)) cf.fail(*e, what);
  throw CaseError(cf.path() + ": [planet]: " + what);
}

template <class Enum>
Enum choose(const CaseFile& cf, const std::string& key, const std::string& value,
            std::initializer_list<std::pair<const char*, Enum>> options) {
  std::string list;
  for (const auto& [name, v] : options) {
    if (value == name) return v;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  fail_at(cf, key, "\"" + value + "\" is not one of " + list);
}

std::shared_ptr<const environment::SphericalHarmonics> read_harmonics(
    const CaseFile& cf, const environment::Planet& p, std::vector<std::string>& notes) {
  const auto file = cf.text(kPlanet, "harmonics_file");
  if (!file) fail_at(cf, "gravity", "gravity = harmonics needs harmonics_file");
  const auto degree_value = cf.number(kPlanet, "harmonics_degree");
  if (!degree_value) fail_at(cf, "gravity", "gravity = harmonics needs harmonics_degree");
  if (*degree_value != std::floor(*degree_value) || *degree_value < 0 || *degree_value > 5000) {
    fail_at(cf, "harmonics_degree", "must be an integer from 0 to 5000");
  }
  const int degree = static_cast<int>(*degree_value);
  std::filesystem::path path(*file);
  if (path.is_relative()) path = std::filesystem::path(cf.directory()) / path;
  try {
    const environment::GfcField header = environment::read_gfc_header(path.string());
    if (degree > header.max_degree) {
      fail_at(cf, "harmonics_degree",
              std::to_string(degree) + " is above the file's max_degree " +
                  std::to_string(header.max_degree) + " (" + path.string() + ")");
    }
    auto field = std::make_shared<const environment::SphericalHarmonics>(
        environment::read_gfc(path.string(), degree));
    const double rel = std::abs(header.gm_m3_s2 - p.gm_m3_s2) / p.gm_m3_s2;
    if (rel > 1e-9) {
      std::ostringstream w;
      w.precision(12);
      w << "warning: " << path.string() << " has GM " << header.gm_m3_s2 << " m3/s2, the planet "
        << p.gm_m3_s2 << " (relative difference " << rel
        << "); the expansion uses the file's GM and radius";
      notes.push_back(w.str());
    }
    return field;
  } catch (const environment::GfcError& e) {
    throw CaseError(e.what());
  }
}

// shape, equatorial_radius, flattening, radius: the figure over the preset's.
void read_figure(const CaseFile& cf, const environment::Planet& base, Figure& fig) {
  if (auto s = cf.text(kPlanet, "shape")) {
    fig.shape = choose<Shape>(
        cf, "shape", *s,
        {{"ellipsoid", Shape::ellipsoid}, {"sphere", Shape::sphere}, {"flat", Shape::flat}});
  }
  const auto a = cf.quantity(kPlanet, "equatorial_radius", Dimension::length);
  const auto f = cf.number(kPlanet, "flattening");
  const auto r = cf.quantity(kPlanet, "radius", Dimension::length);
  if (fig.shape == Shape::sphere && (a || f)) {
    fail_at(cf, a ? "equatorial_radius" : "flattening",
            "shape = sphere takes radius, not equatorial_radius or flattening");
  }
  if (fig.shape != Shape::sphere && r) {
    fail_at(cf, "radius", "radius is for shape = sphere; an ellipsoid takes equatorial_radius");
  }
  if (a && !(*a > 0.0)) fail_at(cf, "equatorial_radius", "must be positive");
  if (r && !(*r > 0.0)) fail_at(cf, "radius", "must be positive");
  if (f && !(*f >= 0.0 && *f < 1.0)) fail_at(cf, "flattening", "must be in [0, 1)");
  if (a || f) {
    fig.ellipsoid = Ellipsoid::from(a.value_or(fig.ellipsoid.a), f.value_or(fig.ellipsoid.f));
  }
  if (r) {
    fig.radius_m = *r;
    fig.ellipsoid = Ellipsoid::from(*r, 0.0);
  } else if (fig.shape == Shape::sphere && base.figure.shape != Shape::sphere) {
    // A sphere over an ellipsoid preset: the equatorial radius, to which J2 is referred.
    fig.radius_m = fig.ellipsoid.a;
  } else if (fig.shape == Shape::ellipsoid && base.figure.shape == Shape::sphere) {
    fig.ellipsoid = Ellipsoid::from(fig.radius_m, 0.0);
  }
}

// rotation_rate and gravity; the flat figure's defaults are 0 and uniform.
void read_rotation_and_gravity_model(const CaseFile& cf, environment::Planet& p) {
  using environment::GravityModel;
  const auto w = cf.quantity(kPlanet, "rotation_rate", Dimension::angular_rate);
  const auto gravity_text = cf.text(kPlanet, "gravity");
  if (gravity_text) {
    p.gravity = choose<GravityModel>(cf, "gravity", *gravity_text,
                                     {{"uniform", GravityModel::uniform},
                                      {"point_mass", GravityModel::point_mass},
                                      {"j2", GravityModel::j2},
                                      {"zonal", GravityModel::zonal},
                                      {"harmonics", GravityModel::harmonics}});
  }
  if (p.figure.shape == Shape::flat) {
    // The tangent plane neither turns nor has a centre: its defaults are 0 and uniform, and
    // anything else said explicitly is an error.
    if (w && *w != 0.0) fail_at(cf, "rotation_rate", "shape = flat does not rotate: must be 0");
    if (gravity_text && p.gravity != GravityModel::uniform) {
      fail_at(cf, "gravity", "shape = flat takes gravity = uniform only");
    }
    p.rotation_rate_rad_s = 0.0;
    p.gravity = GravityModel::uniform;
  } else if (w) {
    p.rotation_rate_rad_s = *w;
  }
}

// gm, j2 and uniform_gravity, each only where its model uses it.
void read_gravity_constants(const CaseFile& cf, environment::Planet& p) {
  using environment::GravityModel;
  const auto gm = cf.quantity(kPlanet, "gm", Dimension::gravitational_parameter);
  if (gm && !(*gm > 0.0)) fail_at(cf, "gm", "must be positive");
  if (gm && p.gravity == GravityModel::uniform) fail_at(cf, "gm", "gravity = uniform has no GM");
  if (gm) p.gm_m3_s2 = *gm;

  const auto j2 = cf.number(kPlanet, "j2");
  if (j2 && p.gravity != GravityModel::j2) fail_at(cf, "j2", "j2 is used only with gravity = j2");
  if (j2) p.j2 = *j2;

  const auto g0 = cf.quantity(kPlanet, "uniform_gravity", Dimension::acceleration);
  if (g0 && p.gravity != GravityModel::uniform) {
    fail_at(cf, "uniform_gravity", "uniform_gravity is used only with gravity = uniform");
  }
  if (g0 && !(*g0 >= 0.0)) fail_at(cf, "uniform_gravity", "must not be negative");
  if (g0) p.uniform_gravity_m_s2 = *g0;
}

// zonal = J2 J3 ...: the axisymmetric field.
void read_zonal(const CaseFile& cf, environment::Planet& p) {
  using environment::GravityModel;
  const auto zonal = cf.text(kPlanet, "zonal");
  if (zonal && p.gravity != GravityModel::zonal) {
    fail_at(cf, "zonal", "zonal is used only with gravity = zonal");
  }
  if (p.gravity != GravityModel::zonal) return;
  if (!zonal) fail_at(cf, "gravity", "gravity = zonal needs zonal = J2 J3 ...");
  std::vector<double> j;
  std::istringstream in(*zonal);
  for (std::string tok; in >> tok;) {
    const auto x = parse_number(tok);
    if (!x) fail_at(cf, "zonal", "\"" + tok + "\" is not a finite number");
    j.push_back(*x);
  }
  if (j.empty()) fail_at(cf, "zonal", "needs at least J2");
  p.field = std::make_shared<const environment::SphericalHarmonics>(
      environment::SphericalHarmonics::zonal(p.gm_m3_s2, p.figure.equatorial_radius_m(), j));
}

}  // namespace

environment::Planet read_planet(const CaseFile& cf, std::vector<std::string>& notes) {
  using environment::GravityModel;
  const std::string preset = cf.text(kPlanet, "preset").value_or("wgs84");
  auto base = environment::planet_preset(preset);
  if (!base) fail_at(cf, "preset", "\"" + preset + "\" is not one of wgs84, moon, mars");
  environment::Planet p = *base;
  read_figure(cf, *base, p.figure);
  read_rotation_and_gravity_model(cf, p);
  read_gravity_constants(cf, p);
  read_zonal(cf, p);
  const bool harmonics_keys =
      cf.text(kPlanet, "harmonics_file") || cf.text(kPlanet, "harmonics_degree");
  if (harmonics_keys && p.gravity != GravityModel::harmonics) {
    fail_at(cf, cf.text(kPlanet, "harmonics_file") ? "harmonics_file" : "harmonics_degree",
            "harmonics_file and harmonics_degree are used only with gravity = harmonics");
  }
  if (p.gravity == GravityModel::harmonics) p.field = read_harmonics(cf, p, notes);

  if (auto g = cf.quantity(kPlanet, "ground_altitude", Dimension::length)) {
    p.ground_altitude_m = *g;
  }
  return p;
}

std::vector<StopSpec> read_stop(const CaseFile& cf) {
  std::vector<StopSpec> out;
  for (const CaseEntry* e : cf.all("stop", "when")) {
    e->used = true;
    std::istringstream in(e->value);
    std::string name, relation, value, junk;
    in >> name >> relation >> value;
    if (value.empty() || (in >> junk)) cf.fail(*e, "expected COLUMN below|above VALUE");
    StopSpec s;
    if (relation == "below") {
      s.direction = -1;
    } else if (relation == "above") {
      s.direction = 1;
    } else {
      cf.fail(*e, "\"" + relation + "\" is neither below nor above");
    }
    const auto x = parse_number(value);
    if (!x) cf.fail(*e, "\"" + value + "\" is not a finite number");
    s.column = name;
    s.value = *x;
    s.line = e->line;
    s.reason = name + " " + relation + " " + value;
    out.push_back(s);
  }
  if (const auto g = cf.text("stop", "ground_impact")) {
    if (*g == "true") {
      StopSpec s;
      s.ground_impact = true;
      s.reason = "ground impact";
      out.push_back(s);
    } else if (*g != "false") {
      for (const CaseEntry* e : cf.all("stop", "ground_impact")) {
        cf.fail(*e, "\"" + *g + "\" is neither true nor false");
      }
    }
  }
  return out;
}

namespace {

// The column and SI threshold of one stop condition; false when the name is no output column.
bool find_stop_column(const StopSpec& stop, const CaseSpec& spec,
                      const std::vector<std::string>& extras, simulator::StopCondition& s) {
  const auto& cols = nasa_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const bool nasa = stop.column == cols[i].nasa_name;
    const bool ground = stop.ground_impact && cols[i].si_name == "altitudeMsl_m";
    if (!(nasa || ground || stop.column == cols[i].si_name)) continue;
    s.column = i;
    s.threshold_si = ground ? spec.environment.planet.ground_altitude_m
                            : stop.value * (nasa ? cols[i].si_per_nasa : 1.0);
    return true;
  }
  for (std::size_t i = 0; i < extras.size(); ++i) {
    if (stop.column != extras[i]) continue;
    s.column = cols.size() + i;
    s.threshold_si = stop.value;
    return true;
  }
  return false;
}

}  // namespace

std::vector<simulator::StopCondition> resolve_stops(const CaseSpec& spec,
                                                    const models::Vehicle& vehicle) {
  std::vector<simulator::StopCondition> out;
  const auto extras = vehicle.extra_column_names();
  for (const StopSpec& stop : spec.stops) {
    simulator::StopCondition s;
    s.reason = stop.reason;
    s.direction = stop.direction;
    if (!find_stop_column(stop, spec, extras, s)) {
      throw CaseError(spec.path + ":" + std::to_string(stop.line) + ": when: \"" + stop.column +
                      "\" is not an output column");
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace gnomon::runner
