#include "simulator/output_columns.hpp"

#include "core/units.hpp"

namespace gnomon::runner {

const std::vector<ColumnDef>& nasa_columns() {
  using namespace gnomon::units;
  static const std::vector<ColumnDef> cols = {
      {"time", "time", 1.0},
      {"eiPosition_ft_X", "eiPosition_m_X", ft},
      {"eiPosition_ft_Y", "eiPosition_m_Y", ft},
      {"eiPosition_ft_Z", "eiPosition_m_Z", ft},
      {"gePosition_ft_X", "gePosition_m_X", ft},
      {"gePosition_ft_Y", "gePosition_m_Y", ft},
      {"gePosition_ft_Z", "gePosition_m_Z", ft},
      {"eiVelocity_ft_s_X", "eiVelocity_m_s_X", ft},
      {"eiVelocity_ft_s_Y", "eiVelocity_m_s_Y", ft},
      {"eiVelocity_ft_s_Z", "eiVelocity_m_s_Z", ft},
      {"feVelocity_ft_s_X", "feVelocity_m_s_X", ft},
      {"feVelocity_ft_s_Y", "feVelocity_m_s_Y", ft},
      {"feVelocity_ft_s_Z", "feVelocity_m_s_Z", ft},
      {"altitudeMsl_ft", "altitudeMsl_m", ft},
      {"longitude_deg", "longitude_rad", deg},
      {"latitude_deg", "latitude_rad", deg},
      {"localGravity_ft_s2", "localGravity_m_s2", ft},
      {"eulerAngle_deg_Yaw", "eulerAngle_rad_Yaw", deg},
      {"eulerAngle_deg_Pitch", "eulerAngle_rad_Pitch", deg},
      {"eulerAngle_deg_Roll", "eulerAngle_rad_Roll", deg},
      {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_rad_s_Roll", deg},
      {"bodyAngularRateWrtEi_deg_s_Pitch", "bodyAngularRateWrtEi_rad_s_Pitch", deg},
      {"bodyAngularRateWrtEi_deg_s_Yaw", "bodyAngularRateWrtEi_rad_s_Yaw", deg},
      {"altitudeRateWrtMsl_ft_min", "altitudeRateWrtMsl_m_s", ft_per_min},
      {"speedOfSound_ft_s", "speedOfSound_m_s", ft},
      {"airDensity_slug_ft3", "airDensity_kg_m3", slug_per_ft3},
      {"ambientPressure_lbf_ft2", "ambientPressure_Pa", lbf_per_ft2},
      {"ambientTemperature_dgR", "ambientTemperature_K", rankine},
      {"aero_bodyForce_lbf_X", "aero_bodyForce_N_X", lbf},
      {"aero_bodyForce_lbf_Y", "aero_bodyForce_N_Y", lbf},
      {"aero_bodyForce_lbf_Z", "aero_bodyForce_N_Z", lbf},
      {"aero_bodyMoment_ftlbf_L", "aero_bodyMoment_Nm_L", ft_lbf},
      {"aero_bodyMoment_ftlbf_M", "aero_bodyMoment_Nm_M", ft_lbf},
      {"aero_bodyMoment_ftlbf_N", "aero_bodyMoment_Nm_N", ft_lbf},
      {"mach", "mach", 1.0},
      {"dynamicPressure_lbf_ft2", "dynamicPressure_Pa", lbf_per_ft2},
      {"trueAirspeed_nmi_h", "trueAirspeed_m_s", knot},
  };
  return cols;
}

std::vector<std::string> column_names(UnitSystem units, const std::vector<std::string>& extra) {
  std::vector<std::string> names;
  for (const auto& c : nasa_columns()) {
    names.push_back(units == UnitSystem::nasa ? c.nasa_name : c.si_name);
  }
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}

double to_output_units(std::size_t column, UnitSystem units) {
  if (units == UnitSystem::si || column >= nasa_columns().size()) return 1.0;
  return 1.0 / nasa_columns()[column].si_per_nasa;
}

}  // namespace gnomon::runner
