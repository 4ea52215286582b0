#!/usr/bin/env bash
# The example inputs of docs/results/hardening.md, one or more per class of the second hardening round, run
# against an obs_track executable: prints each command, its output (cut at 400 characters a
# line), its exit code, and what it left behind where that is the point. Each command gets 20 s
# (exit 124: killed, a hang). Scratch files go to a temporary directory, removed at the end.
# Usage: scripts/hardening-examples.sh [OBS_TRACK] [3]   (default: build/obs_track; 3: only the
#        third round's examples)
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
B="$(realpath "${1:-$root/build/obs_track}")"
cd "$root" || exit 1
S=scenarios/paper/table1/output_nocbf.yaml
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
# The same paths quoted for the shell (printf %q), for the commands that ex evaluates: a path
# with spaces stays one word there. A plain path is printed as it is.
Bq="$(printf %q "$B")"; Tq="$(printf %q "$T")"
round="${2:-all}"
# The non-finite fields of a summary.csv's row, by column name.
nonfinite() {
  [ -f "$1" ] || { echo "no $(basename "$1")"; return; }
  paste -d= <(head -n 1 "$1" | tr , '\n') <(tail -n 1 "$1" | tr , '\n') | grep -Ei '=-?(nan|inf)$' | grep -v '^barrier_' ||
    echo "no non-finite field (barrier columns aside)"
}

# ex COMMAND [CHECK]: the command (20 s at most), its output and exit code, then CHECK's output.
ex() {
  echo "\$ $1"
  eval "timeout 20 $1" > "$T"/out.txt 2>&1
  local rc=$?
  cut -c1-400 "$T"/out.txt | sed 's/^/  /'
  echo "  [exit $rc$([ $rc = 124 ] && echo ': killed after 20 s')]"
  if [ -n "${2:-}" ]; then echo "  \$ $2"; eval "$2" 2>&1 | sed 's/^/    /'; fi
}
if [ "$round" != 3 ]; then
ex "$Bq table $S --seeds 18446744073709551615-18446744073709551616 -o $Tq/t.csv"
ex "$Bq table $S --seeds 18446744073709551615 -o $Tq/t.csv --set simulation.duration=1 > /dev/null" "tail -n 1 $Tq/t.csv | cut -c1-70"
ex "$Bq run $S -o $Tq/r --seed -1"
ex "$Bq sweep scenarios/studies/unicycle_noise_gain.yaml -o $Tq/s -j 100000"
printf "sweep_version: 1\nbase: %s\naxes:\n" "$root/$S" > "$T"/wide.yaml; for k in $(seq 0 63); do echo "  - key$k: [1, 2]" >> "$T"/wide.yaml; done
ex "$Bq sweep $Tq/wide.yaml -o $Tq/s --dry-run --force"
mkfifo "$T"/fifo.yaml
ex "$Bq validate /dev/zero"
ex "$Bq validate $Tq/fifo.yaml"
ex "echo | $Bq validate /dev/stdin"
ex "$Bq validate /dev/stdin < $S"
ex "$Bq sweep /dev/urandom -o $Tq/s"
mkdir -p "$T"/run; mkfifo "$T"/run/summary.csv
ex "$Bq run $S -o $Tq/run --set simulation.duration=1" "ls -l $Tq/run | cut -c1-10,45-"
ex "$Bq run $S -o $Tq/new/a/b --set simulation.duration=1 --set fault.nonfinite_derivative_at=0.5" "ls -R $Tq/new"
ex "$Bq run $S -o $Tq/r --set controller.one_step_mpc.turn_rate_tolerance=1e-300"
ex "$Bq run $S -o $Tq/r2 --set scores.gramian_perturbation=1e-300 --set simulation.duration=2" "nonfinite $Tq/r2/summary.csv"
ex "$Bq run $S -o $Tq/r --set initial.relative_position=[1e200,0]"
ex "$Bq run $S -o $Tq/r --set scores.gramian_perturbation=5e-324 --set simulation.duration=2" "ls $Tq/r"
ex "$Bq run $S -o $Tq/r3 --set target.period=5e-324 --set simulation.duration=1" "ls $Tq/r3"
ex "$Bq run $S -o $Tq/r --set controller.nominal=observability_mpc --set controller.observability_mpc.horizon=50 --set controller.observability_mpc.max_evaluations=100000 --set simulation.duration=300"
printf "sweep_version: 1\nbase: %s\ntimeseries: false\nset: {simulation.duration: 1}\naxes:\n  - name: [\"a\\\\nb\", plain]\n" "$root/$S" > "$T"/nl.yaml
ex "$Bq sweep $Tq/nl.yaml -o $Tq/nl"
# Class 6: a deleted plan.csv, then another sweep with the same run names.
printf "sweep_version: 1\nbase: %s\ntimeseries: false\nseeds: 1-2\nset: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n" "$root/$S" > "$T"/a.yaml
sed 's/duration: 1}/duration: 2}/' "$T"/a.yaml > "$T"/b.yaml
"$B" sweep "$T"/a.yaml -o "$T"/ab > /dev/null 2>&1; rm -f "$T"/ab/plan.csv
ex "$Bq sweep $Tq/b.yaml -o $Tq/ab --dry-run"
# Classes 2 and 3 on a recorded target's track file: a bad file is one located line, exit 2,
# nothing written; a FIFO or a device is refused before it is read; a path with spaces and quotes
# is read as it is.
mkdir -p "$T/rt"
# track FILE: rt.yaml naming FILE as its track, and no output left from an earlier example.
track() { rm -rf "$T/rt/out"; printf "schema_version: 1\nname: rt\nvehicle: {type: unicycle}\ntarget:\n  type: recorded\n  file: %s\nsimulation: {duration: 10}\n" "$1" > "$T"/rt/rt.yaml; }
bad_track() {  # bad_track NAME CSV: the file NAME holding CSV (printf's format), then a run on it
  # shellcheck disable=SC2059 # the CSV is given as printf's format, its \n escapes meant
  printf "$2" > "$T/rt/$1"; track "$1"
  ex "$Bq run $Tq/rt/rt.yaml -o $Tq/rt/out" "cat $Tq/rt/$1 | tr '\\n' '|'; echo; ls $Tq/rt/out"
}
track missing.csv; ex "$Bq run $Tq/rt/rt.yaml -o $Tq/rt/out" "ls $Tq/rt/out"
bad_track decreasing.csv 't,x,y\n0,0,0\n5,1,0\n5,2,0\n20,3,0\n'
bad_track nan.csv 't,x,y\n0,0,0\n5,nan,0\n20,3,0\n'
bad_track one_row.csv 't,x,y\n0,0,0\n'
bad_track short.csv 't,x,y\n0,0,0\n5,1,0\n'
bad_track unknown_column.csv 't,x,y,speed\n0,0,0,1\n20,1,0,1\n'
bad_track far.csv 't,x,y\n0,0,0\n5,1e300,0\n20,3,0\n'
bad_track fast.csv 't,x,y\n0,0,0\n1e-300,1,0\n20,3,0\n'
bad_track deep.csv 't,x,y,z\n0,0,0,1\n20,1,0,1e9\n'
mkfifo "$T"/rt/fifo.csv; track fifo.csv; ex "$Bq run $Tq/rt/rt.yaml -o $Tq/rt/out" "ls $Tq/rt/out"
track /dev/zero; ex "$Bq run $Tq/rt/rt.yaml -o $Tq/rt/out" "ls $Tq/rt/out"
printf 't,x,y\n0,0,0\n20,1,0\n' > "$T/rt/a track 'q' \$(x).csv"
track "\"a track 'q' \$(x).csv\""; ex "$Bq run $Tq/rt/rt.yaml -o $Tq/rt/out" "ls $Tq/rt/out"
# Class 6 with a recorded target: the track file edited after a sweep; its runs are not finished.
printf "sweep_version: 1\nbase: rt.yaml\ntimeseries: false\nseeds: 1-2\nset: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n" > "$T"/rt/sweep.yaml
"$B" sweep "$T"/rt/sweep.yaml -o "$T"/rt/sw > /dev/null 2>&1; printf 't,x,y\n0,0,0\n20,2,0\n' > "$T/rt/a track 'q' \$(x).csv"
ex "$Bq sweep $Tq/rt/sweep.yaml -o $Tq/rt/sw --dry-run"
# Class 3 on the stopping_distance barrier: a braking budget of 1e-200 of the vehicle's limit.
ex "$Bq run scenarios/studies/min_range/unicycle_stopping_output.yaml -o $Tq/sd --set simulation.duration=20 --set filter.barriers.stopping_distance.braking_scale=1e-200" "ls $Tq/sd"
# Class 3 on the auv: a value past a key's end, and the special doubles, as for the other vehicles.
ex "$Bq run scenarios/auv/output_cbf.yaml -o $Tq/auv --set initial.relative_position=[1e200,0]"
ex "$Bq run scenarios/auv/output_cbf.yaml -o $Tq/auv --set noise.range_std=.nan"
# Class 8: sweep-slurm.sh (of the executable's source tree) with a fake sbatch that runs --wrap
# with sh, a fake obs_track that records its arguments, and a DIR holding a quote and $(...).
mkdir -p "$T/bin" "$T/slurm"
# shellcheck disable=SC2016 # the fake sbatch's own script, expanded when it runs
printf '#!/bin/sh\nfor a in "$@"; do case "$a" in --wrap=*) sh -c "${a#--wrap=}";; esac; done\necho 4242\n' > "$T/bin/sbatch"
printf '#!/bin/sh\necho "obs_track called with: $*" >> "%s/calls.txt"\n' "$T" > "$T/bin/obs_track"
chmod +x "$T/bin/sbatch" "$T/bin/obs_track"
slurm_script="$(dirname "$B")/../scripts/sweep-slurm.sh"
cd "$T/slurm" || exit 1
ex "env PATH=$Tq/bin:\$PATH OBS_TRACK=$Tq/bin/obs_track bash $slurm_script sweep.yaml \"out dir 'q' x'\\\$(touch pwned)'y\" 2" "cat $Tq/calls.txt; ls $Tq/slurm"
cd "$root" || exit 1
fi

# The third round.
echo "== third round"
# Class 1: a sweep's own files read back. A small sweep, then its result.csv edited, replaced by a
# FIFO, its plan.csv edited; the paper's values file with CRLF and a BOM, then with '0.5abc'.
printf "sweep_version: 1\nbase: %s\ntimeseries: false\nseeds: 1-2\naxes:\n  - filter.gamma: [0.1, 0.2]\nset:\n  simulation.duration: 2\n" "$root/$S" > "$T"/sw.yaml
"$B" sweep "$T"/sw.yaml -o "$T"/sw > /dev/null 2>&1
R="$T/sw/0000_gamma=0.1_seed=1/result.csv"
python3 - "$R" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
rows[1][rows[0].index('est_err_mean_m')] = 'nan'
csv.writer(open(sys.argv[1], 'w'), lineterminator='\n').writerows(rows)
PY
ex "$Bq collect $Tq/sw" "grep -c ',nan,nan,nan,nan,nan,nan,0\.' $Tq/sw/aggregate.csv"
ex "$Bq sweep $Tq/sw.yaml -o $Tq/sw"
rm "$R"; mkfifo "$R"
ex "$Bq sweep $Tq/sw.yaml -o $Tq/sw"
rm "$R"; "$B" sweep "$T"/sw.yaml -o "$T"/sw > /dev/null 2>&1
sed -i '3s/^1,/1x,/' "$T"/sw/plan.csv
ex "$Bq collect $Tq/sw"
printf 'scenario,est_err_max_m\ntable1/output_cbf,0.5abc\n' > "$T"/paper.csv
ex "$Bq table scenarios/paper/table1/output_cbf.yaml --seeds 1 --set simulation.duration=1 -o $Tq/t.csv --paper $Tq/paper.csv"
# Class 2: a link at a result's name and at the lock's; an output that is an input.
mkdir -p "$T"/l1 "$T"/l2; echo keep > "$T"/victim.txt
ln -s "$T"/victim.txt "$T"/l1/summary.csv
ex "$Bq run $S -o $Tq/l1 --set simulation.duration=1" "cat $Tq/victim.txt; ls -A $Tq/l1"
ln -s "$T"/planted "$T"/l2/.obs_track.lock
ex "$Bq run $S -o $Tq/l2 --set simulation.duration=1" "ls $Tq/planted"
cp $S "$T"/s.yaml
ex "$Bq table $Tq/s.yaml --seeds 1 --set simulation.duration=1 -o $Tq/s.yaml" "head -c 60 $Tq/s.yaml; echo"
# Class 3: a table whose backup-set rollouts would take hours, refused up front.
ex "$Bq table $S --seeds 1-1000 -o $Tq/w.csv --set filter.type=cbf --set filter.barriers.backup_set.enabled=true --set filter.barriers.backup_set.horizon=600 --set filter.barriers.backup_set.step=0.06"
# Class 4: a record names the files it read by SHA-256; the track edited after the record.
mkdir -p "$T"/rec; cp scenarios/examples/tracks/survey_boat.csv "$T"/rec/track.csv
sed 's#^  file: .*#  file: track.csv#' scenarios/examples/recorded_track.yaml > "$T"/rec/s.yaml
"$B" run "$T"/rec/s.yaml -o "$T"/rec/out --set simulation.duration=2 > /dev/null 2>&1
ex "grep -E 'SHA-256|file_sha256' $Tq/rec/out/scenario.yaml" "sha256sum $Tq/rec/track.csv $Tq/rec/s.yaml"
echo >> "$T"/rec/track.csv
ex "$Bq run $Tq/rec/out/scenario.yaml -o $Tq/rec/again"
# Class 5: two documents in one --set value; a key reached through an alias; stdout on a full device.
ex "$Bq validate $S --set 'filter.gamma=0.3
---
0.5'"
printf "schema_version: 1\nvehicle:\n  type: unicycle\n  speed_max: &s 1.0\nsimulation:\n  duration: *s\n" > "$T"/alias.yaml
ex "$Bq run $Tq/alias.yaml -o $Tq/al --set vehicle.speed_max=2" "grep -E '^  (speed_max|duration):' $Tq/al/scenario.yaml"
ex "$Bq keys > /dev/full"
# Class 10: a huge --set value; nesting deeper than the parser's guard.
ex "$Bq validate $S --set vehicle.speed_max=\$(head -c 100000 /dev/zero | tr '\\0' z)"
python3 -c "print('schema_version: 1\na: ' + '[' * 3000 + ']' * 3000)" > "$T"/deep.yaml
ex "$Bq validate $Tq/deep.yaml"
