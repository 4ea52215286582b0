#!/usr/bin/env bash
# The figure of docs/results/min-range-input-aware.md: seed 1 under state feedback of the
# unicycle (bound 0.3 m) and the glider (bound 0.8 m in 3D, target at 3 m depth) with today's
# exponential min_range, with stopping_distance, with backup_set and with backup_set sampled. Top: the path relative to the target
# (x_r, y_r) with the bound drawn (for the glider the 3D bound's horizontal circle: the path may
# cross it while passing above or below); bottom: the true 3D distance over time with the bound.
# Usage: plot-min-range.sh OBS_TRACK [OUT]   (OUT default: docs/min_range_paths; writes OUT.png)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
. "$root/scripts/gnuplot-common.sh"
[ $# -ge 1 ] || { echo "usage: $0 OBS_TRACK [OUT]" >&2; exit 2; }
bin="$1"; out="${2:-$root/docs/min_range_paths}"
gnuplot_text_ok "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for run in unicycle_exponential_state unicycle_stopping_state unicycle_backup_state unicycle_backup_sampled_state \
           glider_exponential_state glider_stopping_state glider_backup_state glider_backup_sampled_state; do
  "$bin" run "$root/scenarios/studies/min_range/$run.yaml" --seed 1 -o "$work/$run" >/dev/null
done
{
  gnuplot_output png 1200 900 "$out.png"
  cat <<GP
set datafile separator ','
set multiplot layout 2,2 title 'Minimum range, seed 1, state feedback: exponential min_range (blue), stopping_distance (red), backup_set (green), backup_set sampled (purple)'
set parametric
set trange [0:2*pi]
set size ratio -1
set xlabel 'x_r (m)'; set ylabel 'y_r (m)'
set key top right
set title 'unicycle: path relative to the target, bound 0.3 m'
plot '$(gq "$work/unicycle_exponential_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#1f77b4' title 'min_range', \\
     '$(gq "$work/unicycle_stopping_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#d62728' title 'stopping_distance', \\
     '$(gq "$work/unicycle_backup_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#2ca02c' title 'backup_set', \\
     '$(gq "$work/unicycle_backup_sampled_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#9467bd' title 'backup_set sampled', \\
     0.3*cos(t), 0.3*sin(t) with lines lc rgb 'black' dt 2 lw 2 title 'bound'
set title 'glider: horizontal path relative to the target, 3D bound 0.8 m'
plot '$(gq "$work/glider_exponential_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#1f77b4' title 'min_range', \\
     '$(gq "$work/glider_stopping_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#d62728' title 'stopping_distance', \\
     '$(gq "$work/glider_backup_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#2ca02c' title 'backup_set', \\
     '$(gq "$work/glider_backup_sampled_state/timeseries.csv")' using (column('x_r')):(column('y_r')) with lines lc rgb '#9467bd' title 'backup_set sampled', \\
     0.8*cos(t), 0.8*sin(t) with lines lc rgb 'black' dt 2 lw 2 title 'bound'
unset parametric
set size noratio
set xlabel 't (s)'; set ylabel 'true distance (m)'
set title 'unicycle: true distance to the target'
set yrange [0:1.5]
plot '$(gq "$work/unicycle_exponential_state/timeseries.csv")' using 1:(column('track_err')) with lines lc rgb '#1f77b4' title 'min_range', \\
     '$(gq "$work/unicycle_stopping_state/timeseries.csv")' using 1:(column('track_err')) with lines lc rgb '#d62728' title 'stopping_distance', \\
     '$(gq "$work/unicycle_backup_state/timeseries.csv")' using 1:(column('track_err')) with lines lc rgb '#2ca02c' title 'backup_set', \\
     '$(gq "$work/unicycle_backup_sampled_state/timeseries.csv")' using 1:(column('track_err')) with lines lc rgb '#9467bd' title 'backup_set sampled', \\
     0.3 with lines lc rgb 'black' dt 2 lw 2 title 'bound'
set title 'glider: true 3D distance to the target'
set yrange [0:5]
plot '$(gq "$work/glider_exponential_state/timeseries.csv")' using 1:(sqrt(column('track_err')**2 + (column('z') - 3)**2)) with lines lc rgb '#1f77b4' title 'min_range', \\
     '$(gq "$work/glider_stopping_state/timeseries.csv")' using 1:(sqrt(column('track_err')**2 + (column('z') - 3)**2)) with lines lc rgb '#d62728' title 'stopping_distance', \\
     '$(gq "$work/glider_backup_state/timeseries.csv")' using 1:(sqrt(column('track_err')**2 + (column('z') - 3)**2)) with lines lc rgb '#2ca02c' title 'backup_set', \\
     '$(gq "$work/glider_backup_sampled_state/timeseries.csv")' using 1:(sqrt(column('track_err')**2 + (column('z') - 3)**2)) with lines lc rgb '#9467bd' title 'backup_set sampled', \\
     0.8 with lines lc rgb 'black' dt 2 lw 2 title 'bound'
unset multiplot
GP
} | gnuplot
