#!/usr/bin/env bash
# Seed robustness of the bundled expectations: runs each scenario (default:
# every file in scenarios/) as a study over seeds 1–20 (--sweep seed=1,…,20;
# a Monte Carlo scenario runs its trials at every seed) and prints, per
# scenario, how many seeds pass and the worst value of each missed bound.
# Slow (20 runs of each scenario): run it by hand, not in ctest.
#
#   bench/seed_robustness.sh [-j N] [SCENARIO…]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=()
if [ "${1:-}" = "-j" ]; then jobs=(-j "$2"); shift 2; fi
files=("$@")
[ ${#files[@]} -gt 0 ] || files=(scenarios/*.yaml)
seeds=$(seq -s, 1 20)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for f in "${files[@]}"; do
  name=$(basename "$f" .yaml)
  status=0
  build/testbed run --no-render "${jobs[@]}" --sweep "seed=$seeds" --out "$out/$name" "$f" \
    >"$out/$name.log" 2>&1 || status=$?
  if [ "$status" -gt 1 ]; then
    echo "$name: did not run ($(tail -n 1 "$out/$name.log"))"
    continue
  fi
  # A seed passes when no point of it failed (the file may sweep more keys).
  failed=$(grep -oE '^point [0-9]+ \(.*seed=[0-9]+\): FAILED' "$out/$name.log" |
    grep -oE 'seed=[0-9]+' | sort -u | wc -l) || true
  echo "$name: $((20 - failed))/20 seeds pass ($(grep -o '[0-9.]* s wall, [0-9.]* s CPU' "$out/$name.log" || echo '1 run'))"
  grep -E '^point [0-9]+ \(.*seed=[0-9]+\): FAILED|MISSED' "$out/$name.log" | sed 's/^/    /' || true
done
