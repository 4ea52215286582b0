#!/usr/bin/env bash
# Configures and builds obs_track (Release) into build/ (or $OBS_TRACK_BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${OBS_TRACK_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOBS_TRACK_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j "$(nproc)"
