#!/usr/bin/env bash
# One shard of a study, as one task of a Slurm job array (submit.sh submits
# it). Task i of N runs `testbed run --shard i/N` into OUT/shard_<i>.
#
#   sbatch --array=0-<N-1> shard.sbatch OUT SCENARIO [testbed run options…]
#
# TESTBED: the testbed binary (default: `testbed` on PATH). The task's CPUs
# (--cpus-per-task) become its worker threads.
#SBATCH --job-name=testbed-shard
set -euo pipefail
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=0-<N-1>}"
: "${SLURM_ARRAY_TASK_COUNT:?run this as a job array: sbatch --array=0-<N-1>}"
exec "${TESTBED:-testbed}" run --no-render -j "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --out "${out}/shard_${SLURM_ARRAY_TASK_ID}" "$@"
