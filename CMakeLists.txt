cmake_minimum_required(VERSION 3.25)
project(obs_track VERSION 0.1.0 LANGUAGES CXX)

option(OBS_TRACK_BUILD_TESTS "Build the Catch2 test suite" ON)
option(OBS_TRACK_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

set(OBS_TRACK_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(OBS_TRACK_TOP_LEVEL ON)
endif()

if(OBS_TRACK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OBS_TRACK_BUILD_FUZZERS needs clang's libFuzzer: configure with CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  # Everything is instrumented for coverage and checked by ASan and UBSan; any report is a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Each registry's includes, from its list (cmake/RegisteredParts.cmake): a new part is its files
# and its one line.
include(cmake/RegisteredParts.cmake)
obs_track_registered_includes(LIST src/obs_track/control/barriers/barrier_kind.hpp MACRO OBS_TRACK_BARRIERS
  ARGUMENT 1 PATTERN obs_track/control/barriers/@NAME@_barrier_part.hpp OUTPUT obs_track/generated/barrier_parts.hpp)
obs_track_registered_includes(LIST src/obs_track/vehicles/vehicle_kind.hpp MACRO OBS_TRACK_VEHICLES
  ARGUMENT 1 PATTERN obs_track/vehicles/@NAME@/@NAME@_part.hpp OUTPUT obs_track/generated/vehicle_parts.hpp)
obs_track_registered_includes(LIST src/obs_track/targets/target_kind.hpp MACRO OBS_TRACK_TARGET_PATHS
  ARGUMENT 3 PATTERN obs_track/targets/@NAME@.hpp OUTPUT obs_track/generated/target_paths.hpp)
obs_track_registered_includes(LIST src/obs_track/control/nominal_kind.hpp MACRO OBS_TRACK_NOMINALS
  ARGUMENT 2 PATTERN obs_track/control/@NAME@.hpp OUTPUT obs_track/generated/nominal_params.hpp SKIP NoNominalParams)
obs_track_registered_includes(LIST src/obs_track/estimation/estimator_kind.hpp MACRO OBS_TRACK_ESTIMATORS
  ARGUMENT 2 PATTERN obs_track/estimation/@NAME@.hpp OUTPUT obs_track/generated/estimator_params.hpp SKIP NoEstimatorParams)

file(GLOB_RECURSE OBS_TRACK_LIB_SOURCES CONFIGURE_DEPENDS src/obs_track/*.cpp)
add_library(obs_track_lib STATIC ${OBS_TRACK_LIB_SOURCES})
target_include_directories(obs_track_lib PUBLIC ${PROJECT_SOURCE_DIR}/src ${OBS_TRACK_GENERATED_INCLUDE_DIR})
target_compile_features(obs_track_lib PUBLIC cxx_std_20)
target_compile_definitions(obs_track_lib PUBLIC OBS_TRACK_VERSION="${PROJECT_VERSION}")
target_link_libraries(obs_track_lib
  PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          NLopt::nlopt)

if(OBS_TRACK_TOP_LEVEL)
  # No -ffast-math: golden numbers depend on strict IEEE arithmetic.
  target_compile_options(obs_track_lib PRIVATE -Wall -Wextra -Wpedantic)
endif()

file(GLOB OBS_TRACK_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(obs_track ${OBS_TRACK_CLI_SOURCES})
target_link_libraries(obs_track PRIVATE obs_track_lib CLI11::CLI11)
if(OBS_TRACK_TOP_LEVEL)
  target_compile_options(obs_track PRIVATE -Wall -Wextra -Wpedantic)
endif()
# The bare-integration program of `obs_track bench --process` (src/floor/floor_main.cpp): the
# run's plant under its recorded inputs and nothing else, as a whole process. Built beside
# obs_track for the benchmark; not installed.
add_executable(obs_track_floor src/floor/floor_main.cpp)
target_link_libraries(obs_track_floor PRIVATE obs_track_lib)
add_dependencies(obs_track obs_track_floor)

# Installed in the usual places: the program, its configs and bundled scenarios, the cluster
# script, and the documentation (docs/guide/installing.md); the Python package (readers,
# figures, the simulator's bindings) by python/CMakeLists.txt.
include(GNUInstallDirs)
# The documentation goes to share/doc/obs-track, the Debian package's name (Debian policy: the doc
# directory is /usr/share/doc/PACKAGE, and a package name has no underscore), not to GNUInstallDirs'
# default DATAROOTDIR/doc/PROJECT_NAME. GNUInstallDirs caches an empty CMAKE_INSTALL_DOCDIR and
# derives the default at each configure, so this also moves an existing build tree's; a
# -DCMAKE_INSTALL_DOCDIR=... still wins.
if("$CACHE{CMAKE_INSTALL_DOCDIR}" STREQUAL "")
  set(CMAKE_INSTALL_DOCDIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/obs-track")
  GNUInstallDirs_get_absolute_install_dir(CMAKE_INSTALL_FULL_DOCDIR CMAKE_INSTALL_DOCDIR DOCDIR)
endif()
install(TARGETS obs_track RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios configs DESTINATION ${CMAKE_INSTALL_DATADIR}/obs_track)
install(PROGRAMS scripts/sweep-slurm.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/obs_track/scripts)
install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs PATTERN "src" EXCLUDE PATTERN "data" EXCLUDE)

if(OBS_TRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(OBS_TRACK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

add_subdirectory(python)

# The Debian package (cd build && cpack -G DEB): last, since it depends on whether python/ builds.
include(packaging/Debian.cmake)
