# The simulator: a Scenario (plain data) run through the run loop (output times and exact
# discrete events around any Integrator) over the equations of motion, with per-run vehicle
# state; the output columns its rows are made of and the atomically committed output files.
add_library(gnomon_simulator STATIC output_columns.cpp output_file.cpp piecewise_noise.cpp run.cpp
                                     run_loop.cpp)
target_link_libraries(gnomon_simulator PUBLIC gnomon_solvers gnomon_eom gnomon_vehicles
                      gnomon_trim)
# The run loop's former library name, for branches that still link it.
add_library(gnomon_events ALIAS gnomon_simulator)

add_subdirectory(tests)
