#!/usr/bin/env bash
# Reproduces the paper's Tables I and II and Figures 1 and 2 from the bundled scenarios:
#   results/tableN.csv, results/tableN.md         seed 1, our numbers beside the paper's
#   results/tableN_mc.csv, results/tableN_mc.md   seeds 1-100: mean ± std, claim pass rates
#   results/tableN_claims.csv                     per-seed claim results (C1-C5, G1-G3)
#   results/figure1.png, results/figure2.png      the four paths and the target's (seed 1)
#   results/table2_brisk*                         the glider's "brisk tracker" variant (SCENARIOS.md §2)
#   results/table3*, results/figure3.png, figure4.png   the observability MPC against the CBF (unicycle, glider)
#   results/barriers_mc.*, results/figure5.png    the barrier study of issue 7 (README)
# Set SEEDS (default 1-100) to change the Monte Carlo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
bin="${OBS_TRACK_BUILD_DIR:-$root/build}/obs_track"
res="$root/results"
mkdir -p "$res"
cd "$root"

# table NAME DIR TITLE: seed-1 table, Monte Carlo with claims, and the figure of seed 1.
table() {
  local name="$1" dir="$2" title="$3"
  local cases=("$dir/state_nocbf.yaml" "$dir/output_nocbf.yaml" "$dir/state_cbf.yaml" "$dir/output_cbf.yaml")
  local paper=()
  [ -f "$dir/paper.csv" ] && paper=(--paper "$dir/paper.csv")
  echo "== $name, seed 1"
  # Exit code 3: some runs failed (reported on stderr, counted in the table); keep going.
  "$bin" table "${cases[@]}" --seeds 1 "${paper[@]}" -o "$res/$name.csv" --markdown "$res/$name.md" || [ $? -eq 3 ]
  echo "== $name, seeds ${SEEDS:-1-100} (Monte Carlo)"
  "$bin" table "${cases[@]}" --seeds "${SEEDS:-1-100}" "${paper[@]}" -o "$res/${name}_mc.csv" \
    --markdown "$res/${name}_mc.md" --claims "$res/${name}_claims.csv" || [ $? -eq 3 ]
  echo "== $name: paths of seed 1"
  local specs=()
  for s in "${cases[@]}"; do
    local case_name
    case_name="$(basename "$s" .yaml)"
    "$bin" run "$s" -o "$res/runs/$name/$case_name" >/dev/null || continue
    specs+=("$case_name=$res/runs/$name/$case_name")
  done
  "$root/scripts/plot_paths.sh" "$res/$name.png" "$title (seed 1)" "${specs[@]}"
}

table table1 scenarios/paper/table1 "Unicycle tracking a figure-8 target"
table table2 scenarios/paper/table2 "Gliding robotic fish tracking a figure-8 target, x-y projection"
table table2_brisk scenarios/paper/table2_brisk "Glider, brisk tracker variant, x-y projection"
echo "== table3: the observability MPC against the CBF (unicycle and glider, output feedback)"
t3=(scenarios/paper/table3/unicycle_optimize.yaml scenarios/paper/table3/unicycle_cbf.yaml
    scenarios/paper/table3/glider_optimize.yaml scenarios/paper/table3/glider_cbf.yaml)
"$bin" table "${t3[@]}" --seeds 1 --paper scenarios/paper/table3/paper.csv -o "$res/table3.csv" --markdown "$res/table3.md" || [ $? -eq 3 ]
"$bin" table "${t3[@]}" --seeds "${SEEDS:-1-100}" --paper scenarios/paper/table3/paper.csv -o "$res/table3_mc.csv" \
  --markdown "$res/table3_mc.md" --claims "$res/table3_claims.csv" || [ $? -eq 3 ]
for s in "${t3[@]}"; do
  "$bin" run "$s" -o "$res/runs/table3/$(basename "$s" .yaml)" >/dev/null || continue
done
"$root/scripts/plot_paths.sh" "$res/figure3.png" "Unicycle: observability MPC and CBF, output feedback (seed 1)" \
  "observability MPC=$res/runs/table3/unicycle_optimize" "CBF=$res/runs/table3/unicycle_cbf"
"$root/scripts/plot_paths.sh" "$res/figure4.png" "Glider: observability MPC and CBF, output feedback, x-y projection (seed 1)" \
  "observability MPC=$res/runs/table3/glider_optimize" "CBF=$res/runs/table3/glider_cbf"

echo "== barriers: each observability barrier alone and with min_range (unicycle, output feedback, issue 7)"
barriers=(scenarios/paper/table1/output_nocbf.yaml)
for b in det_op det_op_min_range det_op_margin det_op_margin_min_range inverse_condition inverse_condition_min_range \
         covariance covariance_min_range covariance_soft_min_range min_range; do
  barriers+=("scenarios/studies/barriers/$b.yaml")
done
"$bin" table "${barriers[@]}" --seeds "${SEEDS:-1-100}" -o "$res/barriers_mc.csv" --markdown "$res/barriers_mc.md" || [ $? -eq 3 ]
"$bin" table scenarios/paper/table2/output_nocbf.yaml scenarios/paper/table2/output_cbf.yaml \
  scenarios/studies/barriers/glider_det_op_margin.yaml --seeds "${SEEDS:-1-100}" -o "$res/barriers_glider_mc.csv" \
  --markdown "$res/barriers_glider_mc.md" || [ $? -eq 3 ]
specs=()
for b in det_op det_op_min_range inverse_condition; do
  "$bin" run "scenarios/studies/barriers/$b.yaml" -o "$res/runs/barriers/$b" >/dev/null || continue
  specs+=("$b=$res/runs/barriers/$b")
done
"$root/scripts/plot_paths.sh" "$res/figure5.png" "Unicycle, output feedback: barriers (seed 1)" "${specs[@]}"

cp "$res/table1.png" "$res/figure1.png"
cp "$res/table2.png" "$res/figure2.png"
echo "wrote $res/: table1*, table2*, table2_brisk*, table3*, figure1.png ... figure4.png"
