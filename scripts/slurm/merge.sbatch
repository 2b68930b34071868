#!/usr/bin/env bash
# Merges the shards of a study (submit.sh submits it after the array, with
# --dependency=afterok): OUT/shard_*/partial.json → OUT/merged/report.json,
# trials.csv, summary.csv, byte for byte what one process writes.
#
#   sbatch --dependency=afterok:<array job id> merge.sbatch OUT
#SBATCH --job-name=testbed-merge
set -euo pipefail
out=$1
exec "${TESTBED:-testbed}" merge --out "${out}/merged" "${out}"/shard_*
