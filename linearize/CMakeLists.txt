# Linear models of a scenario about its trim or a point on its trajectory: A, B, C, D from the
# exact AD Jacobian in flight states, the modes, and linear against nonlinear responses.
add_library(gnomon_linearize STATIC
  flight_model.cpp
  linear_model.cpp
  linear_output.cpp
  modes.cpp
  response.cpp
)
target_link_libraries(gnomon_linearize PUBLIC gnomon_scenario gnomon_studies)

add_subdirectory(tests)
