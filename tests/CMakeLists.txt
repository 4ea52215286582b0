find_package(Catch2 2.13 REQUIRED)
include(Catch)

# tests/ mirrors src/: a part's tests sit in the folder of its source (tests/vehicles/auv/ for
# src/obs_track/vehicles/auv/), the CLI's in cli/, the goldens' in regression/. Every test_*.cpp
# anywhere below is part of the one test program, and every *_fixture.cpp (a part registering its
# fixture for the contracts stamped over every part), so a new test file needs no line here.
file(GLOB_RECURSE OBS_TRACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_fixture.cpp)
add_executable(obs_track_tests main.cpp ${OBS_TRACK_TEST_SOURCES})
target_link_libraries(obs_track_tests PRIVATE obs_track_lib Catch2::Catch2)
# The helpers shared by the tests (support/): `#include "test_support.hpp"` from any folder.
target_include_directories(obs_track_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
# The fuzzer's properties, replayed on its past findings (test_fuzz_regressions.cpp).
target_include_directories(obs_track_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
# Tests find bundled scenarios, golden files and the CLI through these paths.
target_compile_definitions(obs_track_tests PRIVATE
  OBS_TRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OBS_TRACK_CLI="$<TARGET_FILE:obs_track>")
add_dependencies(obs_track_tests obs_track)
# A hang (a parser loop, say) fails its test instead of holding CI: the slowest test takes
# under a minute in Release and about ten times that under the sanitizers.
catch_discover_tests(obs_track_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES TIMEOUT 900)

# scripts/sweep-slurm.sh under a real single-node Slurm (munge, slurmctld, slurmd from Debian,
# which scripts/setup.sh installs); skipped (77) where it cannot run (not root).
add_test(NAME slurm_job_array
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-slurm.sh ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The documentation: the shell blocks of the README and the guides run as written;
# the generated reference and the results pages match the program and their data; every link
# stays inside the repository; the installed program and the Debian package run a scenario.
find_program(OBS_TRACK_PYTHON3 python3 REQUIRED)
file(GLOB OBS_TRACK_GUIDES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/guide/*.md)
add_test(NAME docs_shell_blocks
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-doc-blocks.sh $<TARGET_FILE:obs_track>
                 ${PROJECT_SOURCE_DIR}/README.md ${OBS_TRACK_GUIDES})
add_test(NAME docs_reference_current
         COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/gen-reference.py $<TARGET_FILE:obs_track> --check)
add_test(NAME docs_results_current
         COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render-results.py --check)
# The calibration study's page and its scenario set match their data (docs/results/calibration.md,
# scenarios/paper-calibrated/; scripts/calibrate.sh makes all three). The scenario writer needs
# PyYAML, which Debian's python3 has (python3-yaml).
set(OBS_TRACK_DEBIAN_PYTHON3 ${OBS_TRACK_PYTHON3})
if(EXISTS /usr/bin/python3)
  set(OBS_TRACK_DEBIAN_PYTHON3 /usr/bin/python3)
endif()
add_test(NAME docs_calibration_current
         COMMAND ${OBS_TRACK_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render-calibration.py --check)
# The target-localization study's page matches its data (docs/results/localization.md;
# scripts/localization-study.sh makes the data, scripts/render-localization.py the page and its figure).
add_test(NAME docs_localization_current
         COMMAND ${OBS_TRACK_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render-localization.py --check)
add_test(NAME docs_teams_current
         COMMAND ${OBS_TRACK_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/render-teams.py --check)
add_test(NAME calibration_scenarios_current
         COMMAND ${OBS_TRACK_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/calibration-scenarios.py --check)
add_test(NAME docs_self_contained COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-docs.py)
# Every script passes user text (paths, labels, values) on quoted or validated: shellcheck over
# scripts/*.sh at every severity, notes included (an unquoted expansion, SC2086, is a note), none
# allowed but where a directive says why (skipped when shellcheck is absent; setup.sh installs it).
file(GLOB OBS_TRACK_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/*.sh)
add_test(NAME scripts_shellcheck
         COMMAND sh -c "command -v shellcheck >/dev/null || { echo 'skipped: needs shellcheck'; exit 77; }; shellcheck -S info \"$@\"" sh ${OBS_TRACK_SCRIPTS})
set_tests_properties(scripts_shellcheck PROPERTIES SKIP_RETURN_CODE 77)
# And the scripts run from a copy of the tree in a path with spaces and a quote, the executable in
# a directory with a space (scripts/test-spaced-path.sh lists which and why).
add_test(NAME scripts_from_a_spaced_path
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-spaced-path.sh ${PROJECT_BINARY_DIR} ${OBS_TRACK_DEBIAN_PYTHON3})
# A results page states no number its data does not give: the typed numbers of every template,
# renderer and hand-written record page (scripts/check-page-numbers.py), and the check itself
# on constructed sources with known answers.
add_test(NAME docs_numbers_from_data COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-page-numbers.py)
add_test(NAME docs_numbers_self_test COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-page-numbers.py --self-test)
add_test(NAME install_staging COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(docs_shell_blocks docs_reference_current install_staging PROPERTIES TIMEOUT 600)
# The guides' blocks draw figures and call obs_track from Python: a build without the Python
# package (the sanitizer build, OBS_TRACK_BUILD_PYTHON=OFF) reports the test skipped; the
# Release build runs it.
set_tests_properties(docs_shell_blocks PROPERTIES SKIP_RETURN_CODE 77
                     ENVIRONMENT "OBS_TRACK_HAVE_PYTHON=$<TARGET_EXISTS:obs_track_python_core>")

# The re-baselining policy's guard logic (scripts/guards.py, docs/guide/testing.md "Golden values
# and re-baselining") on fabricated inputs; the full guards run in scripts/rebaseline.sh.
add_test(NAME golden_guards COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/regression/test_guards.py)

# A vehicle with its own folder is named in code only there and in its registration line
# (docs/guide/extending.md, "A new vehicle").
add_test(NAME vehicle_registry_isolation
         COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/vehicles/test_registry_isolation.py)
# The include directions between the layers of src/obs_track (tests/architecture/test_layering.py).
add_test(NAME source_layering
         COMMAND ${OBS_TRACK_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/architecture/test_layering.py)
