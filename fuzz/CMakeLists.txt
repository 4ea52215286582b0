# The libFuzzer targets (OBS_TRACK_BUILD_FUZZERS=ON, clang only; scripts/fuzz.sh builds and
# runs them). The library is built with -fsanitize=fuzzer-no-link,address,undefined by the top
# level, so the fuzzer sees coverage of our code and every memory or UB error is a crash.
add_executable(scenario_loader_fuzzer scenario_loader_fuzzer.cpp)
target_link_libraries(scenario_loader_fuzzer PRIVATE obs_track_lib)
target_compile_options(scenario_loader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_loader_fuzzer PRIVATE -fsanitize=fuzzer)

# The sweep-file reader and planner; its inputs name a base scenario of the source tree.
add_executable(sweep_file_fuzzer sweep_file_fuzzer.cpp)
target_link_libraries(sweep_file_fuzzer PRIVATE obs_track_lib)
target_compile_definitions(sweep_file_fuzzer PRIVATE OBS_TRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(sweep_file_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(sweep_file_fuzzer PRIVATE -fsanitize=fuzzer)

# The data files beside the scenarios: a track, the paper's values, a sweep directory's own files.
add_executable(data_file_fuzzer data_file_fuzzer.cpp)
target_link_libraries(data_file_fuzzer PRIVATE obs_track_lib)
target_compile_options(data_file_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(data_file_fuzzer PRIVATE -fsanitize=fuzzer)
