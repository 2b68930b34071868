#!/usr/bin/env bash
# A scenario file of an earlier version must keep running: it validates
# (warnings allowed: a renamed metric, more frames than a step lasts, a key
# that no longer has an effect) and runs to its verdicts. Its old bounds are
# judged on today's behaviour, so a missed one (exit 1) is reported, not a
# failure of this test; what fails it is a file that no longer loads or a run
# that cannot complete (exit 2), or an error message.
#
#   compat_test.sh TESTBED FILE OUT_DIR
set -uo pipefail
testbed=$1 file=$2 out=$3
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$testbed" validate "$file" >"$log" 2>&1 || { echo "FAIL: no longer validates"; cat "$log"; exit 1; }
"$testbed" run --no-render --quiet --out "$out" "$file" >"$log" 2>&1
status=$?
cat "$log"
if [ "$status" -eq 2 ] || grep -q "^error:" "$log"; then
  echo "FAIL: $file no longer runs (exit $status)"
  exit 1
fi
echo "compat: $file ran (exit $status: $([ "$status" -eq 0 ] && echo "every old bound met" || echo "an old bound missed, see above"))"
