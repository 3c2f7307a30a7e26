# The study harness: convergence orders, the benchmark loop and its files, the validation report
# against `validate`, and the CLI with and without gnuplot.
add_executable(test_harness
  convergence_test.cpp
  bench_test.cpp
  report_test.cpp
  writers_test.cpp
)
target_link_libraries(test_harness PRIVATE gnomon_studies GTest::gtest_main)
gtest_discover_tests(test_harness TEST_PREFIX harness. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_test(NAME harness.cli
         COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon>
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_harness.sh)
set_tests_properties(harness.cli PROPERTIES TIMEOUT 60)
