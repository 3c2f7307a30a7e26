# Every bundled case's final state and r against the values before a refactor
# (scripts/capture_baseline.sh).
add_executable(final_states_test final_states_test.cpp)
target_link_libraries(final_states_test PRIVATE gnomon_scenario GTest::gtest_main)
target_compile_definitions(final_states_test
                           PRIVATE GNOMON_BASELINE_CSV="${CMAKE_CURRENT_SOURCE_DIR}/final_states.csv")
gtest_discover_tests(final_states_test TEST_PREFIX baseline.)
