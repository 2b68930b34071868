#!/usr/bin/env bash
# Submits a study to Slurm: a job array of SHARDS tasks (shard.sbatch), then
# a merge job that starts when every task succeeded (merge.sbatch).
#
#   scripts/slurm/submit.sh [-n SHARDS] [-c CPUS_PER_TASK] OUT SCENARIO [run options…]
#
# OUT must be on a file system every node sees. Prints "<array id> <merge id>".
# Extra sbatch options (partition, account, time) go in SBATCH_* variables,
# e.g. SBATCH_PARTITION=batch. TESTBED names the binary (default: testbed).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shards=4
cpus=1
while getopts "n:c:" opt; do
  case $opt in
    n) shards=$OPTARG ;;
    c) cpus=$OPTARG ;;
    *) echo "usage: $0 [-n SHARDS] [-c CPUS_PER_TASK] OUT SCENARIO [run options…]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ $# -lt 2 ]; then
  echo "usage: $0 [-n SHARDS] [-c CPUS_PER_TASK] OUT SCENARIO [run options…]" >&2
  exit 2
fi
out=$(realpath -m "$1")
shift
mkdir -p "$out/logs"
export TESTBED="${TESTBED:-$(command -v testbed || echo testbed)}"
array=$(sbatch --parsable --export=ALL --array="0-$((shards - 1))" --cpus-per-task="$cpus" \
  --output="$out/logs/shard_%a.log" "$here/shard.sbatch" "$out" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --export=ALL --dependency="afterok:${array}" \
  --output="$out/logs/merge.log" "$here/merge.sbatch" "$out")
echo "${array} ${merge%%;*}"
