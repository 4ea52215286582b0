#!/usr/bin/env bash
# Draws each metric of a sweep against one varied value, with the 95 % confidence interval of
# the mean as error bars (DIR/aggregate.csv of `obs_track sweep` or `obs_track collect`), one
# line per combination of the other varied values; one panel per metric.
# Usage: plot-sweep.sh [-o OUT] [-x KEY] [-m METRIC,...] [-f 'METRIC>LIMIT'] [-k NAMES] [-l] [-t TITLE] DIR
#   -o OUT     writes OUT.png and OUT.svg (default DIR/sweep)
#   -x KEY     the varied key on the x axis (default: the first one); text values are categories
#   -m LIST    metrics of runs.csv's summary columns (default est_err_mean_m,track_err_mean_m,
#              track_err_max_m,obs_score_s)
#   -f TEST    adds a first panel: the fraction of (ok) runs with METRIC > LIMIT, from runs.csv,
#              with Wilson 95 % intervals; e.g. -f 'track_err_max_m>5' (the tracker lost the target)
#   -k LIST    names for the lines, comma-separated, in the order of the grid (default KEY=VALUE ...)
#   -l         logarithmic x axis
set -euo pipefail
. "$(dirname "$0")/gnuplot-common.sh"
usage() { echo "usage: $0 [-o OUT] [-x KEY] [-m METRIC,...] [-f 'METRIC>LIMIT'] [-k NAMES] [-l] [-t TITLE] DIR" >&2; exit 2; }
out=""; xkey=""; metrics="est_err_mean_m,track_err_mean_m,track_err_max_m,obs_score_s"; fraction=""; logx=0; title=""
names=""
while getopts "o:x:m:f:k:lt:h" opt; do
  case "$opt" in
    o) out="$OPTARG" ;; x) xkey="$OPTARG" ;; m) metrics="$OPTARG" ;; f) fraction="$OPTARG" ;; k) names="$OPTARG" ;;
    l) logx=1 ;; t) title="$OPTARG" ;; *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || usage
dir="$1"
[ -f "$dir/aggregate.csv" ] || { echo "$0: $dir/aggregate.csv: no such file (run obs_track sweep or collect)" >&2; exit 2; }
[ -n "$out" ] || out="$dir/sweep"
[ -n "$title" ] || title="$(basename "$dir")"
if [ -n "$fraction" ]; then
  case "$fraction" in *'>'*) ;; *) echo "$0: -f $fraction: expected METRIC>LIMIT" >&2; exit 2 ;; esac
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp" "$out.png.tmp" "$out.svg.tmp"' EXIT

# One pass over runs.csv (for -f) and aggregate.csv: $tmp/data holds one block per series
# (x, then mean, low, high for each panel), $tmp/labels the series' names, $tmp/xtics the
# categories when x is text, $tmp/panels the panels' titles.
awk -v xkey="$xkey" -v metrics="$metrics" -v fraction="$fraction" -v tmp="$tmp" '
function csvsplit(line, f,    n, i, c, q, cur) {
  n = 0; cur = ""; q = 0
  for (i = 1; i <= length(line); i++) {
    c = substr(line, i, 1)
    if (q) {
      if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { cur = cur "\""; i++ } else q = 0 } else cur = cur c
    } else if (c == "\"") q = 1
    else if (c == ",") { f[++n] = cur; cur = "" }
    else cur = cur c
  }
  f[++n] = cur
  return n
}
function numeric(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
function fail(msg) { print "plot-sweep.sh: " msg > "/dev/stderr"; bad = 1; exit 2 }
BEGIN {
  split(fraction, fr, ">"); fmetric = fr[1]; flimit = fr[2] + 0
  agg = fraction != "" ? 2 : 1  # the file number of aggregate.csv
  npanels = 0
  if (fraction != "") panel[++npanels] = "fraction of runs with " fmetric " > " fr[2]
  nm = split(metrics, mlist, ",")
  for (i = 1; i <= nm; i++) panel[++npanels] = mlist[i] " (mean, 95 % CI)"
}
FNR == 1 { file++ }
# runs.csv: count per grid point (its values of the varied keys) the ok runs over the limit.
file < agg && FNR == 1 {
  n = csvsplit($0, h)
  for (i = 1; i <= n; i++) { if (h[i] == "scenario") scol = i; if (h[i] == fmetric) fcol = i }
  if (!fcol) fail("-f: no column " fmetric " in runs.csv")
  next
}
file < agg {
  csvsplit($0, f)
  if (f[3] != "ok") next
  key = ""
  for (i = 5; i < scol; i++) if (h[i] != "replicate") key = key SUBSEP f[i]
  total[key]++
  if (f[fcol] + 0 > flimit) over[key]++
  next
}
# aggregate.csv
FNR == 1 {
  n = csvsplit($0, h)
  for (i = 2; i <= n && h[i] != "runs"; i++) keys[++nkeys] = h[i]
  if (nkeys == 0) fail("the sweep varies no key")
  xcol = 2
  if (xkey != "") { xcol = 0; for (i = 1; i <= nkeys; i++) if (keys[i] == xkey) xcol = i + 1 }
  if (!xcol) fail("-x " xkey ": not a varied key (they are the columns after group in aggregate.csv)")
  for (i = 1; i <= n; i++) col[h[i]] = i
  for (i = 1; i <= nm; i++) if (!((mlist[i] "_mean") in col)) fail("-m: no metric " mlist[i] " in aggregate.csv")
  next
}
{
  csvsplit($0, f)
  x = f[xcol]
  if (!(x in xindex)) { xindex[x] = ++nx; xs[nx] = x; if (!numeric(x)) text = 1 }
  s = ""; key = ""
  for (i = 1; i <= nkeys; i++) {
    key = key SUBSEP f[i + 1]
    if (i + 1 != xcol) s = s (s == "" ? "" : " ") keys[i] "=" f[i + 1]
  }
  if (!(s in sindex)) { sindex[s] = ++ns; sname[ns] = s }
  line = ""
  if (fraction != "") {
    t = total[key]; p = t ? over[key] / t : 0; z = 1.959963985
    c = (p + z * z / (2 * t)) / (1 + z * z / t); hw = z * sqrt(p * (1 - p) / t + z * z / (4 * t * t)) / (1 + z * z / t)
    line = t ? p " " (c - hw) " " (c + hw) : "? ? ?"
  }
  for (i = 1; i <= nm; i++) {
    m = f[col[mlist[i] "_mean"]]; lo = f[col[mlist[i] "_ci95_lo"]]; hi = f[col[mlist[i] "_ci95_hi"]]
    if (m == "") m = "?"
    if (lo == "") { lo = m; hi = m }
    line = line (line == "" ? "" : " ") m " " lo " " hi
  }
  row[sindex[s], xindex[x]] = line
}
END {
  if (bad) exit 2
  for (s = 1; s <= ns; s++) {
    for (i = 1; i <= nx; i++) if ((s, i) in row) print (text ? i : xs[i]), row[s, i] > (tmp "/data")
    print "\n" > (tmp "/data")
    print (sname[s] == "" ? "all" : sname[s]) > (tmp "/labels")
  }
  if (text) for (i = 1; i <= nx; i++) print xs[i] > (tmp "/xtics")
  else if (nx <= 12) for (i = 1; i <= nx; i++) print xs[i] > (tmp "/xvalues")
  for (i = 1; i <= npanels; i++) print panel[i] > (tmp "/panels")
  print keys[xcol - 1] > (tmp "/xlabel")
}' $([ -n "$fraction" ] && echo "$dir/runs.csv") "$dir/aggregate.csv"

mapfile -t labels < "$tmp/labels"
if [ -n "$names" ]; then
  IFS=',' read -r -a given <<< "$names"
  [ ${#given[@]} -eq ${#labels[@]} ] || { echo "$0: -k: ${#given[@]} names for ${#labels[@]} lines" >&2; exit 2; }
  labels=("${given[@]}")
fi
# Column and key names in words, with their units, for titles and axes.
in_words() {
  local t="$1"
  t="${t//est_err_mean_m/mean estimation error (m)}"; t="${t//est_err_max_m/max estimation error (m)}"
  t="${t//track_err_mean_m/mean tracking error (m)}"; t="${t//track_err_max_m/max tracking error (m)}"
  t="${t//track_err_min_m/min tracking error (m)}"; t="${t//range_min_m/least true distance (m)}"
  t="${t//obs_score_gramian_s/Gramian observability score (s)}"; t="${t//obs_score_s/observability score (s)}"
  t="${t//filter_infeasible_steps/infeasible filter steps}"
  t="${t//ekf_pos_var_max_integral_m2s/EKF position variance integral (m² s)}"
  t="${t//noise.range_std/range noise std (m)}"; t="${t//filter.gamma/barrier gain γ (1\/s)}"
  t="${t//controller.observability_mpc.beta/MPC weight β}"
  printf "%s" "$t"
}
mapfile -t panels < "$tmp/panels"
for i in "${!panels[@]}"; do panels[$i]="$(in_words "${panels[$i]}")"; done
xlabel="$(in_words "$(cat "$tmp/xlabel")")"
np=${#panels[@]}
cols=$(( np < 2 ? 1 : 2 )); rows=$(( (np + cols - 1) / cols ))
gnuplot_text_ok "$out" "$title" "$xlabel" "$tmp"
for format in png svg; do
  {
    gnuplot_output "$format" $((620 * cols)) $((430 * rows + 120)) "$out.$format.tmp"
    echo "set datafile missing '?'"
    echo "set grid"
    echo "set key bmargin center horizontal maxrows 2"
    echo "set offsets graph 0.03, graph 0.03, graph 0.03, 0"
    [ "$logx" = 1 ] && echo "set logscale x"
    echo "set autoscale xfix"
    if [ -f "$tmp/xtics" ]; then
      mapfile -t cats < "$tmp/xtics"
      tics=""
      for i in "${!cats[@]}"; do tics+="${tics:+, }'$(gq "${cats[$i]}")' $((i + 1))"; done
      echo "set xtics ($tics)"
      echo "set xrange [0.5:$(( ${#cats[@]} ))+0.5]"
    elif [ -f "$tmp/xvalues" ]; then
      echo "set xtics ($(paste -sd, "$tmp/xvalues"))"  # tics at the swept values
    fi
    echo "array L[${#labels[@]}]"
    for i in "${!labels[@]}"; do echo "L[$((i + 1))] = '$(gq "${labels[$i]}")'"; done
    echo "set xlabel '$(gq "$xlabel")'"
    echo "set multiplot layout $rows,$cols title '$(gq "$title")'"
    for p in "${!panels[@]}"; do
      c=$(( 2 + 3 * p ))
      echo "set title '$(gq "${panels[$p]}")'"
      echo "plot for [s=1:${#labels[@]}] '$(gq "$tmp/data")' index (s-1) using 1:$c:$((c + 1)):$((c + 2)) with yerrorlines lw 1.5 pt 7 ps 0.6 title L[s]"
    done
    echo "unset multiplot"
  } > "$tmp/plot.gp"
  gnuplot "$tmp/plot.gp"
  mv "$out.$format.tmp" "$out.$format"
done
echo "wrote $out.png, $out.svg"
