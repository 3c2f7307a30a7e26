add_executable(gnomon_environment_tests gravity_test.cpp atmosphere_test.cpp
                                        atmosphere_models_test.cpp wind_test.cpp
                                        profile_table_test.cpp harmonics_test.cpp planet_test.cpp)
target_link_libraries(gnomon_environment_tests PRIVATE gnomon_environment GTest::gtest_main)
target_compile_definitions(gnomon_environment_tests
                           PRIVATE GNOMON_ENVIRONMENT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(gnomon_environment_tests)
