add_executable(gnomon_dml_tests
  allocation_test.cpp
  check_cases_test.cpp
  cli_check_sweep_test.cpp
  cli_test.cpp
  conformance_test.cpp
  fuse_operands_test.cpp
  hand_values_test.cpp
  jacobian_test.cpp
  large_model_test.cpp
  malformed_test.cpp
  metadata_test.cpp
  synthetic_test.cpp
  tap_chain_test.cpp
  table_test.cpp
  uncertainty_test.cpp
  variable_flags_test.cpp
  ${PROJECT_SOURCE_DIR}/apps/gnomon/cmd_dml.cpp
  ${PROJECT_SOURCE_DIR}/apps/gnomon/dml_check.cpp
  ${PROJECT_SOURCE_DIR}/apps/gnomon/dml_eval.cpp
  ${PROJECT_SOURCE_DIR}/apps/gnomon/dml_info.cpp
  ${PROJECT_SOURCE_DIR}/apps/gnomon/dml_sweep.cpp)
target_link_libraries(gnomon_dml_tests PRIVATE gnomon_dml gnomon_studies GTest::gtest_main)
target_compile_definitions(gnomon_dml_tests PRIVATE
  GNOMON_DML_DATA_DIR="${PROJECT_SOURCE_DIR}/models/data"
  GNOMON_DML_CONFORMANCE_DIR="${PROJECT_SOURCE_DIR}/models/dml/conformance"
  GNOMON_DML_GENERATOR="${PROJECT_SOURCE_DIR}/models/dml/tools/gen_large_dml.py")
gtest_discover_tests(gnomon_dml_tests)
