#!/usr/bin/env bash
# One glider runaway next to the paper's failed column (Table II, output feedback without the
# barrier): the x-y paths of a run without the barrier and of the same seed with it, and both
# runs' position estimation error over time, with the paper's max and mean estimation error of
# its failed column as reference lines. Each RUN_DIR holds the timeseries.csv of `obs_track run`.
# Usage: plot-glider-runaway.sh -o OUT [-t TITLE] NOCBF_RUN_DIR CBF_RUN_DIR
# Writes OUT.png.
set -euo pipefail
. "$(dirname "$0")/gnuplot-common.sh"
usage() { echo "usage: $0 -o OUT [-t TITLE] NOCBF_RUN_DIR CBF_RUN_DIR" >&2; exit 2; }
out=""; title="Glider, output feedback: a runaway"
while getopts "o:t:h" opt; do
  case "$opt" in
    o) out="$OPTARG" ;;
    t) title="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 2 ] && [ -n "$out" ] || usage
for d in "$1" "$2"; do [ -r "$d/timeseries.csv" ] || { echo "$0: no $d/timeseries.csv" >&2; exit 2; }; done
command -v gnuplot >/dev/null || { echo "$0: gnuplot not found" >&2; exit 1; }

# Columns by name (the header of timeseries.csv).
col() { head -1 "$1/timeseries.csv" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
t=$(col "$1" t); x=$(col "$1" x); y=$(col "$1" y); tx=$(col "$1" target_x); ty=$(col "$1" target_y)
ex=$(col "$1" est_x_r); ey=$(col "$1" est_y_r); ee=$(col "$1" est_err)
for c in "$t" "$x" "$y" "$tx" "$ty" "$ex" "$ey" "$ee"; do [ -n "$c" ] || { echo "$0: timeseries.csv lacks a column" >&2; exit 2; }; done
a="$(gq "$1/timeseries.csv")"; b="$(gq "$2/timeseries.csv")"

# The paper's failed column (Table II, output feedback, no barrier): max and mean ||kappa_e||.
paper_max=22.2; paper_mean=9.94

gnuplot <<GP
$(gnuplot_output png 1500 520 "$out.png")
set datafile separator ','
set key top left box opaque
set multiplot layout 1,3 title '$(gq "$title")'
set size ratio -1
set xlabel 'x (m)'; set ylabel 'y (m)'
set title 'output feedback, no barrier'
plot '$a' every ::1 using $tx:$ty with lines lw 1.5 lc rgb '#888888' title 'target', \
     '' every ::1 using $x:$y with lines lw 2 lc rgb '#1f77b4' title 'glider (true)', \
     '' every ::1 using (\$$tx+\$$ex):(\$$ty+\$$ey) with lines lw 1.5 dt 2 lc rgb '#d62728' title 'glider (estimated)'
set title 'output feedback, with the barrier (same seed)'
plot '$b' every ::1 using $tx:$ty with lines lw 1.5 lc rgb '#888888' title 'target', \
     '' every ::1 using $x:$y with lines lw 2 lc rgb '#1f77b4' title 'glider (true)', \
     '' every ::1 using (\$$tx+\$$ex):(\$$ty+\$$ey) with lines lw 1.5 dt 2 lc rgb '#d62728' title 'glider (estimated)'
set size noratio
set title 'position estimation error'
set xlabel 'time (s)'; set ylabel 'estimation error ||kappa_e|| (m)'
set yrange [0:*]
plot '$a' every ::1 using $t:$ee with lines lw 2 lc rgb '#d62728' title 'no barrier', \
     '$b' every ::1 using $t:$ee with lines lw 2 lc rgb '#2ca02c' title 'with the barrier', \
     $paper_max with lines dt 3 lw 1.5 lc rgb '#000000' title 'paper, failed column: max ($paper_max m)', \
     $paper_mean with lines dt 4 lw 1.5 lc rgb '#555555' title 'paper, failed column: mean ($paper_mean m)'
unset multiplot
GP
echo "wrote $out.png"
