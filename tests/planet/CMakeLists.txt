# Planets, gravity models and stop conditions through the runner, against closed forms.
foreach(name two_body_test j2_node_test flat_test coriolis_test bundled_cases_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gnomon_scenario GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} TEST_PREFIX planet. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()
add_test(NAME planet.cli_errors
         COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon>
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_planet_errors.sh)
