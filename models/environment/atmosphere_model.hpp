#pragma once
// The atmosphere a case flies through, as data: which model and its parameters. Loaded once and
// const during a run; the table is shared between copies of the environment.
#include <memory>

#include "models/environment/atmosphere.hpp"
#include "models/environment/atmosphere_exponential.hpp"
#include "models/environment/atmosphere_table.hpp"

namespace gnomon::environment {

struct AtmosphereConfig {
  AtmosphereModel model = AtmosphereModel::us1976;
  double temperature_offset_K = 0.0;  // us1976: the ISA deviation
  ExponentialAtmosphere exponential;
  std::shared_ptr<const AtmosphereTable> table;

  AtmosphereConfig() = default;
  AtmosphereConfig(AtmosphereModel m) : model(m) {}  // NOLINT: a model alone is a config
  friend bool operator==(const AtmosphereConfig& c, AtmosphereModel m) { return c.model == m; }
};

template <class T>
AtmosphereState<T> atmosphere(const AtmosphereConfig& c, const T& altitude_m) {
  switch (c.model) {
    case AtmosphereModel::exponential:
      return exponential_atmosphere(c.exponential, altitude_m);
    case AtmosphereModel::table:
      return table_atmosphere(*c.table, altitude_m);
    case AtmosphereModel::us1976:
    case AtmosphereModel::none:  // never evaluated: the equations of motion skip the air
      break;
  }
  return atmosphere(c.model, altitude_m, c.temperature_offset_K);
}

}  // namespace gnomon::environment
