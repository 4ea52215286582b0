#!/usr/bin/env bash
# Configures and builds obs_track (Release) into build/ (or $OBS_TRACK_BUILD_DIR), with the test
# suite unless --no-tests is given (scripts/reproduce.sh needs only the program).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${OBS_TRACK_BUILD_DIR:-$root/build}"
tests=ON
[ "${1:-}" = "--no-tests" ] && tests=OFF
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOBS_TRACK_BUILD_TESTS=$tests >/dev/null
cmake --build "$build" -j "$(nproc)"
