# Every bundled case inside NASA's participant envelope (r <= 1 on every key column).
add_executable(envelope_test envelope_test.cpp)
target_link_libraries(envelope_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(envelope_test TEST_PREFIX cases. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(linear_algebra_test linear_algebra_test.cpp)
target_link_libraries(linear_algebra_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(linear_algebra_test TEST_PREFIX cases. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The slow sweep: every case with every integrator and a range of tolerances (ctest -L slow).
add_executable(sweep_test sweep_test.cpp)
target_link_libraries(sweep_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(sweep_test TEST_PREFIX sweep. DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS slow TIMEOUT 1800)
