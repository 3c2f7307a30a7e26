# Trim of a vehicle file for level flight over the rotating Earth (Newton on the exact AD
# Jacobian), as NASA trims the F-16 before cases 11-16, and of any vehicle for straight flight at a flight-path angle or a steady turn (steady_flight.hpp).
add_library(gnomon_trim STATIC level_flight.cpp steady_flight.cpp)
target_link_libraries(gnomon_trim PUBLIC gnomon_eom gnomon_vehicles gnomon_core)

add_subdirectory(tests)
