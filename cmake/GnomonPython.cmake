# Finds what the Python module (python/) needs: Debian's own interpreter, its headers, NumPy
# and pybind11. The interpreter is named explicitly because a pyenv or virtualenv python3 earlier
# in PATH would otherwise be picked, and a module built for it does not import into
# /usr/bin/python3 (nor the other way round). -DPython3_EXECUTABLE=... chooses another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
set(Python3_FIND_STRATEGY LOCATION)
set(Python3_FIND_VIRTUALENV STANDARD)
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
# pybind11 then uses the Python3 found above (FindPython mode) instead of searching again.
set(PYBIND11_FINDPYTHON ON)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

if(Python3_FOUND AND pybind11_FOUND)
  set(gnomon_python_default ON)
else()
  set(gnomon_python_default OFF)
endif()
option(GNOMON_BUILD_PYTHON "Build the Python module (ON when pybind11, NumPy and Python are found)"
       ${gnomon_python_default})
if(GNOMON_BUILD_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "GNOMON_BUILD_PYTHON=ON needs Python 3 with its headers and NumPy "
                        "(python3-dev python3-numpy) and pybind11 (pybind11-dev); found "
                        "Python3: ${Python3_FOUND}, pybind11: ${pybind11_FOUND}")
  endif()
  message(STATUS "Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
                 "pybind11 ${pybind11_VERSION}")
  # The static libraries are linked into a shared extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
