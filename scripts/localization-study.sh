#!/usr/bin/env bash
# The target-localization study (docs/results/localization.md), end to end:
#   1. the one-tracker case (scenarios/localization/one_tracker.yaml) over seeds 1-100: the
#      table and its per-run rows, each seed's E_loc over time (sampled every second) and seed 1's
#      paths (tracker, target, estimated target);
#   2. study (a): the paper's Table I claims C1-C5 as the range link degrades: the range period
#      (0.2, 1, 2, 5 s) and the loss rate (0, 0.1, 0.3, 0.5), independent and bursty (mean burst
#      3 pings), each over seeds 1-100;
#   3. study (b): the one-tracker case under multipath returns (ranging.outlier 0, 0.05, 0.2,
#      the default `bias` model) with the plain update, the chi-square gate (0.9973) and the gate
#      plus the Huber weight (1.345), seeds 1-100;
#   3b. study (c): the bearing-rate barrier on and off, on the setup's pursuit and with its circle
#      frozen (scenarios/localization/station_keeping*.yaml), and the Singer model on the setup's case;
#   4. performance: the whole-process wall time of a one-tracker run (450 s) and of a Table I run
#      (scenarios/paper/table1/output_cbf.yaml, 250 s), RUNS of each (default 11) interleaved,
#      and `obs_track bench` of both (5 runs);
#   5. the data reduced into docs/results/data/localization/ (with RUN_INFO: date, commit,
#      machine, load) and the page rendered (scripts/render-localization.py).
# Everything goes to results/localization/ first; only small files reach docs/. The program is
# OBS_TRACK_BIN, or build/obs_track (scripts/build.sh makes it); JOBS (default: every core) sets
# `obs_track table -j`. Start it under `nice` to share the machine: the niceness is recorded.
set -euo pipefail
export LC_ALL=C
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bin="${OBS_TRACK_BIN:-$root/build/obs_track}"
if [ ! -x "$bin" ]; then
  echo "localization-study: $bin: no such program (run scripts/build.sh, or set OBS_TRACK_BIN)" >&2
  exit 2
fi
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
res="$root/results/localization"
data="$root/docs/results/data/localization"
jobs=(-j "${JOBS:-0}")
seeds=1-100
perf_runs="${RUNS:-11}"
one=scenarios/localization/one_tracker.yaml
t1dir=scenarios/paper/table1
t1=("$t1dir/state_nocbf.yaml" "$t1dir/output_nocbf.yaml" "$t1dir/state_cbf.yaml" "$t1dir/output_cbf.yaml")
rm -rf "$res"
mkdir -p "$res" "$data"
rm -f "$data"/*.csv "$data"/*.txt "$data/RUN_INFO"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
# Whether the tree the program and the scenarios come from is the commit's, at the start.
dirty=""
git -C "$root" diff --quiet HEAD -- src scenarios scripts/localization-study.sh 2>/dev/null ||
  dirty=" (with uncommitted changes to src/, scenarios/ or this script)"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(date +%s)

# Exit code 3 of `obs_track table`: some runs failed (counted in its table); keep going.
table() { "$bin" table "$@" --seeds "$seeds" "${jobs[@]}" >/dev/null || [ $? -eq 3 ]; }

# 1. The one-tracker case.
echo "== one tracker, seeds $seeds"
table "$one" -o "$res/one_tracker.csv" --runs "$res/one_tracker_runs.csv" --markdown "$res/one_tracker.md"
echo "== one tracker: each seed's timeseries, reduced to E_loc every second"
mkdir -p "$res/series"
for seed in $(seq 1 100); do
  "$bin" run "$one" --seed "$seed" -o "$res/run" >/dev/null
  # Every tenth sample (dt = 0.1 s): t and target_err; seed 1's paths besides.
  awk -F, -v seed="$seed" -v paths="$res/series/paths.csv" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    (NR - 2) % 10 == 0 {
      print $c["t"] "," $c["target_err"]
      if (seed == 1) print $c["t"] "," $c["x"] "," $c["y"] "," $c["target_x"] "," $c["target_y"] "," \
                           $c["est_q_x"] "," $c["est_q_y"] > paths
    }' "$res/run/timeseries.csv" > "$res/series/$seed.csv"
  if [ "$seed" = 1 ]; then
    cp "$res/run/summary.csv" "$res/seed1_summary.csv"
    cp "$res/run/scenario.yaml" "$res/seed1_scenario.yaml"
  fi
done
rm -rf "$res/run"

# 2. Study (a): Table I's claims as the link degrades.
echo "== study (a): Table I's claims, range period and losses"
study_a=()
a_case() {  # NAME FAMILY VALUE MODEL BURST --set ...
  local name="$1" family="$2" value="$3" model="$4" burst="$5"
  shift 5
  echo "   $name"
  table "${t1[@]}" -o "$res/a_$name.csv" --claims "$res/a_${name}_claims.csv" --markdown "$res/a_$name.md" "$@"
  study_a+=("$name:$family:$value:$model:$burst")
}
for p in 0.2 1 2 5; do
  a_case "period_$p" period "$p" independent 1 --set "ranging.period=$p"
done
for d in 0 0.1 0.3 0.5; do
  a_case "dropout_independent_$d" dropout "$d" independent 1 --set "ranging.dropout=$d" \
    --set ranging.dropout_model=independent
done
# Bursts of mean 3 pings: the chain needs burst_length >= dropout / (1 - dropout), 1 at 0.5.
for d in 0 0.1 0.3 0.5; do
  a_case "dropout_bursty_$d" dropout "$d" bursty 3 --set "ranging.dropout=$d" \
    --set ranging.dropout_model=bursty --set ranging.burst_length=3
done

# 3. Study (b): multipath returns and the robust update.
echo "== study (b): one tracker, multipath returns x the robust update"
study_b=()
gate=0.9973   # 3 sigma
huber=1.345
for o in 0 0.05 0.2; do
  for u in plain gate gate_huber; do
    case "$u" in
      plain) gp=0 hk=0 ;;
      gate) gp=$gate hk=0 ;;
      gate_huber) gp=$gate hk=$huber ;;
    esac
    echo "   outlier $o, $u"
    table "$one" -o "$res/b_${o}_$u.csv" --runs "$res/b_${o}_${u}_runs.csv" --set "ranging.outlier=$o" \
      --set "estimation.gate_probability=$gp" --set "estimation.huber_threshold=$hk"
    study_b+=("$o:$u:$gp:$hk")
  done
done

# 3b. Study (c): the bearing-rate barrier on and off, on the setup's pursuit and with its circle
# frozen (station keeping); and the second motion model (target_singer) on the setup's case.
echo "== study (c): the bearing-rate barrier, station keeping; the Singer model"
study_c=()
for c in one_tracker one_tracker_bearing_rate station_keeping station_keeping_bearing_rate; do
  echo "   $c"
  table "scenarios/localization/$c.yaml" -o "$res/c_$c.csv" --runs "$res/c_${c}_runs.csv"
  study_c+=("$c")
done
echo "   one_tracker with target_singer"
table "$one" -o "$res/c_one_tracker_singer.csv" --runs "$res/c_one_tracker_singer_runs.csv" \
  --set estimation.estimator=target_singer --set "estimation.target_singer.initial_position=[-20, -15]" \
  --set "estimation.target_singer.initial_velocity=[-0.5, 0.5]"
study_c+=("one_tracker_singer")

# 4. Performance: whole processes, the two cases interleaved so that both see the same load.
echo "== performance: $perf_runs whole runs of each case"
echo "case,scenario,run,wall_s" > "$res/perf_runs.csv"
for i in $(seq 1 "$perf_runs"); do
  for c in "one_tracker:$one" "table1_output_cbf:$t1dir/output_cbf.yaml"; do
    name="${c%%:*}" scen="${c#*:}"
    s="$EPOCHREALTIME"
    "$bin" run "$scen" -o "$res/perf/$name" >/dev/null
    e="$EPOCHREALTIME"
    echo "$name,$scen,$i,$(awk -v s="$s" -v e="$e" 'BEGIN { printf "%.6f", e - s }')" >> "$res/perf_runs.csv"
  done
done
echo "== bench (5 runs each)"
bench_at="$(date -u '+%Y-%m-%d %H:%M UTC')"
"$bin" bench "$one" --runs 5 > "$res/bench_one_tracker.txt"
"$bin" bench "$t1dir/output_cbf.yaml" --runs 5 > "$res/bench_table1_output_cbf.txt"

# 5. The data for the page.
echo "== docs/results/data/localization/"
"$python" - "$res" "$data" "${study_a[*]}" "${study_b[*]}" "${study_c[*]}" <<'PY'
import csv, math, os, sys
import yaml

res, data, study_a, study_b, study_c = sys.argv[1:6]


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def write(name, header, rows):
    with open(os.path.join(data, name), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def g(x, digits):
    x = float(x)
    return "nan" if math.isnan(x) else f"{x:.{digits}g}"


RUN_COLUMNS = ["seed", "target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m", "est_err_mean_m",
               "track_err_mean_m", "range_pings", "range_dropped", "range_outliers", "range_rejected",
               "nis_mean", "nis_band_low", "nis_band_high", "nees_mean", "nees_band_low", "nees_band_high",
               "health_ok", "wall_time_s"]

# The one-tracker table (one row, every statistic) and its runs (the columns the page reads).
with open(os.path.join(res, "one_tracker.csv"), "rb") as f, open(os.path.join(data, "one_tracker.csv"), "wb") as o:
    o.write(f.read())
runs = read(os.path.join(res, "one_tracker_runs.csv"))
write("one_tracker_runs.csv", RUN_COLUMNS, [[r[c] for c in RUN_COLUMNS] for r in runs])
s1 = read(os.path.join(res, "seed1_summary.csv"))[0]
write("seed1_summary.csv", ["seed"] + RUN_COLUMNS[1:], [[s1["seed"]] + [s1[c] for c in RUN_COLUMNS[1:]]])

# E_loc every second, one column per seed (3 significant digits: a figure's data).
series = {}
for seed in range(1, 101):
    with open(os.path.join(res, "series", f"{seed}.csv"), encoding="utf-8") as f:
        series[seed] = [line.rstrip("\n").split(",") for line in f if line.strip()]
times = [row[0] for row in series[1]]
for seed, rows in series.items():
    if [row[0] for row in rows] != times:
        sys.exit(f"localization-study: seed {seed}: its samples' times differ from seed 1's")
write("target_err_series.csv", ["t"] + [f"seed_{s}" for s in range(1, 101)],
      [[g(t, 6)] + [g(series[s][k][1], 3) for s in range(1, 101)] for k, t in enumerate(times)])
with open(os.path.join(res, "series", "paths.csv"), encoding="utf-8") as f:
    paths = [line.rstrip("\n").split(",") for line in f if line.strip()]
write("seed1_paths.csv", ["t", "x", "y", "target_x", "target_y", "est_q_x", "est_q_y"],
      [[g(p[0], 6)] + [g(v, 5) for v in p[1:]] for p in paths])

# The settings the page describes, from the resolved scenarios (every default filled in): the
# one-tracker case's (seed 1's run) and Table I's (output_cbf's performance run).
SETTINGS = ["simulation.duration", "simulation.dt", "scores.settle_time", "noise.range_std", "ranging.period",
            "ranging.outlier_model", "ranging.outlier_bias", "estimation.target_cv.range_variance",
            "controller.pursuit_circle.radius"]
settings, durations = [], {}
for name, resolved in (("one_tracker", os.path.join(res, "seed1_scenario.yaml")),
                       ("table1_output_cbf", os.path.join(res, "perf", "table1_output_cbf", "scenario.yaml"))):
    sc = yaml.safe_load(open(resolved, encoding="utf-8"))
    for key in SETTINGS:
        v = sc
        for part in key.split("."):
            v = v.get(part) if isinstance(v, dict) else None
        if v is not None:
            settings.append([name, key, v])
    durations[name] = (float(sc["simulation"]["duration"]), float(sc["simulation"]["dt"]))
write("settings.csv", ["case", "key", "value"], settings)

# Study (a): every seed's claims and the four cases' means, per condition.
claims, cases = [], []
for item in study_a.split():
    name, family, value, model, burst = item.split(":")
    for r in read(os.path.join(res, f"a_{name}_claims.csv")):
        claims.append([name, r["seed"]] + [r[f"C{k}"] for k in range(1, 6)])
    for r in read(os.path.join(res, f"a_{name}.csv")):
        cases.append([name, family, value, model, burst, os.path.basename(r["scenario"])[:-len(".yaml")], r["seeds"],
                      r["runs_failed"], r["est_err_mean_m_mean"], r["track_err_mean_m_mean"],
                      r["range_pings_mean"], r["range_dropped_mean"]])
write("study_a_claims.csv", ["condition", "seed", "C1", "C2", "C3", "C4", "C5"], claims)
write("study_a_cases.csv", ["condition", "family", "value", "dropout_model", "burst_length", "case", "seeds",
                            "runs_failed",
                            "est_err_mean_m_mean", "track_err_mean_m_mean", "range_pings_mean",
                            "range_dropped_mean"], cases)

# Study (b): every run.
B_COLUMNS = ["seed", "target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m", "range_pings",
             "range_outliers", "range_rejected", "nis_mean", "nees_mean", "health_ok"]
rows_b, failed_b = [], []
for item in study_b.split():
    outlier, update, gp, hk = item.split(":")
    t = read(os.path.join(res, f"b_{outlier}_{update}.csv"))[0]
    failed_b.append([outlier, update, gp, hk, t["seeds"], t["runs_failed"]])
    for r in read(os.path.join(res, f"b_{outlier}_{update}_runs.csv")):
        rows_b.append([outlier, update] + [r[c] for c in B_COLUMNS])
write("study_b_runs.csv", ["outlier", "update"] + B_COLUMNS, rows_b)
write("study_b_tables.csv", ["outlier", "update", "gate_probability", "huber_threshold", "seeds", "runs_failed"],
      failed_b)

# Study (c): every run.
C_COLUMNS = ["seed", "target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m", "filter_active_steps",
             "filter_infeasible_steps", "nees_mean", "health_ok"]
rows_c = []
for case in study_c.split():
    t = read(os.path.join(res, f"c_{case}.csv"))[0]
    if t["runs_failed"] not in ("0", "0.0"):
        sys.exit(f"localization-study: study (c) {case}: {t['runs_failed']} runs failed")
    for r in read(os.path.join(res, f"c_{case}_runs.csv")):
        rows_c.append([case] + [r[c] for c in C_COLUMNS])
write("study_c_runs.csv", ["case"] + C_COLUMNS, rows_c)

# Performance.
perf = read(os.path.join(res, "perf_runs.csv"))
write("perf_runs.csv", ["case", "scenario", "run", "wall_s", "duration_s", "dt_s"],
      [[p["case"], p["scenario"], p["run"], p["wall_s"]] + [g(v, 6) for v in durations[p["case"]]] for p in perf])
for name in ("bench_one_tracker.txt", "bench_table1_output_cbf.txt"):
    with open(os.path.join(res, name), "rb") as f, open(os.path.join(data, name), "wb") as o:
        o.write(f.read())
PY

# Seed 1 against the commit's golden (tests/golden/localization_seed1.csv): the program in use
# gives what the test suite of this commit expects.
golden="$("$python" - "$root/tests/golden/localization_seed1.csv" "$res/seed1_summary.csv" <<'PY'
import csv, sys
gold = next(csv.DictReader(open(sys.argv[1])))
run = next(csv.DictReader(open(sys.argv[2])))
cols = [c for c in ("target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m") if c + "_mean" in gold]
same = all(abs(float(gold[c + "_mean"]) - float(run[c])) <= 1e-9 * max(1.0, abs(float(run[c]))) for c in cols)
print(("same" if same else "differs") + " in " + ", ".join(cols))
PY
)"
# The program as the page names it: its path if it is in the repository, else only that it was given.
case "$(realpath "$bin")" in
  "$(realpath "$root")"/*) program="$(realpath --relative-to="$root" "$bin")" ;;
  *) program="OBS_TRACK_BIN" ;;
esac
{
  echo "date=$started"
  echo "commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$dirty"
  echo "machine=$(nproc) cores, $(uname -m), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  echo "load_before=$load_before"
  echo "load_after=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "wall_time_s=$(( $(date +%s) - t0 ))"
  echo "jobs=${JOBS:-0}"
  echo "nice=$(nice)"
  echo "program=$program, $("$bin" --version), sha256 $(sha256sum "$bin" | cut -c1-12)"
  echo "golden_seed1=$golden"
  echo "bench=$bench_at"
  echo "perf_runs=$perf_runs"
} > "$data/RUN_INFO"
"$python" scripts/render-localization.py
echo "wrote $data/ and docs/results/localization.md ($(du -sh "$data" | cut -f1)), in $(( $(date +%s) - t0 )) s"
