add_executable(case_file_test case_file_test.cpp)
target_link_libraries(case_file_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(case_file_test TEST_PREFIX runner.)

add_executable(output_test output_test.cpp)
target_link_libraries(output_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(output_test TEST_PREFIX runner.)

add_executable(jacobian_slices_test jacobian_slices_test.cpp)
target_link_libraries(jacobian_slices_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(jacobian_slices_test TEST_PREFIX runner.)

add_executable(output_grid_test output_grid_test.cpp)
target_link_libraries(output_grid_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(output_grid_test TEST_PREFIX runner.)

add_executable(turbulence_case_test turbulence_case_test.cpp)
target_link_libraries(turbulence_case_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(turbulence_case_test TEST_PREFIX runner.)

find_package(Threads REQUIRED)
add_executable(concurrent_runs_test concurrent_runs_test.cpp)
target_link_libraries(concurrent_runs_test PRIVATE gnomon_scenario Threads::Threads GTest::gtest_main)
gtest_discover_tests(concurrent_runs_test TEST_PREFIX runner.)

add_executable(vehicle_cache_test vehicle_cache_test.cpp)
target_link_libraries(vehicle_cache_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(vehicle_cache_test TEST_PREFIX runner.)

add_executable(dml_parameters_test dml_parameters_test.cpp)
target_link_libraries(dml_parameters_test PRIVATE gnomon_scenario GTest::gtest_main)
gtest_discover_tests(dml_parameters_test TEST_PREFIX runner.)
