#!/usr/bin/env bash
# The glider runaway study's table (scenarios/studies/glider_runaway.yaml), from its runs.csv,
# as Markdown on stdout. Per grid point (depth reference x range noise x initial estimation
# error), over the seeds: the fraction of runaways without and with the barrier, the paired
# effect of the barrier (seeds it rescues, seeds it loses), and the barrier's infeasible steps.
# A run is a runaway when its max tracking error exceeds TRACK m AND its mean estimation error
# exceeds EST m (defaults 10 and 3): the glider ends far from the target with an estimate that
# never converged. The initial tracking error is sqrt(10) = 3.2 m and the tracked runs stay
# within about 6 m; the largest initial estimation error is 3 m.
# Usage: glider-runaway-table.sh [-t TRACK] [-e EST] RUNS_CSV
set -euo pipefail
track=10; est=3
while getopts "t:e:h" opt; do
  case "$opt" in
    t) track="$OPTARG" ;;
    e) est="$OPTARG" ;;
    *) echo "usage: $0 [-t TRACK] [-e EST] RUNS_CSV" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: $0 [-t TRACK] [-e EST] RUNS_CSV" >&2; exit 2; }
[ -r "$1" ] || { echo "$0: cannot read $1" >&2; exit 2; }

awk -v track="$track" -v est="$est" '
# Splits a CSV line with double-quoted fields into f[1..n]; returns n.
function split_csv(line, f,    n, i, c, q, cur) {
  n = 0; cur = ""; q = 0
  for (i = 1; i <= length(line); i++) {
    c = substr(line, i, 1)
    if (q) { if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { cur = cur c; i++ } else q = 0 } else cur = cur c }
    else if (c == "\"") q = 1
    else if (c == ",") { f[++n] = cur; cur = "" }
    else cur = cur c
  }
  f[++n] = cur
  return n
}
function col(name) { if (!(name in idx)) { print "missing column " name > "/dev/stderr"; exit 2 } return idx[name] }
function magnitude(v,    a, n) {   # "[1.8, -2.4]" -> 3
  gsub(/[\[\] ]/, "", v); n = split(v, a, ",")
  return sprintf("%.1f", sqrt(a[1] * a[1] + a[2] * a[2]))
}
NR == 1 {
  n = split_csv($0, h); for (i = 1; i <= n; i++) idx[h[i]] = i
  c_ref = col("controller.backstepping.depth_reference"); c_noise = col("noise.range_std")
  c_off = col("initial.estimate_offset"); c_filter = col("filter.type"); c_seed = col("seed"); c_status = col("status")
  c_tmax = col("track_err_max_m"); c_tmean = col("track_err_mean_m"); c_emean = col("est_err_mean_m")
  c_emax = col("est_err_max_m"); c_inf = col("filter_infeasible_steps")
  next
}
{
  split_csv($0, f)
  key = f[c_ref] SUBSEP f[c_noise] SUBSEP magnitude(f[c_off])
  if (!(key in seen)) { seen[key] = 1; order[++groups] = key }
  fl = f[c_filter]; s = f[c_seed]
  if (f[c_status] != "ok") { failed[key, fl]++; next }
  run = (f[c_tmax] + 0 > track + 0 && f[c_emean] + 0 > est + 0) ? 1 : 0
  runs[key, fl]++; away[key, fl] += run; rec[key, fl, s] = run; seeds[key, s] = 1
  tmean[key, fl] += f[c_tmean]; emean[key, fl] += f[c_emean]
  if (fl == "cbf") { inf[key] += f[c_inf]; if (f[c_inf] + 0 > infmax[key] + 0) infmax[key] = f[c_inf] + 0 }
}
END {
  print "| depth reference | range std (m) | initial estimation error (m) | seeds | runaways, no barrier | runaways, barrier | barrier rescues | barrier loses | mean tracking error, no barrier / barrier (m) | mean estimation error, no barrier / barrier (m) | infeasible steps per run, barrier (mean, max) | failed runs |"
  print "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for (g = 1; g <= groups; g++) {
    key = order[g]; split(key, k, SUBSEP)
    rescued = 0; lost = 0; paired = 0
    for (sk in seeds) {
      split(sk, p, SUBSEP); if (p[1] SUBSEP p[2] SUBSEP p[3] != key) continue
      s = p[4]
      if (!((key, "none", s) in rec) || !((key, "cbf", s) in rec)) continue
      paired++
      if (rec[key, "none", s] && !rec[key, "cbf", s]) rescued++
      if (!rec[key, "none", s] && rec[key, "cbf", s]) lost++
    }
    nn = runs[key, "none"]; nc = runs[key, "cbf"]
    printf "| %s | %s | %s | %d | %d/%d (%.0f %%) | %d/%d (%.0f %%) | %d | %d | %.2f / %.2f | %.2f / %.2f | %.1f, %d | %d |\n", \
      k[1], k[2], k[3], paired, away[key, "none"], nn, nn ? 100 * away[key, "none"] / nn : 0, \
      away[key, "cbf"], nc, nc ? 100 * away[key, "cbf"] / nc : 0, rescued, lost, \
      nn ? tmean[key, "none"] / nn : 0, nc ? tmean[key, "cbf"] / nc : 0, \
      nn ? emean[key, "none"] / nn : 0, nc ? emean[key, "cbf"] / nc : 0, \
      nc ? inf[key] / nc : 0, infmax[key], failed[key, "none"] + failed[key, "cbf"]
  }
}' "$1"
