#pragma once
// The output columns: NASA's names, order and units by default, SI on request. Values are
// computed in SI from the same snapshot the equations of motion used, and converted only here.
#include <span>
#include <string>
#include <vector>

#include "models/eom/rigid_body.hpp"

namespace gnomon::runner {

enum class UnitSystem { nasa, si };

struct ColumnDef {
  std::string nasa_name;
  std::string si_name;
  double si_per_nasa;  // SI value = NASA value * si_per_nasa
};

// NASA's columns, in NASA's order (time first).
const std::vector<ColumnDef>& nasa_columns();

// Fills `v` (nasa_columns().size() entries, SI) from the snapshot at time t. Templated so a
// linear model's output matrices (linearize/) come from the very columns a run writes.
template <class T>
void fill_nasa_columns(double t, const eom::Snapshot<T>& s, std::span<T> v) {
  const auto& fc = s.condition;
  const auto& air = fc.air;
  std::size_t i = 0;
  const auto put3 = [&](const Vec3<T>& x) {
    v[i++] = x.x();
    v[i++] = x.y();
    v[i++] = x.z();
  };
  v[i++] = T(t);
  put3(s.r_eci);
  put3(s.r_ecef);
  put3(s.v_eci);
  put3(s.v_rel_ned);
  v[i++] = fc.position.altitude_m;
  v[i++] = fc.position.longitude_rad;
  v[i++] = fc.position.latitude_rad;
  v[i++] = s.gravitation_eci.norm();
  put3(fc.euler_rad);
  put3(fc.omega_body_wrt_eci_rad_s);
  v[i++] = -s.v_rel_ned.z();
  v[i++] = air.speed_of_sound_m_s;
  v[i++] = air.density_kg_m3;
  v[i++] = air.pressure_Pa;
  v[i++] = air.temperature_K;
  put3(s.loads.aero_force_N);
  put3(s.loads.aero_moment_Nm);
  v[i++] = air.mach;
  v[i++] = air.dynamic_pressure_Pa;
  v[i++] = air.true_airspeed_m_s;
}

// Column names in the chosen units for the NASA columns followed by the vehicle's extras.
std::vector<std::string> column_names(UnitSystem units, const std::vector<std::string>& extra_si);

// The factor that converts an SI value of column i to the chosen units (extras stay SI).
double to_output_units(std::size_t column, UnitSystem units);

}  // namespace gnomon::runner
