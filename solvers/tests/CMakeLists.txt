# One executable per test file: the conformance suite every registered method passes, the
# linear-solver agreement of the implicit ones, and what is specific to one family.
foreach(name conformance linear_solvers sundials_adapter fd_jacobian arkode ida radau5
        radau5_roots erk_compensated)
  add_executable(${name}_test ${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE gnomon_solvers GTest::gtest_main)
  gtest_discover_tests(${name}_test)
endforeach()
