# Gradients of one output by many parameters with the CVODES adjoint (docs/adjoint.md).
add_library(gnomon_adjoint STATIC
  gradient.cpp
  problem.cpp
  reverse_products.cpp
  trim.cpp
)
target_link_libraries(gnomon_adjoint PUBLIC gnomon_sensitivity)

add_subdirectory(tests)
