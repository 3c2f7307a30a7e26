# The F-16 as a vehicle file (vehicles/f16*.vehicle) against the compiled F-16 it replaced:
# every F-16 case's trim, final state, r, r_w and linearisation to 1e-9 relative of the
# reference recorded from the compiled F-16 before its removal (data/compiled_f16_reference.txt,
# issue 16).
add_executable(f16_file_test f16_file_test.cpp)
target_link_libraries(f16_file_test PRIVATE gnomon_scenario gnomon_linearize GTest::gtest_main)
target_include_directories(f16_file_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(f16_file_test PRIVATE GNOMON_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
  GNOMON_F16FILE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(f16_file_test TEST_PREFIX f16file. DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# The file F-16 against its data and NASA's participants: mass properties, moment transfer,
# control law, AD derivatives, allocations, level trim (the compiled F-16's own tests, ported).
add_executable(f16_physics_test f16_physics_test.cpp)
target_link_libraries(f16_physics_test PRIVATE gnomon_scenario GTest::gtest_main)
target_include_directories(f16_physics_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(f16_physics_test PRIVATE
  GNOMON_F16_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/f16")
gtest_discover_tests(f16_physics_test TEST_PREFIX f16file. DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# `gnomon trim` of a vehicle file's level trim: case 11 flown by vehicles/f16.vehicle trims to
# the participants' pitch, reported beside theirs; a [trim] key the level trim does not take is
# a one-line error naming the case file, exit status 2.
add_test(NAME f16file.cli.trim COMMAND gnomon trim atmos_11)
set_tests_properties(f16file.cli.trim PROPERTIES PASS_REGULAR_EXPRESSION
  "pitch 2\\.6389[0-9]* deg  long_stick_trim 0\\.[0-9]+  throttle_trim 0\\.[0-9]+.*Atmos_11_sim_05  t = 0 pitch 2\\.638926")
add_test(NAME f16file.cli.level_trim_keys COMMAND sh -c
  "$<TARGET_FILE:gnomon> run atmos_11 --set trim.airspeed_kt=300 -o ${CMAKE_CURRENT_BINARY_DIR}/level_trim_keys.csv 2>&1; test $? -eq 2")
set_tests_properties(f16file.cli.level_trim_keys PROPERTIES PASS_REGULAR_EXPRESSION
  "atmos_11\\.case:[0-9]+: \\[trim\\]: f16 trims for level flight at the initial point .*only tolerance and max_iterations apply")

# The tool that recorded data/compiled_f16_reference.txt (see its header); not a test.
add_executable(f16_record_reference record_reference.cpp)
target_link_libraries(f16_record_reference PRIVATE gnomon_scenario gnomon_linearize)
target_include_directories(f16_record_reference PRIVATE ${PROJECT_SOURCE_DIR})

# A case still written for the removed compiled F-16 (type = f16): one line naming the file and
# the line of type = f16 and the vehicle file to fly instead, exit status 2, no output file.
add_test(NAME f16file.cli.type_f16_refused COMMAND sh -c
  "rm -f ${CMAKE_CURRENT_BINARY_DIR}/type_f16.csv; $<TARGET_FILE:gnomon> run ${CMAKE_CURRENT_SOURCE_DIR}/data/old_type_f16.case -o ${CMAKE_CURRENT_BINARY_DIR}/type_f16.csv 2>&1; test $? -eq 2 && test ! -e ${CMAKE_CURRENT_BINARY_DIR}/type_f16.csv && echo no-output")
set_tests_properties(f16file.cli.type_f16_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "old_type_f16\\.case:10: type: the compiled F-16 \\(type = f16\\) is gone; use file = vehicles/f16\\.vehicle .*no-output")
