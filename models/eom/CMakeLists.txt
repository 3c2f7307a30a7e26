# The equations of motion: header-only templates (double and AD) over a Vehicle, and the
# initial-state construction, and the Jacobian and sparsity pattern solvers are handed.
add_library(gnomon_eom STATIC initial_state.cpp system.cpp)
target_link_libraries(gnomon_eom PUBLIC gnomon_vehicles gnomon_environment gnomon_core)
add_subdirectory(tests)
