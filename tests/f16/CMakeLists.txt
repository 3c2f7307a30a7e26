# The F-16 cases (11, 12, 13.1-13.4, 15, 16), flown by vehicles/f16*.vehicle: whole cases
# against NASA's envelope, the event log of the command steps and the trim CLI (the vehicle's
# own physics tests are tests/f16file/f16_physics_test.cpp).

add_executable(f16_cases_test f16_cases_test.cpp)
target_link_libraries(f16_cases_test PRIVATE gnomon_scenario GTest::gtest_main)
target_compile_definitions(f16_cases_test PRIVATE GNOMON_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(f16_cases_test TEST_PREFIX "f16." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# The CLI: `gnomon trim` prints the trim against the participants; an impossible trim exits 2
# with a one-line error naming the file.
add_test(NAME f16.cli.trim_case11 COMMAND gnomon trim atmos_11)
set_tests_properties(f16.cli.trim_case11 PROPERTIES PASS_REGULAR_EXPRESSION
  "pitch 2\\.6389[0-9]* deg.*Atmos_11_sim_05  t = 0 pitch 2\\.638926")
add_test(NAME f16.cli.no_trim COMMAND sh -c
  "$<TARGET_FILE:gnomon> run ${CMAKE_CURRENT_SOURCE_DIR}/data/no_trim_60fps.case -o ${CMAKE_CURRENT_BINARY_DIR}/no_trim.csv 2>&1; test $? -eq 2")
set_tests_properties(f16.cli.no_trim PROPERTIES PASS_REGULAR_EXPRESSION
  "no_trim_60fps\\.case:[0-9]+: \\[trim\\]: trim: .* saturated")
