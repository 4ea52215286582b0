#!/usr/bin/env bash
# Runs an obs_track sweep on a Slurm cluster as a job array, one array task per shard, then
# merges the shards with a job that waits for all of them (afterany: a shard whose runs failed
# exits 3, and its failures are recorded in runs.csv all the same).
#
#   scripts/sweep-slurm.sh SWEEP.yaml DIR SHARDS [SBATCH_OPTION ...]
#   e.g. scripts/sweep-slurm.sh scenarios/studies/unicycle_noise_gain.yaml /scratch/$USER/study 16 \
#          --cpus-per-task=8 --time=00:30:00 --partition=short
#
# DIR must be on a file system every node sees (the shards write their runs into it; the lock
# files use flock, which Linux NFS clients support). Each task uses the cores Slurm gives it
# (-j $SLURM_CPUS_PER_TASK). A task that is cut off (time limit, preemption, node failure)
# leaves its finished runs finished: resubmit the same command and only the rest is redone
# (or requeue the one shard: sbatch --array=I ...). OBS_TRACK names the executable (default: the
# build/obs_track next to this script, else obs_track on PATH).
#
# Inside an array task (SLURM_ARRAY_TASK_ID set) the script runs that task's shard; this is the
# mode the submitted job uses.
set -euo pipefail
usage() { echo "usage: $0 SWEEP.yaml DIR SHARDS [SBATCH_OPTION ...]" >&2; exit 2; }
[ $# -ge 3 ] || usage
sweep="$1"; dir="$2"; shards="$3"; shift 3
case "$shards" in ''|*[!0-9]*|0) echo "$0: SHARDS: expected a whole number >= 1, got '$shards'" >&2; exit 2 ;; esac
self="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"
bin="${OBS_TRACK:-}"
if [ -z "$bin" ]; then
  bin="$(dirname "$self")/../build/obs_track"
  [ -x "$bin" ] || bin="$(command -v obs_track || true)"
fi
[ -x "$bin" ] || { echo "$0: no obs_track executable (set OBS_TRACK)" >&2; exit 2; }
# sbatch reads '%' in --output as a pattern (%a, %j) and a path cannot carry a newline through
# its options: such a DIR would put the logs elsewhere.
case "$dir$bin" in
  *%*|*$'\n'*|*$'\r'*) echo "$0: DIR and OBS_TRACK cannot hold '%' or a newline (sbatch's --output): '$dir'" >&2; exit 2 ;;
esac

if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  exec "$bin" sweep "$sweep" -o "$dir" --shard "$SLURM_ARRAY_TASK_ID/$shards" -j "${SLURM_CPUS_PER_TASK:-1}"
fi

command -v sbatch >/dev/null || { echo "$0: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }
# Check the sweep file before queueing anything: a typo is reported now, not in N job logs.
"$bin" sweep "$sweep" -o "$dir" --dry-run
mkdir -p "$dir/slurm"
name="obs_track-$(basename "$sweep" .yaml)"
array_id="$(sbatch --parsable --job-name="$name" --array="1-$shards" --output="$dir/slurm/shard-%a.out" \
  --export=ALL,OBS_TRACK="$bin" "$@" "$self" "$sweep" "$dir" "$shards")"
array_id="${array_id%%;*}"
# --wrap's text is run by a shell on the node: every word is quoted for it (printf %q), so a
# path with a space, a quote or "$(...)" reaches obs_track as written and runs nothing.
collect_command="$(printf '%q ' "$bin" collect "$dir")"
collect_id="$(sbatch --parsable --job-name="$name-collect" --dependency="afterany:$array_id" \
  --output="$dir/slurm/collect.out" --wrap="$collect_command")"
echo "submitted shards as job array $array_id (1-$shards) and the collect as job ${collect_id%%;*};" \
     "results: $dir/runs.csv, $dir/aggregate.csv; logs: $dir/slurm/"
