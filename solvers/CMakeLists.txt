# The solver layer: one Integrator interface, one adapter file per method family.
# Every solvers/*.cpp: the IDA and Radau IIA families split into several files, and adding a
# method family should not need an edit here.
file(GLOB gnomon_solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gnomon_solvers STATIC ${gnomon_solver_sources})
target_link_libraries(gnomon_solvers
  PUBLIC gnomon_core
  PUBLIC SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::idas SUNDIALS::nvecserial
          SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsoldense
          SUNDIALS::sunlinsolklu)
# KLU's headers (Debian: /usr/include/suitesparse) come with SUNDIALS::sunlinsolklu, whose
# SUNDIALS::KLU dependency carries their folder: Debian 12's SuiteSparse 5.12 has no CMake
# package of its own.

add_subdirectory(tests)
