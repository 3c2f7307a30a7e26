# apps/ holds executables only: the `gnomon` CLI.
add_executable(gnomon
  gnomon/main.cpp
  gnomon/cmd_bench.cpp
  gnomon/cmd_converge.cpp
  gnomon/cmd_dml.cpp
  gnomon/cmd_gradient.cpp
  gnomon/cmd_help.cpp
  gnomon/cmd_linearize.cpp
  gnomon/cmd_mc.cpp
  gnomon/cmd_run.cpp
  gnomon/cmd_sensitivity.cpp
  gnomon/cmd_trim.cpp
  gnomon/cmd_validate.cpp
  gnomon/cmd_vehicle.cpp
  gnomon/dml_check.cpp
  gnomon/dml_eval.cpp
  gnomon/dml_info.cpp
  gnomon/dml_sweep.cpp
  gnomon/mc_support.cpp
  gnomon/run_support.cpp
  gnomon/command_line.cpp
  gnomon/solver_options.cpp
  gnomon/steady_trim_report.cpp
)
target_link_libraries(gnomon PRIVATE gnomon_scenario gnomon_validation gnomon_dml gnomon_studies
                      gnomon_views gnomon_montecarlo gnomon_linearize
                      gnomon_sensitivity gnomon_adjoint Boost::program_options)
target_compile_definitions(gnomon PRIVATE GNOMON_VERSION="${PROJECT_VERSION}")
# The executable sits at build/gnomon, as the README promises.
set_target_properties(gnomon PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

