#!/usr/bin/env bash
# The calibration study (docs/results/calibration.md), end to end:
#   1. Table I: obs_track calibrate scenarios/calibration/table1.yaml (Subplex), and the same
#      search with BOBYQA and Nelder-Mead at the same budget, for the choice of method;
#   2. scenarios/paper-calibrated/ written from the fit (scripts/calibration-scenarios.py);
#   3. Table III's unicycle rows out of sample: the defaults and the fit, evaluated once; Table I
#      on seeds 21-40, which the fit never saw;
#   4. the checks of the cells that stay far (runs of the fitted scenarios, see below);
#   5. the glider the same way: Table II fitted, Table III's glider rows out of sample;
#   6. the data copied into docs/results/data/calibration/ and the page rendered
#      (scripts/render-calibration.py).
# Everything goes to results/calibration/ first. GLIDER=0 skips step 5 (the page then says so);
# COMPARE=0 skips the two other methods, COMPARE_EVALUATIONS (default 150) is their budget;
# JOBS (default: every core) sets -j; REUSE=1 keeps a fit whose complete set (summary.csv) is
# already in results/calibration/ (the search is deterministic: it would give the same files);
# RESUME=1 passes --resume to every calibrate (a fit killed midway takes its logged evaluations
# from its log); GLIDER_EVALUATIONS caps the glider's fit below its file's 150.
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

reused=()
calibrate() {  # NAME SPEC [options]: a calibration into results/calibration/NAME
  local name="$1" spec="$2"
  shift 2
  if [ "${REUSE:-0}" = 1 ] && [ -f "$res/$name/summary.csv" ]; then
    echo "== calibrate $name: reusing the complete set in $res/$name (REUSE=1)"
    reused+=("$name")
  else
    echo "== calibrate $name ($spec $*)"
    # Exit code 3: some runs failed (counted in the log); keep going.
    "$bin" calibrate "$spec" -o "$res/$name" "${jobs[@]}" ${RESUME:+--resume} "$@" || [ $? -eq 3 ]
  fi
  mkdir -p "$data/$name"
  cp "$res/$name"/{evaluations,cells,best,summary}.csv "$data/$name/"
}

# A table of fitted scenarios with its per-run rows, for the checks: NAME SCENARIO...
table() {
  local name="$1"
  shift
  "$bin" table "$@" --seeds 1-20 "${jobs[@]}" -o "$res/$name.csv" --runs "$res/${name}_runs.csv" \
    --markdown "$res/$name.md" >/dev/null || [ $? -eq 3 ]
  mkdir -p "$data/checks"
  cp "$res/$name.csv" "$data/checks/$name.csv"
}

# 1-3: the unicycle.
calibrate table1 scenarios/calibration/table1.yaml
if [ "${COMPARE:-1}" = 1 ]; then
  n="${COMPARE_EVALUATIONS:-150}"
  calibrate table1_bobyqa scenarios/calibration/table1.yaml --algorithm bobyqa --max-evaluations "$n"
  calibrate table1_neldermead scenarios/calibration/table1.yaml --algorithm neldermead --max-evaluations "$n"
fi
"$python" scripts/calibration-scenarios.py
calibrate table3_unicycle_defaults scenarios/calibration/table3_unicycle_defaults.yaml
calibrate table3_unicycle_calibrated scenarios/calibration/table3_unicycle_calibrated.yaml
# Table I on seeds the fit never saw.
calibrate table1_defaults_seeds21-40 scenarios/calibration/table1_defaults_seeds21-40.yaml
calibrate table1_calibrated_seeds21-40 scenarios/calibration/table1_calibrated_seeds21-40.yaml

# 4: the checks of the cells that stay far (docs/results/calibration.md, "What stays far").
cal=scenarios/paper-calibrated/table1
t1=("$cal/state_nocbf.yaml" "$cal/output_nocbf.yaml" "$cal/state_cbf.yaml" "$cal/output_cbf.yaml")
# (a) The fitted set as scenario files, per run and with the claims: it must give the fit's cells
# again, and its per-seed spread and runaways are what the checks read.
table check_fitted "${t1[@]}" --claims "$res/check_fitted_claims.csv"
cp "$res/check_fitted_runs.csv" "$res/check_fitted_claims.csv" "$data/checks/"
# (b) The initial estimate's error at 0.5 m (the paper's maximum estimation errors of the cases
# that track are 0.48-0.56 m) instead of the fit's: the estimation maxima against the runaways.
table check_offset_half "${t1[@]}" --set 'initial.estimate_offset=[0.3, -0.4]' --claims "$res/check_offset_half_claims.csv"
cp "$res/check_offset_half_claims.csv" "$data/checks/"
# (c) The state-feedback tracker without the barrier after its approach: each seed's run, its
# mean tracking error over the whole run and from t = 30 s on, and when it first came within
# 0.1 m of the target.
for seed in $(seq 1 20); do
  "$bin" run "$cal/state_nocbf.yaml" --seed "$seed" -o "$res/sn_runs/$seed" >/dev/null
done
"$python" - "$res/sn_runs" "$data/checks/sn_after_approach.csv" <<'PY'
import csv, sys
root, out = sys.argv[1], sys.argv[2]
with open(out, "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["seed", "track_err_mean_m", "track_err_mean_after_30s_m", "first_within_0.1m_s"])
    for seed in range(1, 21):
        rows = list(csv.DictReader(open(f"{root}/{seed}/timeseries.csv")))
        t = [float(r["t"]) for r in rows]
        e = [float(r["track_err"]) for r in rows]
        after = [x for ti, x in zip(t, e) if ti >= 30.0]
        first = next((ti for ti, x in zip(t, e) if x < 0.1), float("nan"))
        w.writerow([seed, repr(sum(e) / len(e)), repr(sum(after) / len(after)), repr(first)])
PY

# (d) The observability MPC out of sample: which fitted settings make it lose the target. The
# fit's speed noise and Q added to the defaults one at a time, and both taken back out of the fit.
best_set() { "$python" -c "import csv, sys; print(next(r['set'] for r in csv.DictReader(open(sys.argv[1])) if r['key'] == sys.argv[2]))" "$res/table1/best.csv" "$1"; }
mpc=scenarios/paper/table3/unicycle_optimize.yaml
table mpc_defaults_plus_speed_noise "$mpc" --set "noise.speed_std=$(best_set noise.speed_std)"
table mpc_defaults_plus_q "$mpc" --set "ekf.process_std=$(best_set ekf.process_std)"
table mpc_fit_minus_both scenarios/paper-calibrated/table3/unicycle_optimize.yaml --set noise.speed_std=0.01 \
  --set 'ekf.process_std=[0.003, 0.003, 0.01, 0.005]'

# 5: the glider.
if [ "${GLIDER:-1}" = 1 ]; then
  calibrate table2 scenarios/calibration/table2.yaml ${GLIDER_EVALUATIONS:+--max-evaluations "$GLIDER_EVALUATIONS"}
  calibrate table2_brisk_point scenarios/calibration/table2_brisk_point.yaml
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
  echo "reused=${reused[*]:-}"
  echo "glider_evaluations=${GLIDER_EVALUATIONS:-}"
} > "$data/RUN_INFO"
"$python" scripts/render-calibration.py
