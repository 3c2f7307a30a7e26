# Studies built on scenarios: convergence, benchmarks, the validation report, and their files
# (CSV, JSON, HTML, gnuplot PNGs). The `gnomon converge/bench/validate --all` commands are thin
# wrappers over this library, so the tests can check the numbers without parsing terminal text.
add_library(gnomon_studies STATIC
  base64.cpp
  bench_loop.cpp
  bench_output.cpp
  case_report.cpp
  convergence.cpp
  convergence_output.cpp
  csv_writer.cpp
  format.cpp
  gnuplot.cpp
  grid.cpp
  json_writer.cpp
  number_list.cpp
  progress.cpp
  report_html.cpp
  report_plots.cpp
  stats_json.cpp
  validation_report.cpp
)
target_link_libraries(gnomon_studies PUBLIC gnomon_scenario gnomon_validation)
# The library's former name, for branches that still link it.
add_library(gnomon_harness ALIAS gnomon_studies)
