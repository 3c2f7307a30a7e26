# Case files to scenarios: parse (case file -> CaseSpec), build (CaseSpec -> Scenario: vehicles,
# trim as a step, event parameters resolved), and a scenario run into a validation table.
add_library(gnomon_scenario STATIC
  case_file.cpp
  case_schema.cpp
  dml_parameters.cpp
  environment_reader.cpp
  parse_case.cpp
  planet_section.cpp
  scenario_builder.cpp
  file_vehicle_builder.cpp
  steady_trim.cpp
  trim_tangent.cpp
  validate_case.cpp
  vehicle_builders.cpp
  vehicle_check.cpp
  vehicle_file.cpp
)
target_link_libraries(gnomon_scenario PUBLIC gnomon_simulator gnomon_eom gnomon_vehicles
                      gnomon_solvers gnomon_validation gnomon_trim)
target_compile_definitions(gnomon_scenario PRIVATE GNOMON_SOURCE_DIR="${GNOMON_SOURCE_DIR}")
# The library's former name, for branches that still link it.
add_library(gnomon_runner ALIAS gnomon_scenario)

add_subdirectory(tests)
