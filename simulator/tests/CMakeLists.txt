add_executable(run_loop_test run_loop_test.cpp)
target_link_libraries(run_loop_test PRIVATE gnomon_simulator GTest::gtest_main)
gtest_discover_tests(run_loop_test)

add_executable(turbulence_statistics_test turbulence_statistics_test.cpp)
target_link_libraries(turbulence_statistics_test PRIVATE gnomon_simulator gnomon_environment
                      GTest::gtest_main)
gtest_discover_tests(turbulence_statistics_test)
