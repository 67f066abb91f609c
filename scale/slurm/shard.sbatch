#!/bin/bash
# One shard of an ftarm study, as a task of a Slurm job array (submitted by submit.sh):
#   sbatch --array=0-(N-1) shard.sbatch STUDY ARGS...
# runs `ftarm STUDY ARGS... --shard $SLURM_ARRAY_TASK_ID/N --partial $FTARM_PARTS/shard-I.json`.
# N is $FTARM_SHARDS when set (a rerun of single shards submits a smaller array), else
# $SLURM_ARRAY_TASK_COUNT. The partial file appears only when the shard succeeded. The task
# uses --threads $SLURM_CPUS_PER_TASK (give --cpus-per-task in SBATCH_ARGS; not --threads in ARGS).
#SBATCH --job-name=ftarm-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${FTARM_PARTS:?set FTARM_PARTS to the directory of the partial files}"
FTARM=${FTARM:-ftarm}
I=${SLURM_ARRAY_TASK_ID:?not a job-array task}
N=${FTARM_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
exec "$FTARM" "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$I/$N" --partial "$FTARM_PARTS/shard-$I.json"
