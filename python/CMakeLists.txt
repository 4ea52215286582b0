# The Python package obs_track (docs/guide/python.md): readers of the CSV outputs, the figures
# (python3 -m obs_track.plot) and, compiled here with pybind11, the simulator itself
# (obs_track._core). Built into ${PROJECT_BINARY_DIR}/python/obs_track/, so that after the build
#   PYTHONPATH=build/python python3 -c "import obs_track"
# works, and installed into Debian's layout (/usr/lib/python3/dist-packages/obs_track/).
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise:
# Debian's python3-numpy, -pandas and -matplotlib load only under it (a python3 earlier on PATH,
# pyenv's say, may lack them and build a module they cannot import).

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# AUTO (the default) decides at every configure, so that installing pybind11 later is picked up
# without clearing the cache; ON insists (an error without them), OFF skips.
set(OBS_TRACK_BUILD_PYTHON AUTO CACHE STRING
    "Build the Python package obs_track: AUTO (when pybind11-dev and python3-dev are found), ON or OFF")
set_property(CACHE OBS_TRACK_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(_obs_track_python_found OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(_obs_track_python_found ON)
endif()
if(OBS_TRACK_BUILD_PYTHON STREQUAL "AUTO")
  if(NOT _obs_track_python_found)
    message(STATUS "obs_track: the Python package is skipped: needs Python 3 with its headers (python3-dev) "
                   "and pybind11 (pybind11-dev); scripts/setup.sh installs them")
    return()
  endif()
elseif(NOT OBS_TRACK_BUILD_PYTHON)
  message(STATUS "obs_track: the Python package is skipped (OBS_TRACK_BUILD_PYTHON=${OBS_TRACK_BUILD_PYTHON})")
  return()
elseif(NOT _obs_track_python_found)
  message(FATAL_ERROR "OBS_TRACK_BUILD_PYTHON=ON needs Python 3 with its headers (python3-dev) and pybind11 "
                      "(pybind11-dev)")
endif()
message(STATUS "obs_track: the Python package is built for ${Python3_EXECUTABLE} (${Python3_VERSION}, pybind11 "
               "${pybind11_VERSION}) into ${PROJECT_BINARY_DIR}/python/obs_track")

set(OBS_TRACK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(obs_track_python_core MODULE src/core.cpp)
set_target_properties(obs_track_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${OBS_TRACK_PYTHON_DIR}/obs_track)
target_link_libraries(obs_track_python_core PRIVATE obs_track_lib)
target_compile_options(obs_track_python_core PRIVATE -Wall -Wextra)
# obs_track_lib is a static library linked into a shared module.
set_target_properties(obs_track_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python modules, copied beside the compiled one at build time (an edit is picked up by
# the next build), and the output columns' units (docs/reference/src/columns.txt) as package data.
file(GLOB OBS_TRACK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/obs_track/*.py)
set(_obs_track_py_outputs)
foreach(src ${OBS_TRACK_PY_SOURCES} ${PROJECT_SOURCE_DIR}/docs/reference/src/columns.txt)
  get_filename_component(name ${src} NAME)
  set(out ${OBS_TRACK_PYTHON_DIR}/obs_track/${name})
  add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${out} DEPENDS ${src} VERBATIM)
  list(APPEND _obs_track_py_outputs ${out})
endforeach()
add_custom_target(obs_track_python ALL DEPENDS ${_obs_track_py_outputs} obs_track_python_core)
# The interpreter the package is built for, as build/python/bin/python3: the documentation's
# shell blocks (scripts/run-doc-blocks.sh) run `python3` as this one.
file(MAKE_DIRECTORY ${OBS_TRACK_PYTHON_DIR}/bin)
file(CREATE_LINK ${Python3_EXECUTABLE} ${OBS_TRACK_PYTHON_DIR}/bin/python3 SYMBOLIC)

set(OBS_TRACK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package is installed, relative to the prefix (Debian: lib/python3/dist-packages)")
install(TARGETS obs_track_python_core LIBRARY DESTINATION ${OBS_TRACK_PYTHON_INSTALL_DIR}/obs_track)
install(FILES ${_obs_track_py_outputs} DESTINATION ${OBS_TRACK_PYTHON_INSTALL_DIR}/obs_track)
# The Debian package's Depends for this package (packaging/Debian.cmake): the compiled module
# loads only into the Python it was built for (its name carries the ABI, _core.cpython-311-...so),
# so that minor version, as dh_python3 writes it; and numpy, which the module imports for a run's
# timeseries (obs_track.run keeps them by default) and format_numbers. pandas, matplotlib and
# PyYAML (the readers and figures) are only recommended.
math(EXPR _obs_track_python_next_minor "${Python3_VERSION_MINOR} + 1")
set(OBS_TRACK_PYTHON_DEB_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${_obs_track_python_next_minor}), python3-numpy"
    PARENT_SCOPE)

if(OBS_TRACK_BUILD_TESTS)
  # pytest under the same interpreter, on the package of this build tree; a test whose Python
  # modules are missing prints "skipped: needs ..." and is reported skipped (77).
  foreach(part bindings readers plot)
    add_test(NAME python_${part}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${part}.py)
    set_tests_properties(python_${part} PROPERTIES
      SKIP_RETURN_CODE 77 TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${OBS_TRACK_PYTHON_DIR};OBS_TRACK_CLI=$<TARGET_FILE:obs_track>;OBS_TRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
