#!/usr/bin/env bash
# check_layering.sh must catch every spelling of a forbidden #include in
# tests/data/layering_bypasses/ (angle brackets, ../, spaces after the #, a
# macro, a .hpp file, a path relative to the includer, an absolute path) and pass the allowed
# ones: a layering check that a spelling slips past is no wall.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
output=$("$here/check_layering.sh" "$here/data/layering_bypasses")
status=$?
fail=0
if [ "$status" -eq 0 ]; then
  echo "check_layering.sh passed a tree of bypasses"
  fail=1
fi
for expected in \
    'control/angle_brackets.h:2: includes "sim/world.h"' \
    'control/traversal.cc:2: includes "sim/world.h"' \
    'control/spaces.h:2: includes "runner/run/run_context.h"' \
    'calib/macro.cc:3: an #include of no file name' \
    'planning/hidden.hpp:2: includes "sim/laser_tracker.h"' \
    'models/relative.h:2: includes "sim/world.h"' \
    'calib/absolute.cc:2: an absolute #include cannot be checked'; do
  if ! grep -qF "layering: $expected" <<<"$output"; then
    echo "not reported: $expected"
    fail=1
  fi
done
if grep -q 'control/allowed.h' <<<"$output"; then
  echo "an allowed include was reported:"
  grep 'control/allowed.h' <<<"$output"
  fail=1
fi
lines=$(grep -c '^layering: ' <<<"$output")
if [ "$lines" -ne 7 ]; then
  echo "expected 7 reports, got $lines:"
  echo "$output"
  fail=1
fi
exit $fail
