# DAVE-ML (AIAA S-119) reader, checker and compiled evaluator.
add_library(gnomon_dml STATIC
  evaluate.cpp
  fuse_operands.cpp
  gridded_table.cpp
  loader.cpp
  mathml.cpp
  model.cpp
  scatter_build.cpp
  scattered_table.cpp
  spline.cpp
  uncertainty.cpp
  perturbation.cpp
  table.cpp
  xml.cpp)
# Debian's libqhull-dev ships the reentrant library (libqhull_r) with its headers.
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
target_include_directories(gnomon_dml PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(gnomon_dml PUBLIC gnomon_core PRIVATE LibXml2::LibXml2 ${QHULL_R_LIBRARY})

add_subdirectory(tests)
