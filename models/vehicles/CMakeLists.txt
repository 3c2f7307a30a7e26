add_library(gnomon_vehicles STATIC
  composed_loader.cpp
  composed_events.cpp
  composed_trim.cpp
  composed_vehicle.cpp
  dml_port.cpp
  dml_units.cpp
  flight_signals.cpp
  mass_properties.cpp
)
target_link_libraries(gnomon_vehicles PUBLIC gnomon_dml gnomon_environment gnomon_core)

add_subdirectory(tests)
