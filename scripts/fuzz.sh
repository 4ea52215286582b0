#!/usr/bin/env bash
# Fuzzes every reader for SECONDS each (default 60) with libFuzzer, ASan and UBSan: the scenario
# loader and validator, the sweep-file reader and planner, and the data files beside them (a
# recorded track, the paper's values, a sweep directory's plan.csv and result.csv). Builds
# build-fuzz/ (or $OBS_TRACK_FUZZ_BUILD_DIR) with clang, seeds each corpus with the bundled files
# and past findings, and fails if any fuzzer finds anything. FUZZERS (default "scenario sweep
# track paper sweep_dir") picks which run; FUZZ_TIMEOUT (default 10 s) is the time one input may
# take before it counts as a hang (raise it on a loaded machine). Findings are written to
# build-fuzz/artifacts/; each one becomes a regression test when copied to tests/fuzz_regressions/
# (scenario), tests/fuzz_regressions_sweep/ (sweep) or tests/fuzz_regressions_data/READER/ (the
# data files): test_fuzz_regressions.cpp replays every file there.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${OBS_TRACK_FUZZ_BUILD_DIR:-$root/build-fuzz}"
fuzzers="${FUZZERS:-scenario sweep track paper sweep_dir}"
command -v clang++ >/dev/null || { echo "fuzz: needs clang (scripts/setup.sh --with fuzz)" >&2; exit 1; }
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DOBS_TRACK_BUILD_TESTS=OFF -DOBS_TRACK_BUILD_FUZZERS=ON -DOBS_TRACK_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" --target scenario_loader_fuzzer sweep_file_fuzzer data_file_fuzzer -j "$(nproc)"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "$build/artifacts"

# seed_corpus CORPUS DIR...: copies every file under the DIRs into CORPUS (the corpus grows
# across runs in the build directory; the seeds are copied in every time).
seed_corpus() {
  local corpus="$1" seed relative
  shift
  mkdir -p "$corpus"
  while IFS= read -r -d '' seed; do
    relative="${seed#"$root"/}"
    cp -f "$seed" "$corpus/seed_${relative//\//_}"
  done < <(find "$@" -type f ! -name README.md -print0)
}

for fuzzer in $fuzzers; do
  case "$fuzzer" in
    scenario)
      seed_corpus "$build/corpus" "$root/scenarios" "$root/configs" "$root/tests/fuzz_regressions"
      "$build/fuzz/scenario_loader_fuzzer" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
        -max_len=16384 -dict="$root/fuzz/scenario.dict" -artifact_prefix="$build/artifacts/scenario-" \
        -print_final_stats=1 "$build/corpus"
      ;;
    sweep)
      seed_corpus "$build/corpus-sweep" "$root/scenarios/studies" "$root/tests/fuzz_regressions_sweep"
      # The sweep dictionary is the sweep file's own words plus the scenario keys its axes name.
      cat "$root/fuzz/sweep.dict" "$root/fuzz/scenario.dict" > "$build/sweep-all.dict"
      "$build/fuzz/sweep_file_fuzzer" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
        -max_len=8192 -dict="$build/sweep-all.dict" -artifact_prefix="$build/artifacts/sweep-" \
        -print_final_stats=1 "$build/corpus-sweep"
      ;;
    track | paper | sweep_dir)
      corpus="$build/corpus-$fuzzer"
      case "$fuzzer" in
        track) seed_corpus "$corpus" "$root/scenarios/examples/tracks" "$root/tests/fuzz_regressions_data/track" ;;
        paper)
          mkdir -p "$corpus"
          while IFS= read -r -d '' seed; do cp -f "$seed" "$corpus/seed_$(basename "$(dirname "$seed")").csv"; done \
            < <(find "$root/scenarios" -name paper.csv -print0)
          seed_corpus "$corpus" "$root/tests/fuzz_regressions_data/paper" ;;
        sweep_dir) seed_corpus "$corpus" "$root/tests/fuzz_regressions_data/sweep_dir" ;;
      esac
      OBS_TRACK_FUZZ_READER="$fuzzer" "$build/fuzz/data_file_fuzzer" -max_total_time="$seconds" \
        -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len=16384 -artifact_prefix="$build/artifacts/$fuzzer-" \
        -print_final_stats=1 "$corpus"
      ;;
    *) echo "$0: unknown fuzzer '$fuzzer' (expected scenario, sweep, track, paper or sweep_dir)" >&2; exit 2 ;;
  esac
done

# More of the property test over every numeric scenario key (tests/io/test_numeric_keys.cpp): the
# suite tries each end of each range and the special doubles; here NUMERIC_KEY_DRAWS (default
# 20) log-uniform values inside each range are added, with the Release test binary of
# scripts/build.sh when it is there.
tests="${OBS_TRACK_BUILD_DIR:-$root/build}/tests/obs_track_tests"
if [ -x "$tests" ] && [ "${NUMERIC_KEY_DRAWS:-20}" != 0 ]; then
  OBS_TRACK_NUMERIC_KEY_DRAWS="${NUMERIC_KEY_DRAWS:-20}" "$tests" "[numeric_keys]"
fi
