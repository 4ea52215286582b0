#!/usr/bin/env bash
# Plots x-y paths from run directories (each holding a timeseries.csv) with the target's path.
# Usage: plot_paths.sh OUT.png "Title" LABEL=DIR [LABEL=DIR ...]
set -euo pipefail
out="$1"; title="$2"; shift 2
plots=()
first_dir=""
for spec in "$@"; do
  label="${spec%%=*}"; dir="${spec#*=}"
  [ -n "$first_dir" ] || first_dir="$dir"
  plots+=("'$dir/timeseries.csv' using \"x\":\"y\" with lines lw 1.5 title '$label'")
done
plots+=("'$first_dir/timeseries.csv' using \"target_x\":\"target_y\" with lines lw 2 dt 2 lc rgb 'black' title 'target'")
tmp="$(mktemp)"
{
  echo "set terminal pngcairo size 1100,800 noenhanced font ',11'"
  echo "set output '$out.tmp'"
  echo "set datafile separator ','"
  echo "set key outside right"
  echo "set size ratio -1"
  echo "set grid"
  echo "set xlabel 'x (m)'; set ylabel 'y (m)'"
  echo "set title '$title'"
  (IFS=','; echo "plot ${plots[*]}")
} > "$tmp"
gnuplot "$tmp" 2>/dev/null || { set +e; gnuplot "$tmp"; rm -f "$tmp" "$out.tmp"; exit 1; }
mv "$out.tmp" "$out"
rm -f "$tmp"
