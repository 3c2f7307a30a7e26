#include "scenario/environment_reader.hpp"

#include <charconv>
#include <filesystem>
#include <string>

#include "core/units.hpp"
#include "models/environment/profile_table.hpp"

namespace gnomon::runner {
namespace {

constexpr const char* kEnv = "environment";
constexpr const char* kTurb = "turbulence";

[[noreturn]] void fail_key(const CaseFile& cf, const char* section, const std::string& key,
                           const std::string& message) {
  const auto entries = cf.all(section, key);
  if (!entries.empty()) cf.fail(*entries.front(), message);
  throw CaseError(cf.path() + ": [" + section + "]: " + key + ": " + message);
}

// The first entry of any of the keys a quantity may be written as (base_m, base_ft, ...).
const CaseEntry* entry_of(const CaseFile& cf, const char* section, const std::string& base) {
  for (const CaseEntry* e : cf.entries_in(section)) {
    if (e->key == base || e->key.starts_with(base + "_")) return e;
  }
  return nullptr;
}

void require_positive(const CaseFile& cf, const char* section, const std::string& key, double x,
                      const std::string& what = "must be positive") {
  if (!(x > 0.0)) {
    if (const CaseEntry* e = entry_of(cf, section, key)) cf.fail(*e, what);
    throw CaseError(cf.path() + ": [" + section + "]: " + key + ": " + what);
  }
}

// Keys that belong to one atmosphere model only are errors with any other.
void refuse_with(const CaseFile& cf, const std::string& model,
                 std::initializer_list<std::pair<const char*, const char*>> keys) {
  for (const auto& [key, owner] : keys) {
    if (const CaseEntry* e = entry_of(cf, kEnv, key)) {
      cf.fail(*e,
              std::string("only with atmosphere = ") + owner + " (this case has " + model + ")");
    }
  }
}

// A relative table path is taken from the case file's folder, as a user writing both expects.
std::string table_path(const CaseFile& cf, const char* key) {
  const std::filesystem::path p(cf.required_text(kEnv, key));
  if (p.is_absolute() || cf.directory().empty()) return p.string();
  return (std::filesystem::path(cf.directory()) / p).string();
}

environment::ProfileTable read_table(const CaseFile& cf, const char* key,
                                     const std::vector<environment::ColumnSpec>& columns) {
  const std::string path = table_path(cf, key);
  try {
    return environment::read_profile_table(path, columns);
  } catch (const environment::TableError& e) {
    // The table's own file and line first: that is where the fix goes.
    const CaseEntry* where = cf.all(kEnv, key).front();
    throw CaseError(std::string(e.what()) + " (" + key + " in " + cf.path() + ":" +
                    std::to_string(where->line) + ")");
  }
}

environment::AtmosphereConfig read_atmosphere(const CaseFile& cf) {
  using environment::AtmosphereModel;
  environment::AtmosphereConfig a;
  const std::string name = cf.text(kEnv, "atmosphere").value_or("us1976");
  if (name == "us1976") {
    a.model = AtmosphereModel::us1976;
  } else if (name == "exponential") {
    a.model = AtmosphereModel::exponential;
  } else if (name == "table") {
    a.model = AtmosphereModel::table;
  } else if (name == "none") {
    a.model = AtmosphereModel::none;
  } else {
    fail_key(cf, kEnv, "atmosphere",
             "\"" + name + "\" is not one of us1976, exponential, table, none");
  }

  if (a.model == AtmosphereModel::none) {
    // Vacuum (docs/planets.md): no parameters.
    refuse_with(cf, name,
                {{"density_sl_kg_m3", "exponential"},
                 {"scale_height", "exponential"},
                 {"temperature_K", "exponential"},
                 {"gas_constant_J_kg_K", "exponential"},
                 {"gamma", "exponential or table"},
                 {"atmosphere_table", "table"},
                 {"temperature_offset_K", "us1976"}});
    return a;
  }

  if (a.model == AtmosphereModel::us1976) {
    refuse_with(cf, name,
                {{"density_sl_kg_m3", "exponential"},
                 {"scale_height", "exponential"},
                 {"temperature_K", "exponential"},
                 {"gas_constant_J_kg_K", "exponential"},
                 {"gamma", "exponential or table"},
                 {"atmosphere_table", "table"}});
    if (auto dt = cf.number(kEnv, "temperature_offset_K")) {
      // The coldest US 1976 temperature is 186.87 K (84.852 km and above).
      const double coldest_K = environment::us1976_data::layer_bases().temperature_K.back();
      if (!(*dt > -coldest_K)) {
        fail_key(cf, kEnv, "temperature_offset_K",
                 "makes the temperature non-positive (the standard's coldest is " +
                     std::to_string(coldest_K) + " K)");
      }
      a.temperature_offset_K = *dt;
    }
    return a;
  }
  refuse_with(cf, name, {{"temperature_offset_K", "us1976"}});
  const double gamma = cf.number(kEnv, "gamma").value_or(1.4);
  if (!(gamma > 1.0)) fail_key(cf, kEnv, "gamma", "the ratio of specific heats must exceed 1");

  if (a.model == AtmosphereModel::exponential) {
    refuse_with(cf, name, {{"atmosphere_table", "table"}});
    auto& e = a.exponential;
    const auto rho = cf.number(kEnv, "density_sl_kg_m3");
    const auto h = cf.quantity(kEnv, "scale_height", Dimension::length);
    const auto t = cf.number(kEnv, "temperature_K");
    if (!rho || !h || !t) {
      throw CaseError(cf.path() + ": [environment]: atmosphere = exponential needs " +
                      "density_sl_kg_m3, scale_height_m (or _ft, _km) and temperature_K");
    }
    e.density_sl_kg_m3 = *rho;
    e.scale_height_m = *h;
    e.temperature_K = *t;
    e.gas_constant_J_kg_K = cf.number(kEnv, "gas_constant_J_kg_K").value_or(e.gas_constant_J_kg_K);
    e.gamma = gamma;
    require_positive(cf, kEnv, "density_sl_kg_m3", e.density_sl_kg_m3);
    require_positive(cf, kEnv, "scale_height", e.scale_height_m);
    require_positive(cf, kEnv, "temperature_K", e.temperature_K);
    require_positive(cf, kEnv, "gas_constant_J_kg_K", e.gas_constant_J_kg_K);
    return a;
  }

  refuse_with(cf, name,
              {{"density_sl_kg_m3", "exponential"},
               {"scale_height", "exponential"},
               {"temperature_K", "exponential"},
               {"gas_constant_J_kg_K", "exponential"}});
  const auto t = read_table(cf, "atmosphere_table", environment::atmosphere_table_columns());
  try {
    a.table = std::make_shared<const environment::AtmosphereTable>(
        environment::make_atmosphere_table(t, gamma));
  } catch (const environment::TableError& e) {
    throw CaseError(std::string(e.what()) + " (atmosphere_table in " + cf.path() + ":" +
                    std::to_string(cf.all(kEnv, "atmosphere_table").front()->line) + ")");
  }
  return a;
}

environment::WindModel read_wind(const CaseFile& cf) {
  environment::WindModel w;
  if (auto v = cf.quantity_list(kEnv, "wind_ned", Dimension::speed, 3)) {
    w.ned_m_s = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }
  if (auto s = cf.quantity_list(kEnv, "wind_shear_ned", Dimension::inverse_time, 3)) {
    w.shear_ned_per_m = Eigen::Vector3d((*s)[0], (*s)[1], (*s)[2]);
  }
  if (cf.text(kEnv, "wind_table")) {
    // A table is the whole profile: adding a steady wind or a shear to it would leave two
    // readings of one case file.
    for (const char* other : {"wind_ned", "wind_shear_ned"}) {
      if (const CaseEntry* e = entry_of(cf, kEnv, other)) {
        cf.fail(*e, "not with wind_table (the table is the whole mean-wind profile)");
      }
    }
    environment::WindTable table = environment::make_wind_table(
        read_table(cf, "wind_table", environment::wind_table_columns()));
    const double scale = cf.number(kEnv, "wind_table_scale").value_or(1.0);
    for (Eigen::Vector3d& v : table.ned_m_s) v *= scale;
    w.table = std::make_shared<const environment::WindTable>(std::move(table));
  } else if (const CaseEntry* e = entry_of(cf, kEnv, "wind_table_scale")) {
    cf.fail(*e, "needs wind_table (it scales the table's winds)");
  }
  return w;
}

// intensity (with wind_speed_20ft) or sigma: how strong the turbulence is.
void read_turbulence_intensity(const CaseFile& cf, environment::Turbulence& t) {
  const auto intensity = cf.text(kTurb, "intensity");
  const auto sigma = cf.quantity(kTurb, "sigma", Dimension::speed);
  const auto w20 = cf.quantity(kTurb, "wind_speed_20ft", Dimension::speed);
  if (intensity && sigma) {
    fail_key(cf, kTurb, "intensity", "give intensity or sigma, not both");
  }
  if (sigma) {
    if (w20) cf.fail(*entry_of(cf, kTurb, "wind_speed_20ft"), "only with intensity, not sigma");
    require_positive(cf, kTurb, "sigma", *sigma);
    t.sigma_m_s = *sigma;
    return;
  }
  if (!intensity) {
    if (t.active()) {
      throw CaseError(cf.path() + ": [turbulence]: needs intensity (light, moderate, severe) or " +
                      "sigma_m_s");
    }
    return;
  }
  // MIL-F-8785C: light, moderate, severe are exceedance probabilities 1e-2, 1e-3, 1e-5 aloft
  // and winds of 15, 30, 45 kt at 20 ft near the ground.
  if (*intensity == "light") {
    t.exceedance_row = 2;
    t.wind_speed_20ft_m_s = 15.0 * units::knot;
  } else if (*intensity == "moderate") {
    t.exceedance_row = 3;
    t.wind_speed_20ft_m_s = 30.0 * units::knot;
  } else if (*intensity == "severe") {
    t.exceedance_row = 5;
    t.wind_speed_20ft_m_s = 45.0 * units::knot;
  } else {
    fail_key(cf, kTurb, "intensity",
             "\"" + *intensity + "\" is not one of light, moderate, severe");
  }
  if (w20) {
    if (!(*w20 >= 0.0)) cf.fail(*entry_of(cf, kTurb, "wind_speed_20ft"), "must not be negative");
    t.wind_speed_20ft_m_s = *w20;
  }
}

environment::Turbulence read_turbulence(const CaseFile& cf) {
  environment::Turbulence t;
  if (!cf.has_section(kTurb)) return t;
  const std::string model = cf.required_text(kTurb, "model");
  if (model == "dryden") {
    t.model = environment::TurbulenceModel::dryden;
  } else if (model != "none") {
    fail_key(cf, kTurb, "model", "\"" + model + "\" is not one of dryden, none");
  }
  read_turbulence_intensity(cf, t);
  if (auto l = cf.quantity(kTurb, "scale_length", Dimension::length)) {
    require_positive(cf, kTurb, "scale_length", *l);
    t.scale_length_m = *l;
  }
  if (auto dt = cf.quantity(kTurb, "sample_interval", Dimension::time)) {
    require_positive(cf, kTurb, "sample_interval", *dt);
    t.sample_interval_s = *dt;
  }
  if (auto s = cf.text(kTurb, "seed")) {
    std::uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), seed);
    if (ec != std::errc() || end != s->data() + s->size()) {
      fail_key(cf, kTurb, "seed", "\"" + *s + "\" is not a whole number from 0 to 2^64 - 1");
    }
    t.seed = seed;
  }
  return t;
}

}  // namespace

eom::Environment read_environment(const CaseFile& cf) {
  eom::Environment env;
  env.atmosphere = read_atmosphere(cf);
  env.wind = read_wind(cf);
  env.turbulence = read_turbulence(cf);
  return env;
}

}  // namespace gnomon::runner
