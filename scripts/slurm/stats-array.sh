#!/bin/bash
# One shard of a statistics batch per Slurm array task (docs/statistics.md). Submit the whole
# batch as N tasks numbered 1..N:
#   sbatch --array=1-10 --cpus-per-task=8 scripts/slurm/stats-array.sh SCENARIO OUT RUNS [ARGS...]
# Task K writes OUT/shardK (the runs with index % N == K - 1); ARGS go to `vleader stats` as they
# are (e.g. --weights 0,100). A preempted or timed-out task resumes when resubmitted with the same
# command. Then, after the array has finished:
#   vleader stats-merge OUT/shard{1..10} -o OUT/all
# VLEADER names the vleader executable when it is not on PATH.
#SBATCH --job-name=vleader-stats
#SBATCH --array=1-10
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=1-N stats-array.sh SCENARIO OUT RUNS [vleader stats args...]" >&2
  exit 2
fi
scenario=$1 out=$2 runs=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}"
# The array's task count, not its last index: tasks are numbered 1..N.
N=${SLURM_ARRAY_TASK_COUNT:?}
exec "${VLEADER:-vleader}" -q stats "$scenario" -o "$out/shard$SLURM_ARRAY_TASK_ID" --runs "$runs" \
  --shard "$SLURM_ARRAY_TASK_ID/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
