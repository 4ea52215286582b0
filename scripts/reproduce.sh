#!/usr/bin/env bash
# Reproduces the paper's Tables I and II and Figures 1 and 2 from the bundled scenarios:
#   results/tableN.csv, results/tableN.md         seed 1, our numbers beside the paper's
#   results/tableN_mc.csv, results/tableN_mc.md   seeds 1-100: mean ± std, claim pass rates
#   results/tableN_claims.csv                     per-seed claim results (C1-C5, G1-G3)
#   results/figure{1,2}.{png,svg}                 the four paths, estimates and the target's (seed 1)
#   results/table2_brisk*                         the glider's "brisk tracker" variant (docs/model/settings.md)
#   results/table3*, results/figure{3,4}.{png,svg}  the observability MPC against the CBF (unicycle, glider)
#   results/auv*                                  the 3D kinematic AUV's four cases and claims A1-A5 (beyond the paper)
#   results/rov*                                  the holonomic ROV's four cases, claims R1-R5 and per-run rows
#   results/beta_sweep_{unicycle,glider}*         the MPC's weight beta swept (scenarios/studies/)
#   results/study_noise_gain*                     the range-noise x barrier-gain study (scenarios/studies/)
#   results/barriers_mc.*, results/figure5.{png,svg}  the barrier study (scenarios/studies/barriers/)
#   results/barriers_glider*_mc.*, results/figure6.{png,svg}  the glider's barrier study
#   results/table2_current_depth*, results/table2_runaway*  Table II with the paper's depth reference, and in the
#                                                 runaway setting with both barrier inputs
#   results/glider_runaway*, results/glider_runaway_figure.png  the glider runaway study and its figure
#   results/bench_{paper,table3}.txt              obs_track bench of the paper's cases (medians of 5 runs)
#   results/bench_process.txt                     obs_track bench --process: whole processes (medians of 9)
#   results/localization/                         the target-localization study (scripts/localization-study.sh:
#                                                 docs/results/localization.md, its data and docs/localization_paths.png)
#   docs/results/data/teams/                      the teams study (scripts/team-study.py, scripts/render-teams.py:
#                                                 docs/results/teams.md and docs/teams_paths.png)
# Then it copies the data the results pages use into docs/results/data/, regenerates every page
# of docs/results/ from it (scripts/render-results.py) and copies the figures into docs/.
# Set SEEDS (default 1-100) to change the Monte Carlo; the pages are regenerated only for 1-100.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" --no-tests
bin="${OBS_TRACK_BUILD_DIR:-$root/build}/obs_track"
res="$root/results"
mkdir -p "$res"
# The figures: python3 -m obs_track.plot (matplotlib; docs/guide/figures.md), from the package's
# source (python/; the figures need no compiled part), under Debian's python3, whose
# python3-matplotlib scripts/setup.sh installs.
python="${OBS_TRACK_PYTHON:-python3}"
[ -x /usr/bin/python3 ] && [ -z "${OBS_TRACK_PYTHON:-}" ] && python=/usr/bin/python3
plot() { PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}" "$python" -m obs_track.plot "$@"; }
cd "$root"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
# The commit the run is of, and whether the tree differed from it, at the start: the run itself
# rewrites files under docs/ (the localization study's data) before RUN_INFO is written.
commit_info="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo ' (with uncommitted changes)')"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"

# A case's file name in words, for the figures' panel titles.
case_label() {
  case "$1" in
    state_nocbf) echo "state feedback, no barrier" ;;
    output_nocbf) echo "output feedback, no barrier" ;;
    state_cbf) echo "state feedback, with barrier" ;;
    output_cbf) echo "output feedback, with barrier" ;;
    *) echo "$1" ;;
  esac
}

# table NAME DIR TITLE [RUNS]: seed-1 table, Monte Carlo with claims (and, with RUNS, a row per
# run in NAME_runs.csv), and the figure of seed 1.
table() {
  local name="$1" dir="$2" title="$3" per_run=()
  [ "${4:-}" = runs ] && per_run=(--runs "$res/${name}_runs.csv")
  local cases=("$dir/state_nocbf.yaml" "$dir/output_nocbf.yaml" "$dir/state_cbf.yaml" "$dir/output_cbf.yaml")
  local paper=()
  [ -f "$dir/paper.csv" ] && paper=(--paper "$dir/paper.csv")
  echo "== $name, seed 1"
  # Exit code 3: some runs failed (reported on stderr, counted in the table); keep going.
  "$bin" table "${cases[@]}" --seeds 1 "${paper[@]}" -o "$res/$name.csv" --markdown "$res/$name.md" || [ $? -eq 3 ]
  echo "== $name, seeds ${SEEDS:-1-100} (Monte Carlo)"
  "$bin" table "${cases[@]}" --seeds "${SEEDS:-1-100}" "${paper[@]}" -o "$res/${name}_mc.csv" \
    --markdown "$res/${name}_mc.md" --claims "$res/${name}_claims.csv" "${per_run[@]}" || [ $? -eq 3 ]
  echo "== $name: paths of seed 1"
  local specs=()
  for s in "${cases[@]}"; do
    local case_name
    case_name="$(basename "$s" .yaml)"
    "$bin" run "$s" -o "$res/runs/$name/$case_name" >/dev/null || continue
    specs+=("$res/runs/$name/$case_name=$(case_label "$case_name")")
  done
  plot paths -o "$res/$name" -t "$title (seed 1)" "${specs[@]}"
}

table table1 scenarios/paper/table1 "Unicycle tracking a figure-8 target"
table table2 scenarios/paper/table2 "Gliding robotic fish tracking a figure-8 target"
table table2_brisk scenarios/paper/table2_brisk "Glider, brisk tracker variant"
table table2_current_depth scenarios/paper/table2_current_depth "Glider, the paper's depth reference z_d = z"
# Beyond the paper: the 3D kinematic AUV's Table-I-style cases, with the claims carried to it (A1-A5).
table auv scenarios/auv "AUV tracking a figure-8 target"
# The holonomic ROV's (BlueROV2 class), with its claims R1-R5 and the per-run rows its page reads.
table rov scenarios/rov "ROV tracking a figure-8 target" runs
echo "== table3: the observability MPC against the CBF (unicycle and glider, output feedback)"
t3=(scenarios/paper/table3/unicycle_optimize.yaml scenarios/paper/table3/unicycle_cbf.yaml
    scenarios/paper/table3/glider_optimize.yaml scenarios/paper/table3/glider_cbf.yaml)
"$bin" table "${t3[@]}" --seeds 1 --paper scenarios/paper/table3/paper.csv -o "$res/table3.csv" --markdown "$res/table3.md" || [ $? -eq 3 ]
"$bin" table "${t3[@]}" --seeds "${SEEDS:-1-100}" --paper scenarios/paper/table3/paper.csv -o "$res/table3_mc.csv" \
  --markdown "$res/table3_mc.md" --claims "$res/table3_claims.csv" || [ $? -eq 3 ]
for s in "${t3[@]}"; do
  "$bin" run "$s" -o "$res/runs/table3/$(basename "$s" .yaml)" >/dev/null || continue
done
plot paths -o "$res/figure3" -t "Unicycle: observability MPC and CBF, output feedback (seed 1)" \
  "$res/runs/table3/unicycle_optimize=observability MPC, output feedback" "$res/runs/table3/unicycle_cbf=output feedback, with barrier"
plot paths -o "$res/figure4" -t "Glider: observability MPC and CBF, output feedback (seed 1)" \
  "$res/runs/table3/glider_optimize=observability MPC, output feedback" "$res/runs/table3/glider_cbf=output feedback, with barrier"

for ext in png svg; do
  cp "$res/table1.$ext" "$res/figure1.$ext"
  cp "$res/table2.$ext" "$res/figure2.$ext"
done

# sweep FILE DIR: a sweep from scratch, as the tables are: a directory that an older version
# wrote holds another plan (its resolved scenarios differ), which obs_track sweep would refuse.
# Exit code 3: some runs failed (recorded in runs.csv); keep going.
sweep() { rm -rf "$2"; "$bin" sweep "$1" -o "$2" || [ $? -eq 3 ]; }

echo "== the observability MPC's weight beta, swept (scenarios/studies/)"
for v in unicycle glider; do
  sweep "scenarios/studies/beta_sweep_$v.yaml" "$res/beta_sweep_$v"
  plot sweep -o "$res/beta_sweep_$v" -x controller.observability_mpc.beta \
    -m track_err_mean_m,track_err_max_m,est_err_mean_m,obs_score_s \
    -t "$v, observability MPC, output feedback: the weight beta, 20 seeds per value" "$res/beta_sweep_$v"
done

study_lines="no barrier,barrier γ=0.02,barrier γ=0.1,barrier γ=0.5,barrier γ=1,barrier γ=5"
echo "== study: range noise x barrier gain, unicycle, output feedback (scenarios/studies/)"
sweep scenarios/studies/unicycle_noise_gain.yaml "$res/study_noise_gain"
plot sweep -o "$res/study_noise_gain" -l -x noise.range_std -f 'track_err_max_m>5' \
  -m track_err_mean_m,est_err_mean_m,obs_score_s -k "$study_lines" \
  -t "Unicycle, output feedback: range noise x barrier gain, 50 seeds per point" "$res/study_noise_gain"
echo "== barriers: each observability barrier alone and with min_range (unicycle, output feedback)"
barriers=(scenarios/paper/table1/output_nocbf.yaml)
for b in det_op det_op_min_range det_op_margin det_op_margin_min_range inverse_condition inverse_condition_min_range \
         covariance covariance_min_range covariance_soft_min_range min_range; do
  barriers+=("scenarios/studies/barriers/$b.yaml")
done
"$bin" table "${barriers[@]}" --seeds "${SEEDS:-1-100}" -o "$res/barriers_mc.csv" --markdown "$res/barriers_mc.md" || [ $? -eq 3 ]
"$bin" table scenarios/paper/table2/output_nocbf.yaml scenarios/paper/table2/output_cbf.yaml \
  scenarios/studies/barriers/glider_det_op_margin.yaml --seeds "${SEEDS:-1-100}" -o "$res/barriers_glider_mc.csv" \
  --markdown "$res/barriers_glider_mc.md" || [ $? -eq 3 ]
echo "== barriers, glider: the same with the target at 3 m depth, inside the glide band"
gbarriers=()
for b in none det_op det_op_min_range inverse_condition inverse_condition_min_range inverse_condition_high \
         covariance covariance_min_range covariance_soft_min_range min_range; do
  gbarriers+=("scenarios/studies/barriers/glider_$b.yaml")
done
"$bin" table "${gbarriers[@]}" --seeds "${SEEDS:-1-100}" -o "$res/barriers_glider_depth3_mc.csv" \
  --markdown "$res/barriers_glider_depth3_mc.md" || [ $? -eq 3 ]
# A barrier study's scenario name in words.
barrier_label() {
  case "$1" in
    det_op) echo "det(O_p) barrier (the paper's)" ;;
    det_op_min_range) echo "det(O_p) barrier + minimum range" ;;
    inverse_condition) echo "inverse-condition barrier" ;;
    covariance) echo "EKF covariance barrier" ;;
    min_range) echo "minimum range alone" ;;
    *) echo "$1" ;;
  esac
}
specs=()
for b in det_op det_op_min_range inverse_condition; do
  "$bin" run "scenarios/studies/barriers/$b.yaml" -o "$res/runs/barriers/$b" >/dev/null || continue
  specs+=("$res/runs/barriers/$b=$(barrier_label "$b")")
done
plot paths -o "$res/figure5" -t "Unicycle, output feedback: barriers (seed 1)" "${specs[@]}"
specs=()
for b in det_op det_op_min_range covariance min_range; do
  "$bin" run "scenarios/studies/barriers/glider_$b.yaml" -o "$res/runs/barriers/glider_$b" >/dev/null || continue
  specs+=("$res/runs/barriers/glider_$b=$(barrier_label "$b")")
done
plot paths -o "$res/figure6" -t "Glider, output feedback, target at 3 m depth: barriers (seed 1)" "${specs[@]}"

echo "== the glider against the paper's text: Table II in the runaway setting, both depth references and barrier inputs"
runaway=(scenarios/paper/table2_runaway/{state_nocbf,output_nocbf,state_cbf,output_cbf}.yaml)
for depth in triangle current; do
  for input in acceleration turn_rate; do
    name=table2_runaway_${input}_${depth}_mc
    "$bin" table "${runaway[@]}" --seeds 1-50 --set controller.backstepping.depth_reference=$depth \
      --set filter.barriers.det_op.input=$input -o "$res/$name.csv" --markdown "$res/$name.md" \
      --claims "$res/${name}_claims.csv" || [ $? -eq 3 ]
  done
done
"$root/scripts/claims-summary.sh" "Table II, triangle=$res/table2_claims.csv" \
  "Table II, current=$res/table2_current_depth_claims.csv" \
  "runaway, triangle, acceleration=$res/table2_runaway_acceleration_triangle_mc_claims.csv" \
  "runaway, current, acceleration=$res/table2_runaway_acceleration_current_mc_claims.csv" \
  "runaway, triangle, turn_rate=$res/table2_runaway_turn_rate_triangle_mc_claims.csv" \
  "runaway, current, turn_rate=$res/table2_runaway_turn_rate_current_mc_claims.csv" > "$res/glider_claims_summary.md"
echo "== the glider runaway study (scenarios/studies/glider_runaway.yaml)"
sweep scenarios/studies/glider_runaway.yaml "$res/glider_runaway"
"$root/scripts/glider-runaway-table.sh" "$res/glider_runaway/runs.csv" > "$res/glider_runaway_table.md"
sweep scenarios/studies/glider_runaway_turn_rate.yaml "$res/glider_runaway_turn_rate"
"$root/scripts/glider-runaway-table.sh" "$res/glider_runaway_turn_rate/runs.csv" > "$res/glider_runaway_turn_rate_table.md"
"$bin" run scenarios/paper/table2_runaway/output_nocbf.yaml --set noise.seed=7 -o "$res/runs/glider_runaway/nocbf" >/dev/null
"$bin" run scenarios/paper/table2_runaway/output_cbf.yaml --set noise.seed=7 -o "$res/runs/glider_runaway/cbf" >/dev/null
# Beside the paths, both runs' estimation error over time with the paper's max and mean of its
# failed column (Table II, output feedback, no barrier: 22.2 m and 9.94 m).
plot paths -o "$res/glider_runaway_figure" \
  -t "Glider, output feedback, 3 m initial estimation error, range noise 0.5 m (seed 7)" \
  --series est_err --ref "22.2=paper, failed column: max (22.2 m)" --ref "9.94=paper, failed column: mean (9.94 m)" \
  "$res/runs/glider_runaway/nocbf=output feedback, no barrier" "$res/runs/glider_runaway/cbf=output feedback, with the barrier (same seed)"


echo "== bench: the paper's cases (5 runs each, one thread)"
bench_at="$(date -u '+%Y-%m-%d %H:%M UTC')"
"$bin" bench scenarios/paper/table1/*.yaml scenarios/paper/table2/*.yaml --runs 5 > "$res/bench_paper.txt"
"$bin" bench "${t3[@]}" --runs 5 > "$res/bench_table3.txt"
# As a user sees it: `obs_track run` as a whole process against the bare-integration program
# (CPU time, medians of 9 pairs).
{
  echo "# measured $(date -u '+%Y-%m-%d %H:%M UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg) before it"
  "$bin" bench --process scenarios/paper/table1/output_cbf.yaml scenarios/paper/table1/state_nocbf.yaml \
    scenarios/paper/table2/output_cbf.yaml --runs 9
} > "$res/bench_process.txt"

if [ "${SEEDS:-1-100}" = "1-100" ]; then
  # Its own data set (docs/results/data/localization/, with its own RUN_INFO) and page; the
  # study script renders the page and figure from it at its end.
  echo "== the target-localization study (scripts/localization-study.sh)"
  OBS_TRACK_BIN="$bin" "$root/scripts/localization-study.sh"
  "$python" "$root/scripts/render-localization.py" --check
  # The teams study: its data (docs/results/data/teams/, with its own RUN_INFO), page and figure.
  echo "== the teams study (scripts/team-study.py)"
  OBS_TRACK_BIN="$bin" "$python" "$root/scripts/team-study.py"
  "$python" "$root/scripts/render-teams.py"
fi

{
  echo "date=$started"
  echo "commit=$commit_info"
  echo "machine=$(nproc) cores, $(uname -m), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  echo "load=load average $load_before at the start, $(cut -d' ' -f1-3 /proc/loadavg) at the end"
  echo "seeds=${SEEDS:-1-100}"
  echo "bench=$bench_at, the same build, load average $(cut -d' ' -f1-3 /proc/loadavg) after it"
} > "$res/RUN_INFO"
if [ "${SEEDS:-1-100}" = "1-100" ]; then
  echo "== docs/results/: the pages regenerated from this run's data"
  python3 "$root/scripts/render-results.py" --collect "$res"
  cp "$res/auv.png" "$root/docs/auv_table.png"
  cp "$res/rov.png" "$root/docs/rov_table.png"
  for f in figure1 figure2 figure3 figure4 figure5 figure6 beta_sweep_unicycle beta_sweep_glider study_noise_gain; do
    cp "$res/$f.png" "$root/docs/$f.png"
  done
  cp "$res/glider_runaway_figure.png" "$root/docs/glider_runaway.png"
fi

echo "wrote $res/: table1*, table2*, table2_brisk*, table3*, auv*, rov*, figure{1,2,3,4}.{png,svg}, beta_sweep_*, study_noise_gain.{png,svg}, barriers_mc*, barriers_glider*_mc*, figure{5,6}.{png,svg}, table2_current_depth*, table2_runaway*, glider_runaway*"
