#!/usr/bin/env bash
# Re-baselines the seed-1 golden files, allowed only when the statistical guards hold
# (docs/guide/testing.md, "Golden values and re-baselining"; the logic is scripts/guards.py).
#   1. Runs Tables I-III, the barrier study and the team golden's team over seeds 1-100 with the obs_track under test
#      (niced): each claim's verdict per seed, the failed runs, and every run's metrics.
#   2. Compares them with the baseline tests/golden/guards.csv (and its per-seed values,
#      tests/golden/guards_runs.csv), over the same seeds, and refuses (exit 1, a table of what
#      failed) unless every guard holds:
#      - a claim: McNemar's exact paired test. b = the seeds where it flips pass -> fail, c =
#        fail -> pass (seeds evaluated in both runs); p = min(1, 2 sum_{k<=min(b,c)} C(b+c,k) /
#        2^(b+c)), p = 1 when b + c = 0; it holds when p >= 0.05 (not significant at 5 %,
#        two-sided). E.g. b=1, c=9: p = 0.0215 fails; b=2, c=8: p = 0.109 holds.
#      - a case's failed runs: within 3 of the baseline's count (McNemar would allow 0 -> 5);
#      - a Monte Carlo mean: within 2 % of the baseline's, or inside the simultaneous 95 %
#        interval of the paired difference: |mean_s(after_s - before_s)| <= z_M sd(d) / sqrt(n)
#        over the n seeds both ran, z_M the normal quantile at 0.05 / (2 M), M the mean guards.
#   3. Only then regenerates tests/golden/{table1,table2,table3,barriers,localization}_seed1.csv (seed 1 of the
#      scenarios each file already lists, in its order) and the baseline (guards.csv and
#      guards_runs.csv), and prints which guard numbers moved, before -> after (for a claim its
#      b, c and p), for the commit message.
# Usage: scripts/rebaseline.sh [--check] [--init] [--from DIR] [-o DIR]
#   --check     compute and compare, change nothing (exit 0 when the guards hold)
#   --init      write the first baseline without comparing and leave the goldens (no baseline yet)
#   -o DIR      where the runs go (emptied first; default results/rebaseline/); reused by --from
#   --from DIR  take the runs from an earlier invocation's DIR instead of running them again;
#               refused unless they came from this very obs_track binary
# The obs_track under test is ${OBS_TRACK_BUILD_DIR:-build}/obs_track (build it first);
# OBS_TRACK_JOBS sets its worker threads (default: all cores). Measured: 889 s to 2259 s on
# 2 cores shared with other jobs (load average about 3 to 13); Table III's MPC is half of it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OBS_TRACK_BUILD_DIR:-$root/build}/obs_track"
golden="$root/tests/golden"
baseline="$golden/guards.csv"
baseline_runs="$golden/guards_runs.csv"
seeds=1-100
check=0 init=0 from="" out="$root/results/rebaseline"
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1 ;;
    --init) init=1 ;;
    --from) from="${2:?--from needs a directory}"; shift ;;
    -o) out="${2:?-o needs a directory}"; shift ;;
    *) echo "usage: $0 [--check] [--init] [--from DIR] [-o DIR]" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "$0: $bin: no obs_track (build it first: scripts/build.sh)" >&2; exit 2; }
[ "$init" = 1 ] || [ -f "$baseline" ] || { echo "$0: $baseline: no baseline (create it with --init)" >&2; exit 2; }
cd "$root"
jobs=(-j "${OBS_TRACK_JOBS:-$(nproc)}")
binary_sum="$(sha256sum "$bin" | cut -d' ' -f1)"
commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- src 2>/dev/null || echo '+changes')"

# The scenarios of a golden file, in its order (its first column).
golden_scenarios() { tail -n +2 "$golden/$1_seed1.csv" | cut -d, -f1; }

if [ -n "$from" ]; then
  out="$from"
  [ "$(cat "$out/BINARY" 2>/dev/null)" = "$binary_sum" ] ||
    { echo "$0: $out: its runs are not of $bin (BINARY differs): run without --from" >&2; exit 2; }
  commit="$(cat "$out/COMMIT")"
else
  started=$(date +%s)
  rm -rf "$out"
  mkdir -p "$out"
  # Run a copy: a rebuild during the 20 minutes must not mix two programs in one baseline.
  cp "$bin" "$out/obs_track"
  # "teams": the team golden's scenario (tests/golden/team_seed1.csv), a team's table (no claims).
  for t in table1 table2 table3 barriers teams; do
    if [ "$t" = teams ]; then mapfile -t cases < <(golden_scenarios team); else mapfile -t cases < <(golden_scenarios "$t"); fi
    claims=()
    [ "$t" = barriers ] || [ "$t" = teams ] || claims=(--claims "$out/${t}_claims.csv")
    echo "== $t: ${#cases[@]} scenarios, seeds $seeds"
    # Exit code 3: some runs failed; they are counted (runs_failed is a guard).
    nice -n 10 "$out/obs_track" table "${cases[@]}" --seeds "$seeds" "${jobs[@]}" -o "$out/${t}_mc.csv" "${claims[@]}" \
      --runs "$out/${t}_runs.csv" \
      > "$out/$t.log" 2>&1 || [ $? -eq 3 ] || { cat "$out/$t.log" >&2; exit 1; }
  done
  echo "$binary_sum" > "$out/BINARY"
  echo "$commit" > "$out/COMMIT"
  echo "== runs took $(( $(date +%s) - started )) s"
fi
python3 "$root/scripts/guards.py" compute "$out" -o "$out/guards.csv" --commit "$commit" \
  --date "$(date -u '+%Y-%m-%d %H:%M UTC')" --seeds "$seeds"

if [ "$init" = 1 ]; then
  cp "$out/guards.csv" "$baseline"
  cp "$out/guards_runs.csv" "$baseline_runs"
  echo "== --init: wrote $baseline and $baseline_runs (the goldens are left as they are)"
  exit 0
fi
echo "== the guards against $baseline"
if ! python3 "$root/scripts/guards.py" compare "$baseline" "$out/guards.csv"; then
  echo "$0: the statistical guards do not hold: the goldens stay as they are" >&2
  exit 1
fi
if [ "$check" = 1 ]; then
  echo "== --check: nothing changed. Guard numbers that moved:"
  python3 "$root/scripts/guards.py" moved "$baseline" "$out/guards.csv"
  exit 0
fi

echo "== regenerating the seed-1 goldens"
[ "$(sha256sum "$bin" | cut -d' ' -f1)" = "$binary_sum" ] ||
  { echo "$0: $bin changed while the guards ran: run again" >&2; exit 2; }
# The localization golden has no guard of the 100-seed kind yet: its regression test checks its
# 20-seed mean against the setup's figure (tests/regression/test_localization_regression.cpp).
for t in table1 table2 table3 barriers localization; do
  mapfile -t cases < <(golden_scenarios "$t")
  # Exit code 3: a seed-1 run was lost; the golden keeps it as lost (tests/support/regression_support.hpp).
  nice -n 10 "$bin" table "${cases[@]}" --seeds 1 "${jobs[@]}" -o "$out/${t}_seed1.csv" > "$out/${t}_seed1.log" 2>&1 ||
    [ $? -eq 3 ] || { cat "$out/${t}_seed1.log" >&2; exit 1; }
  grep -h "seed 1 failed" "$out/${t}_seed1.log" | sed 's/^/== lost in the golden: /' || true
done
# The team golden is the summary of one run (a team's summary has its own columns); its 100-seed
# guards are the "teams" table's above (tests/regression/test_team_regression.cpp checks its
# 20-seed claims).
rm -rf "$out/team_seed1"
nice -n 10 "$bin" run scenarios/localization/three_trackers.yaml --seed 1 -o "$out/team_seed1" > "$out/team_seed1.log" 2>&1 ||
  { cat "$out/team_seed1.log" >&2; exit 1; }
for t in table1 table2 table3 barriers localization; do cp "$out/${t}_seed1.csv" "$golden/${t}_seed1.csv"; done
cp "$out/team_seed1/summary.csv" "$golden/team_seed1.csv"
echo "== guard numbers that moved (before -> after), for the commit message:"
python3 "$root/scripts/guards.py" moved "$baseline" "$out/guards.csv"
cp "$out/guards.csv" "$baseline"
cp "$out/guards_runs.csv" "$baseline_runs"
echo "== wrote $baseline, $baseline_runs and tests/golden/{table1,table2,table3,barriers,localization,team}_seed1.csv; run ctest, then commit"
