#!/usr/bin/env bash
# Tests scripts/sweep-slurm.sh under a real Slurm: starts a throwaway single-node cluster from
# Debian's packages (munge, slurmctld, slurmd: scripts/setup.sh --with slurm), submits a small
# sweep as a 3-task job array with its dependent collect, waits for them, checks that runs.csv
# equals an unsharded sweep's (the clock-dependent columns aside), and stops the daemons. The daemons listen on
# the loopback interface only (ports 6817/6818 unless SLURM_TEST_PORT is set).
# Usage: scripts/test-slurm.sh [BUILD_DIR]
# Exit 0 passed, 1 failed, 77 skipped (not root, or Slurm not installed); ctest runs it
# as the test slurm_job_array.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-${OBS_TRACK_BUILD_DIR:-$root/build}}/obs_track"
[ -x "$bin" ] || { echo "test-slurm: no $bin (build first)" >&2; exit 2; }
missing=()
for p in munge slurmctld slurmd slurm-client; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Slurm is an extra of scripts/setup.sh (--with slurm): not installed, the test is skipped.
if [ ${#missing[@]} -gt 0 ]; then
  echo "test-slurm: skipped: needs slurm (${missing[*]}: scripts/setup.sh --with slurm)"
  exit 77
fi
# slurmd runs jobs as their user and needs root for that.
[ "$(id -u)" -eq 0 ] || { echo "test-slurm: skipped: slurmd needs root"; exit 77; }

t="$(mktemp -d /tmp/obs_track_slurm.XXXXXX)"
chmod 755 "$t"  # munged wants its socket's directories searchable by all
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$t"
}
trap cleanup EXIT
port="${SLURM_TEST_PORT:-6817}"
node="$(hostname -s)"
mkdir -p "$t/state" "$t/spool" "$t/munge"
export SLURM_CONF="$t/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=obs_track_test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

# munge: its own socket and key in the temporary directory, so nothing of the machine's is used.
dd if=/dev/urandom of="$t/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$t/munge/munge.key"
munged --force --foreground --key-file="$t/munge/munge.key" --socket="$t/munge/socket" \
  --pid-file="$t/munge/pid" --log-file="$t/munge/log" --seed-file="$t/munge/seed" 2>"$t/munge/out" &
pids+=($!)
cat >> "$SLURM_CONF" <<CONF
AuthInfo=socket=$t/munge/socket
CONF
sleep 1
slurmctld -D -i >"$t/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D >"$t/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o '%T' 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o '%T' | grep -q idle || { echo "test-slurm: the node did not come up" >&2; tail -20 "$t"/*.log >&2; exit 1; }

# A small sweep, run by Slurm in 3 shards, and once unsharded for comparison.
cat > "$t/sweep.yaml" <<SWEEP
sweep_version: 1
base: $root/scenarios/paper/table1/output_nocbf.yaml
seeds: 1-6
timeseries: false
set: {simulation.duration: 20}
axes:
  - filter.type: [none, cbf]
SWEEP
OBS_TRACK="$bin" "$root/scripts/sweep-slurm.sh" "$t/sweep.yaml" "$t/out" 3 --cpus-per-task=1
for _ in $(seq 120); do
  [ -z "$(squeue -h 2>/dev/null)" ] && [ -f "$t/out/runs.csv" ] && break
  sleep 1
done
"$bin" sweep "$t/sweep.yaml" -o "$t/whole" 2>/dev/null >/dev/null
# Blank the clock-dependent columns (src/obs_track/sim/metrics.hpp marks them).
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^(wall_time_s|controller_time_s|controller_time_per_step_us)$/) c[i] = 1 }
           { for (i in c) $i = ""; print }' OFS=, "$1"
}
if [ -f "$t/out/runs.csv" ] && [ "$(strip "$t/out/runs.csv")" = "$(strip "$t/whole/runs.csv")" ] &&
   [ "$(find "$t/out/slurm" -maxdepth 1 -name 'shard-*' | wc -l)" -eq 3 ]; then
  echo "test-slurm: passed: 3 array tasks and the collect job gave the unsharded runs.csv"
else
  echo "test-slurm: runs.csv differs or is missing" >&2
  ls -R "$t/out" >&2 || true
  cat "$t/out/slurm/"*.out "$t"/*.log >&2 || true
  exit 1
fi
