#!/usr/bin/env bash
# Draws the x-y paths of runs as the paper's Figures 1-4 do, one panel per run: the tracker's
# true path, its estimated path (the target's position plus the EKF's estimate of the relative
# position) and the target's figure-8. Each RUN_DIR holds a timeseries.csv and a scenario.yaml,
# as `obs_track run` and `obs_track sweep` (with timeseries on) write them; for the glider the
# paths are the x-y projections.
# Usage: plot-paths.sh [-o OUT] [-t TITLE] RUN_DIR[=LABEL] ...
# Writes OUT.png and OUT.svg (default: paths.png and paths.svg here). LABEL defaults to the
# run's scenario name.
set -euo pipefail
. "$(dirname "$0")/gnuplot-common.sh"
usage() { echo "usage: $0 [-o OUT] [-t TITLE] RUN_DIR[=LABEL] ..." >&2; exit 2; }
out="paths"; title=""
while getopts "o:t:h" opt; do
  case "$opt" in
    o) out="$OPTARG" ;;
    t) title="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || usage


panels=()
for spec in "$@"; do
  # Sweep run directories have '=' in their names: the label starts after the first '=' that
  # ends a directory's name.
  dir=""; label=""
  if [ -d "$spec" ]; then
    dir="$spec"
  else
    prefix=""; rest="$spec"
    while [[ "$rest" == *=* ]]; do
      prefix="$prefix${rest%%=*}"; rest="${rest#*=}"
      if [ -d "$prefix" ]; then dir="$prefix"; label="$rest"; break; fi
      prefix="$prefix="
    done
  fi
  [ -n "$dir" ] || { echo "$0: $spec: no such run directory" >&2; exit 2; }
  [ -f "$dir/timeseries.csv" ] || { echo "$0: $dir/timeseries.csv: no such file (run with timeseries on)" >&2; exit 2; }
  if [ -z "$label" ]; then
    label="$(sed -n 's/^name: *"\{0,1\}\([^"]*\)"\{0,1\}$/\1/p' "$dir/scenario.yaml" 2>/dev/null | head -1)"
    [ -n "$label" ] || label="$(basename "$dir")"
  fi
  panels+=("$dir" "$label")
done
gnuplot_text_ok "$out" "$title" "${panels[@]}"
n=$(( ${#panels[@]} / 2 ))
cols=$(( n < 2 ? 1 : 2 ))
rows=$(( (n + cols - 1) / cols ))

tmp="$(mktemp)"
trap 'rm -f "$tmp" "$out.png.tmp" "$out.svg.tmp"' EXIT
for format in png svg; do
  {
    gnuplot_output "$format" $((640 * cols)) $((520 * rows + 40)) "$out.$format.tmp"
    echo "set datafile separator ','"
    echo "set size ratio -1"
    echo "set grid"
    echo "set key bmargin center horizontal"
    echo "set xlabel 'x (m)'; set ylabel 'y (m)'"
    echo "set multiplot layout $rows,$cols title '$(gq "$title")'"
    for ((i = 0; i < n; i++)); do
      dir="${panels[$((2 * i))]}"; label="${panels[$((2 * i + 1))]}"
      f="$(gq "$dir/timeseries.csv")"
      echo "set title '$(gq "$label")'"
      echo "plot '$f' using 'target_x':'target_y' with lines lw 2 dt 2 lc rgb 'black' title 'target', \\"
      echo "     '$f' using 'x':'y' with lines lw 1.5 lc rgb '#1f77b4' title 'tracker', \\"
      echo "     '$f' using (column('target_x') + column('est_x_r')):(column('target_y') + column('est_y_r')) \\"
      echo "       with lines lw 1 lc rgb '#d62728' title 'estimate'"
    done
    echo "unset multiplot"
  } > "$tmp"
  gnuplot "$tmp"
  mv "$out.$format.tmp" "$out.$format"
done
echo "wrote $out.png, $out.svg"
