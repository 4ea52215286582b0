#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ (or $OBS_TRACK_ASAN_BUILD_DIR) and runs it; any report fails the test it came from.
#
# Debug (assertions on, Eigen's bounds checks included) with -O1: at -O0 Eigen and CVODE make
# the Monte Carlo regressions several times slower, and -O1 keeps every sanitizer check.
# The regressions run in full here too (same seeds as the Release suite).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${OBS_TRACK_ASAN_BUILD_DIR:-$root/build-asan}"
flags="-O1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
# The Python package stays out: its module would carry the sanitizers' runtime into a Python
# that was not started with it (which ASan refuses); the Release suite tests it.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DOBS_TRACK_BUILD_TESTS=ON -DOBS_TRACK_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j "$(nproc)"
cd "$build"
# halt_on_error/abort: the first report ends the process with a failure, so ctest sees it.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --output-on-failure -j "$(nproc)"
