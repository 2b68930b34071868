#!/usr/bin/env bash
# Merges the shards of a study (submit.sh submits it after the array, with
# --dependency=afterany): OUT/shard_*/partial.json → OUT/merged/report.json,
# trials.csv, summary.csv, byte for byte what one process writes, with the
# first trial's models/ and readings/, and OUT/junit.xml for a CI job. When a
# shard did not finish, the merge says which, with the command that reruns
# it, and how to resubmit the missing shards on Slurm (TESTBED_SLURM_DIR:
# the folder of these scripts, set by resubmit.sh, as Slurm runs a copy).
#
#   sbatch --dependency=afterany:<array job id> merge.sbatch OUT
#SBATCH --job-name=testbed-merge
set -euo pipefail
out=$1
shopt -s nullglob
shards=("${out}"/shard_*/)
read -r -a testbed <<<"${TESTBED:-testbed}"
status=0
if [ ${#shards[@]} -eq 0 ]; then
  echo "error: merge: no shard folder in ${out} (no shard started?)" >&2
  status=2
else
  "${testbed[@]}" merge --out "${out}/merged" --junit "${out}/junit.xml" "${shards[@]}" ||
    status=$?
fi
if [ "$status" -eq 2 ]; then
  echo "On Slurm, resubmit the shards with no partial result and a new merge with:" >&2
  echo "  ${TESTBED_SLURM_DIR:-scripts/slurm}/resubmit.sh ${out}" >&2
fi
exit "$status"
