#!/usr/bin/env bash
# The input-aware minimum-range study (docs/results/min-range-input-aware.md): every
# scenario of scenarios/studies/min_range/ over seeds 1-100, one table per vehicle, then the
# page's tables (scripts/min-range-tables.py) and its figure (scripts/plot-min-range.sh).
# Usage: min-range-study.sh OBS_TRACK [SEEDS] [backup|sampled]   (SEEDS default 1-100; writes
# docs/results/data/min_range_*.csv; with `backup`, only the backup_set scenarios, into
# min_range_<vehicle>_backup.csv, which the tables append to the others' rows; with `sampled`,
# only the backup_set scenarios with the sampled condition (*_backup_sampled_*.yaml), into
# min_range_<vehicle>_sampled.csv, appended the same way)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 OBS_TRACK [SEEDS]" >&2; exit 2; }
bin="$1"; seeds="${2:-1-100}"; only="${3:-}"
forms="none exponential stopping backup"; suffix=""
[ "$only" = backup ] && { forms="backup"; suffix="_backup"; }
[ "$only" = sampled ] && { forms="backup_sampled"; suffix="_sampled"; }
[ -z "$only" ] || [ "$only" = backup ] || [ "$only" = sampled ] ||
  { echo "$0: the third argument is 'backup', 'sampled' or nothing" >&2; exit 2; }
dir="$root/scenarios/studies/min_range"
data="$root/docs/results/data"
mkdir -p "$data"
for vehicle in unicycle auv glider; do
  files=()
  for form in $forms; do
    for fb in state output; do files+=("$dir/${vehicle}_${form}_${fb}.yaml"); done
  done
  if [ "$vehicle" = glider ] && [ -z "$only" ]; then
    for form in exponential stopping; do
      for fb in state output; do files+=("$dir/${vehicle}_${form}_${fb}_no_flow_scale.yaml"); done
    done
  fi
  nice -n 10 "$bin" table "${files[@]}" --seeds "$seeds" -j 2 -o "$data/min_range_${vehicle}${suffix}.csv" >/dev/null
done
python3 "$root/scripts/min-range-tables.py" "$data" > "$root/docs/results/data/min_range_tables.md"
