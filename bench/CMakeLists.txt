# Google Benchmark micro benchmarks. One executable per area: add a source and a line below.
find_package(benchmark REQUIRED)

function(gnomon_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark_main)
endfunction()

gnomon_add_bench(dml_bench dml_bench.cpp)
target_link_libraries(dml_bench PRIVATE gnomon_dml)
target_compile_definitions(dml_bench PRIVATE
  GNOMON_DML_DATA_DIR="${PROJECT_SOURCE_DIR}/models/data"
  GNOMON_DML_GENERATOR="${PROJECT_SOURCE_DIR}/models/dml/tools/gen_large_dml.py")

# One right-hand side per vehicle and the Jacobian (AD, colored FD, plain FD), from real states.
gnomon_add_bench(eom_bench eom_bench.cpp)
target_link_libraries(eom_bench PRIVATE gnomon_scenario)

# Gravitation per evaluation: J2 before and after planets became data, harmonics by degree.
gnomon_add_bench(gravity_bench gravity_bench.cpp)
target_link_libraries(gravity_bench PRIVATE gnomon_environment)

# The Monte Carlo throughput figure (docs/montecarlo.md): `cmake --build build --target mc_bench`
# runs scripts/mc_bench.sh 1000 2 with this build's gnomon. Not a test: it takes tens of seconds.
add_custom_target(mc_bench
  COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon>
          bash ${PROJECT_SOURCE_DIR}/scripts/mc_bench.sh 1000 2
  DEPENDS gnomon USES_TERMINAL)

# Forward sensitivities for 10 parameters of case 13.1 against the plain run (docs/sensitivity.md).
gnomon_add_bench(sensitivity_bench sensitivity_bench.cpp)
target_link_libraries(sensitivity_bench PRIVATE gnomon_sensitivity)

# The adjoint gradient by F16_aero's 744 table points of case 13.1 against the plain run
# (docs/adjoint.md).
gnomon_add_bench(adjoint_bench adjoint_bench.cpp)
target_link_libraries(adjoint_bench PRIVATE gnomon_adjoint)
