#!/usr/bin/env bash
# Reproduces the paper's Table I and Figure 1 from the bundled scenarios:
#   results/table1.csv, results/table1.md      seed 1, our numbers beside the paper's
#   results/table1_mc.csv, results/table1_mc.md seeds 1-100: mean ± std, claim pass rates
#   results/table1_claims.csv                    per-seed claim results (C1-C5)
#   results/figure1.png                          the four paths and the target's (seed 1)
# Set SEEDS (default 1-100) to change the Monte Carlo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
bin="${OBS_TRACK_BUILD_DIR:-$root/build}/obs_track"
res="$root/results"
mkdir -p "$res"
cd "$root"

t1=(scenarios/paper/table1/state_nocbf.yaml scenarios/paper/table1/output_nocbf.yaml
    scenarios/paper/table1/state_cbf.yaml scenarios/paper/table1/output_cbf.yaml)
paper=scenarios/paper/table1/paper.csv

echo "== Table I, seed 1"
"$bin" table "${t1[@]}" --seeds 1 --paper "$paper" -o "$res/table1.csv" --markdown "$res/table1.md"

echo "== Table I, seeds ${SEEDS:-1-100} (Monte Carlo)"
"$bin" table "${t1[@]}" --seeds "${SEEDS:-1-100}" --paper "$paper" -o "$res/table1_mc.csv" \
  --markdown "$res/table1_mc.md" --claims "$res/table1_claims.csv"

echo "== Figure 1 (seed 1)"
specs=()
for s in "${t1[@]}"; do
  name="$(basename "$s" .yaml)"
  "$bin" run "$s" -o "$res/runs/table1/$name" >/dev/null
  specs+=("$name=$res/runs/table1/$name")
done
"$root/scripts/plot_paths.sh" "$res/figure1.png" "Unicycle tracking a figure-8 target (seed 1)" "${specs[@]}"
echo "wrote $res/table1.csv $res/table1.md $res/table1_mc.csv $res/table1_mc.md $res/table1_claims.csv $res/figure1.png"
