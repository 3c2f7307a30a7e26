cmake_minimum_required(VERSION 3.25)
project(gnomon_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Gnomon 0.1 REQUIRED)
add_executable(decay decay.cpp)
target_link_libraries(decay PRIVATE Gnomon::solvers)
# The top of the library stack: its link interface names HDF5, Threads and (when built with
# it) MPI, which GnomonConfig.cmake must find.
add_executable(dispersion dispersion.cpp)
target_link_libraries(dispersion PRIVATE Gnomon::montecarlo)
