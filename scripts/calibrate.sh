#!/usr/bin/env bash
# The calibration study (docs/results/calibration.md), end to end:
#   1. Table I: obs_track calibrate scenarios/calibration/table1.yaml (Subplex), and the same
#      search with BOBYQA and Nelder-Mead at the same budget, for the choice of method;
#   2. scenarios/paper-calibrated/ written from the fit (scripts/calibration-scenarios.py);
#   3. Table III's unicycle rows out of sample: the defaults and the fit, evaluated once;
#   4. the checks of the cells that stay far (runs of the fitted scenarios, see below);
#   5. the glider the same way: Table II fitted, Table III's glider rows out of sample;
#   6. the data copied into docs/results/data/calibration/ and the page rendered
#      (scripts/render-calibration.py).
# Everything goes to results/calibration/ first. GLIDER=0 skips step 5 (the page then says so);
# COMPARE=0 skips the two other methods; JOBS (default: every core) sets -j.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
[ "${SKIP_BUILD:-0}" = 1 ] || "$root/scripts/build.sh" --no-tests
bin="${OBS_TRACK_BUILD_DIR:-$root/build}/obs_track"
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
res="$root/results/calibration"
data="$root/docs/results/data/calibration"
jobs=(-j "${JOBS:-0}")
mkdir -p "$res" "$data"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(date +%s)

calibrate() {  # NAME SPEC [options]: a calibration into results/calibration/NAME
  local name="$1" spec="$2"
  shift 2
  echo "== calibrate $name ($spec $*)"
  # Exit code 3: some runs failed (counted in the log); keep going.
  "$bin" calibrate "$spec" -o "$res/$name" "${jobs[@]}" "$@" || [ $? -eq 3 ]
  mkdir -p "$data/$name"
  cp "$res/$name"/{evaluations,cells,best,summary}.csv "$data/$name/"
}

# A table of fitted scenarios with its per-run rows, for the checks: NAME SCENARIO...
table() {
  local name="$1"
  shift
  "$bin" table "$@" --seeds 1-20 "${jobs[@]}" -o "$res/$name.csv" --runs "$res/${name}_runs.csv" >/dev/null || [ $? -eq 3 ]
  mkdir -p "$data/checks"
  cp "$res/$name.csv" "$data/checks/$name.csv"
}

# 1-3: the unicycle.
calibrate table1 scenarios/calibration/table1.yaml
if [ "${COMPARE:-1}" = 1 ]; then
  calibrate table1_bobyqa scenarios/calibration/table1.yaml --algorithm bobyqa
  calibrate table1_neldermead scenarios/calibration/table1.yaml --algorithm neldermead
fi
"$python" scripts/calibration-scenarios.py
calibrate table3_unicycle_defaults scenarios/calibration/table3_unicycle_defaults.yaml
calibrate table3_unicycle_calibrated scenarios/calibration/table3_unicycle_calibrated.yaml

# 4: the checks of the cells that stay far (docs/results/calibration.md, "What stays far").
cal=scenarios/paper-calibrated/table1
# The state-feedback tracker's mean error after its approach: the same runs from t = 60 s on,
# counted by a run started there (the tracker already on the target's path, at rest beside it).
table check_sn_fitted "$cal/state_nocbf.yaml" "$cal/state_cbf.yaml"
# The estimation error's floor: the fitted cases with no range noise at all, and with the
# initial estimate exact, to see which of the two sets the mean and the maximum.
table check_no_range_noise "$cal/state_nocbf.yaml" "$cal/state_cbf.yaml" --set noise.range_std=0.001
table check_exact_start "$cal/state_nocbf.yaml" "$cal/state_cbf.yaml" --set initial.estimate_offset=[0,0]

# 5: the glider.
if [ "${GLIDER:-1}" = 1 ]; then
  calibrate table2 scenarios/calibration/table2.yaml
  "$python" scripts/calibration-scenarios.py
  calibrate table3_glider_defaults scenarios/calibration/table3_glider_defaults.yaml
  calibrate table3_glider_calibrated scenarios/calibration/table3_glider_calibrated.yaml
fi

# 6: the page.
{
  echo "date=$started"
  echo "commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "machine=$(nproc) cores, $(uname -m), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  echo "load_before=$load_before"
  echo "load_after=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "wall_time_s=$(( $(date +%s) - t0 ))"
  echo "glider=${GLIDER:-1}"
  echo "compare=${COMPARE:-1}"
} > "$data/RUN_INFO"
"$python" scripts/render-calibration.py
