#!/bin/bash
# A statistics batch on a real Slurm: starts a private single-node cluster on this machine (its
# own munge key and daemon, slurmctld and slurmd on 127.0.0.1, everything under one temporary
# directory), submits scripts/slurm/stats-array.sh (the script docs/statistics.md documents) as a
# 3-task array for a reduced batch, waits for it, merges the shards with `vleader stats-merge` and
# compares runs.csv byte for byte with the same batch run locally in one process. Stops what it
# started, whatever happens. Exit 77 (skipped) when Slurm or munge is not installed.
# Usage: slurm_stats_test.sh VLEADER REPO
set -euo pipefail
vleader=$1 repo=$2
for tool in munged munge slurmctld slurmd sbatch sinfo scancel; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool not installed (Debian: slurm-wlm munge)"; exit 77; }
done
dir=$(mktemp -d /tmp/vleader-slurm.XXXXXX)
chmod 700 "$dir"  # munged refuses keys and sockets in directories others can write
stop() {
  [ -f "$dir/slurmd.pid" ] && kill "$(cat "$dir/slurmd.pid")" 2>/dev/null || true
  [ -f "$dir/slurmctld.pid" ] && kill "$(cat "$dir/slurmctld.pid")" 2>/dev/null || true
  [ -f "$dir/munged.pid" ] && kill "$(cat "$dir/munged.pid")" 2>/dev/null || true
  sleep 1
  rm -rf "$dir"
}
trap stop EXIT
fail() {
  echo "FAILED: $*" >&2
  for log in "$dir"/*.log; do echo "--- $log" >&2; tail -20 "$log" >&2; done
  exit 1
}

dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$dir/munge.key"
munged --force --key-file="$dir/munge.key" --socket="$dir/munge.sock" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" || fail "munged did not start"

# Ports of this cluster only (a second test run or a real cluster may hold the defaults).
port=$((20000 + RANDOM % 20000))
node=$(hostname -s)
user=$(id -un)
mkdir -p "$dir/state" "$dir/spool"
cat >"$dir/slurm.conf" <<CONF
ClusterName=vleadertest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge.sock
CredType=cred/munge
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t | grep -q idle || fail "the node did not become idle"

# The reduced batch: 3 runs per weight at two weights (6 flights) in 3 shards.
scenario=$repo/scenarios/statistics.yaml
args=(--weights 0,100 --no-figures)
VLEADER=$vleader timeout 600 sbatch --wait --array=1-3 --cpus-per-task=1 --export=ALL \
  -o "$dir/task_%a.out" "$repo/scripts/slurm/stats-array.sh" "$scenario" "$dir/batch" 3 "${args[@]}" \
  || fail "the array job failed: $(cat "$dir"/task_*.out 2>/dev/null)"
"$vleader" stats-merge "$dir/batch/shard1" "$dir/batch/shard2" "$dir/batch/shard3" -o "$dir/merged" \
  --no-figures || fail "stats-merge failed"
"$vleader" -q stats "$scenario" -o "$dir/local" --runs 3 --jobs 2 "${args[@]}" || fail "the local batch failed"
cmp "$dir/merged/runs.csv" "$dir/local/runs.csv" || fail "runs.csv differs between the Slurm and the local batch"
echo "Slurm batch of $(($(wc -l <"$dir/local/runs.csv") - 1)) runs: runs.csv identical to the local batch"
