# Monte Carlo and batch runs: dispersions sampled from (seed, run), runs on many threads, a
# journal that survives a kill, and the HDF5 and CSV summaries built from it.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)

add_library(gnomon_montecarlo STATIC
  batch.cpp
  dispersion.cpp
  journal.cpp
  random.cpp
  summary_files.cpp
)
target_include_directories(gnomon_montecarlo PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(gnomon_montecarlo SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(gnomon_montecarlo PUBLIC gnomon_scenario Threads::Threads
                      PRIVATE ${HDF5_C_LIBRARIES})

add_subdirectory(tests)
