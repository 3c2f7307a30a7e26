# Environment models: the planet (figure, rotation, gravitation: J2, zonal and spherical
# harmonics with the ICGEM reader), atmospheres (US 1976, exponential, tables), wind, Dryden
# turbulence. Templates in the headers; the readers and the turbulence laws in .cpp files.
add_library(gnomon_environment STATIC planet.cpp harmonics.cpp gfc.cpp profile_table.cpp
                                      atmosphere_table.cpp wind.cpp)
target_link_libraries(gnomon_environment PUBLIC gnomon_core)

add_subdirectory(tests)
