#!/usr/bin/env bash
# Submits a study to Slurm: a job array of SHARDS tasks (shard.sbatch), then
# a merge job (merge.sbatch) that starts when every task has ended and says
# which shard did not finish, if one did not.
#
#   submit.sh [-n SHARDS] [-c CPUS_PER_TASK] OUT SCENARIO [run options…]
#
# OUT must be on a file system every node sees; the submission is kept in
# OUT/submission so that resubmit.sh OUT reruns only the shards that wrote
# no partial result. Prints "<array id> <merge id>".
#
# TESTBED is the command that runs the testbed on a node (default: testbed
# on PATH, e.g. the Debian package's /usr/bin/testbed). It may be several
# words, e.g. TESTBED="apptainer exec /shared/testbed.sif testbed" for the
# container image (docs/container.md). Extra sbatch options (partition,
# account, time) go in SBATCH_* variables, e.g. SBATCH_PARTITION=batch.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
usage="usage: $0 [-n SHARDS] [-c CPUS_PER_TASK] OUT SCENARIO [run options…]"
shards=4
cpus=1
while getopts "n:c:" opt; do
  case $opt in
    n) shards=$OPTARG ;;
    c) cpus=$OPTARG ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
out=$(realpath -m "$1")
shift
mkdir -p "$out/logs"
export TESTBED="${TESTBED:-$(command -v testbed || echo testbed)}"
# The submission, one shell-quoted word per line: resubmit.sh reads it back.
{
  printf 'shards=%q\ncpus=%q\ntestbed=%q\n' "$shards" "$cpus" "$TESTBED"
  printf 'args=('
  printf ' %q' "$@"
  printf ' )\n'
} >"$out/submission"
exec "$here/resubmit.sh" --all "$out"
