#!/usr/bin/env bash
# Resubmits the shards of a study (submit.sh) that wrote no partial result,
# as one job array, and a new merge job after it: the documented retry for
# a shard that failed (its log: OUT/logs/shard_<i>.log). A shard lost to a
# node failure or preemption is requeued by Slurm itself (--requeue).
#
#   resubmit.sh OUT          the shards of OUT with no OUT/shard_<i>/partial.json
#   resubmit.sh --all OUT    every shard (what submit.sh does)
#
# Prints "<array id> <merge id>", or says that nothing is missing.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
all=0
if [ "${1:-}" = "--all" ]; then all=1; shift; fi
[ $# -eq 1 ] || { echo "usage: $0 [--all] OUT" >&2; exit 2; }
out=$(realpath -m "$1")
[ -f "$out/submission" ] || { echo "$0: $out/submission not found (submit the study with submit.sh)" >&2; exit 2; }
shards="" cpus="" testbed="" args=()
# shellcheck source=/dev/null
source "$out/submission"
tasks=()
for ((i = 0; i < shards; ++i)); do
  if [ "$all" = 1 ] || [ ! -f "$out/shard_$i/partial.json" ]; then tasks+=("$i"); fi
done
if [ ${#tasks[@]} -eq 0 ]; then
  echo "$0: every shard of $out has its partial result; merge with: sbatch $here/merge.sbatch $out"
  exit 0
fi
list=$(IFS=,; echo "${tasks[*]}")
export TESTBED="$testbed" TESTBED_SLURM_DIR="$here"
array=$(sbatch --parsable --export=ALL --requeue --array="$list" --cpus-per-task="$cpus" \
  --output="$out/logs/shard_%a.log" "$here/shard.sbatch" "$out" "$shards" "${args[@]}")
array=${array%%;*}
merge=$(sbatch --parsable --export=ALL --dependency="afterany:${array}" \
  --output="$out/logs/merge.log" "$here/merge.sbatch" "$out")
echo "${array} ${merge%%;*}"
