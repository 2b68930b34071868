#!/usr/bin/env bash
# The dependency rule of the testbed (DESIGN.md, README "Conventions"): the
# estimators and controllers in calib/, planning/ and control/ see only
# models/ and MuJoCo's adapters (to load a *nominal* MJCF), never the
# simulated world, its sensors or the injected truth in sim/ and runner/.
# So an estimator cannot ask for the truth: it would not compile. This test
# fails on any #include that breaks the rule.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
status=0
check() {  # folder, allowed-include regex
  local folder=$1 allowed=$2
  while IFS= read -r line; do
    local header
    header=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"${line#*:*:}")
    if ! grep -Eq "$allowed" <<<"$header"; then
      echo "layering: ${line%%:*} includes \"$header\" (allowed here: $allowed)"
      status=1
    fi
  done < <(grep -rn '#include "' "$root/$folder" --include='*.h' --include='*.cc' || true)
}
check calib '^(calib|models)/'
check planning '^(planning|models)/|^sim/mujoco_(handles|pose)\.h$'
check control '^(control|models)/|^sim/mujoco_(handles|pose)\.h$'
check models '^models/'
exit $status
