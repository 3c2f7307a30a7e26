# The level trim (level_flight.hpp) needs a vehicle file to trim: tests/f16file/f16_physics_test.cpp
# trims the F-16's at cases 11, 12, 15 and 16.
add_executable(steady_flight_test steady_flight_test.cpp)
target_link_libraries(steady_flight_test PRIVATE gnomon_trim GTest::gtest_main)
target_compile_definitions(steady_flight_test PRIVATE
  GNOMON_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/data")
gtest_discover_tests(steady_flight_test TEST_PREFIX "trim.")
