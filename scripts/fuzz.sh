#!/usr/bin/env bash
# Fuzzes the scenario loader and validator for SECONDS (default 60) with libFuzzer, ASan and
# UBSan: builds build-fuzz/ (or $OBS_TRACK_FUZZ_BUILD_DIR) with clang, seeds the corpus with the
# bundled scenarios, configs and past findings, and fails if the fuzzer finds anything.
# Findings are written to build-fuzz/artifacts/; each one becomes a regression test when copied
# to tests/fuzz_regressions/ (test_fuzz_regressions.cpp replays every file there).
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${OBS_TRACK_FUZZ_BUILD_DIR:-$root/build-fuzz}"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DOBS_TRACK_BUILD_TESTS=OFF -DOBS_TRACK_BUILD_FUZZERS=ON >/dev/null
cmake --build "$build" --target scenario_loader_fuzzer -j "$(nproc)"

# The corpus grows across runs in the build directory; the seeds are copied in every time.
corpus="$build/corpus"
mkdir -p "$corpus" "$build/artifacts"
while IFS= read -r -d '' seed; do
  relative="${seed#"$root"/}"
  cp -f "$seed" "$corpus/seed_${relative//\//_}"
done < <(find "$root/scenarios" "$root/configs" "$root/tests/fuzz_regressions" -type f ! -name README.md -print0)

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$build/fuzz/scenario_loader_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=16384 -dict="$root/fuzz/scenario.dict" -artifact_prefix="$build/artifacts/" \
  -print_final_stats=1 "$corpus"
