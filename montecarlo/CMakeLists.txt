# Monte Carlo and batch runs: dispersions sampled from (seed, run), runs on many threads, a
# journal that survives a kill, and the HDF5 and CSV summaries built from it.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)

add_library(gnomon_montecarlo STATIC
  batch.cpp
  case_batch.cpp
  dispersion.cpp
  dml_dispersion.cpp
  journal.cpp
  random.cpp
  report.cpp
  run_pool.cpp
  summary_files.cpp
)
target_include_directories(gnomon_montecarlo PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(gnomon_montecarlo SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(gnomon_montecarlo PUBLIC gnomon_scenario gnomon_studies Threads::Threads
                      PRIVATE HDF5::HDF5)

# MPI is optional: without it `gnomon mc` runs on one machine's threads only.
option(GNOMON_MPI "Spread gnomon mc over MPI ranks when MPI is found" ON)
if(GNOMON_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(GNOMON_MPI AND MPI_C_FOUND)
  target_sources(gnomon_montecarlo PRIVATE mpi_batch.cpp)
  target_link_libraries(gnomon_montecarlo PUBLIC MPI::MPI_C)
  target_compile_definitions(gnomon_montecarlo PUBLIC GNOMON_HAVE_MPI=1)
  find_program(GNOMON_MPIRUN NAMES mpirun)
endif()

add_subdirectory(tests)
