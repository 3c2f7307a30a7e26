add_executable(gnomon_core_tests geodesy_test.cpp rotation_test.cpp text_test.cpp units_test.cpp)
target_link_libraries(gnomon_core_tests PRIVATE gnomon_core GTest::gtest_main)
gtest_discover_tests(gnomon_core_tests)
