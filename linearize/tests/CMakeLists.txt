add_executable(linearize_test flight_states_test.cpp linearize_test.cpp modes_test.cpp)
target_link_libraries(linearize_test PRIVATE gnomon_linearize GTest::gtest_main)
target_compile_definitions(linearize_test PRIVATE GNOMON_SOURCE_DIR="${GNOMON_SOURCE_DIR}")
gtest_discover_tests(linearize_test DISCOVERY_TIMEOUT 60)
