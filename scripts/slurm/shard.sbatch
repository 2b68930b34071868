#!/usr/bin/env bash
# One shard of a study, as one task of a Slurm job array (submit.sh and
# resubmit.sh submit it). Task i of N runs `testbed run --shard i/N` into
# OUT/shard_<i>.
#
#   sbatch --array=<tasks> shard.sbatch OUT N SCENARIO [testbed run options…]
#
# TESTBED: the command that runs the testbed (default: `testbed` on PATH;
# several words allowed, e.g. "apptainer exec testbed.sif testbed"). The
# task's CPUs (--cpus-per-task) become its worker threads. Requeued by Slurm
# when its node fails.
#SBATCH --job-name=testbed-shard
#SBATCH --requeue
set -euo pipefail
out=$1
count=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=<tasks>}"
read -r -a testbed <<<"${TESTBED:-testbed}"
exec "${testbed[@]}" run --no-render -j "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${count}" \
  --out "${out}/shard_${SLURM_ARRAY_TASK_ID}" "$@"
