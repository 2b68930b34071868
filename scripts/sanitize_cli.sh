#!/usr/bin/env bash
# Every subcommand of the CLI under the sanitizers (scripts/sanitize.sh runs
# it on build-asan/testbed, leak detection on): `run` single, Monte Carlo
# with -j 2, a sweep, --shard + merge, --junit, --video (with ffmpeg), from a
# readings file; `compare` on a single run, a Monte Carlo, a sweep and a
# multi-file run; `dump`, `validate` and `describe` on every bundled
# scenario and type. A sanitizer report aborts its process with a non-zero
# exit, and so fails this script; so does an unexpected exit status.
#   scripts/sanitize_cli.sh TESTBED OUT_DIR
set -euo pipefail
testbed=$1
out=$2
cd "$(dirname "$0")/.."
rm -rf "$out"
mkdir -p "$out"
step() {  # expected-exit, label, command...
  local expected=$1 label=$2
  shift 2
  local status=0
  "$@" >"$out/$label.log" 2>&1 || status=$?
  if [ "$status" -ne "$expected" ]; then
    tail -30 "$out/$label.log"
    echo "sanitize_cli: $label exited $status (expected $expected): $*" >&2
    exit 1
  fi
  echo "sanitize_cli: $label ok"
}
smoke=scenarios/smoke_panda.yaml
readings=scenarios/panda_calibration_from_readings.yaml
step 0 run_single "$testbed" run --no-render "$smoke" --out "$out/single" --junit "$out/single.xml"
step 0 run_again "$testbed" run --no-render "$smoke" --out "$out/single_again" --quiet
step 0 run_monte_carlo "$testbed" run --no-render "$smoke" --trials 4 -j 2 --out "$out/mc" --quiet
step 0 run_sweep "$testbed" run --no-render "$readings" \
  --sweep steps.calibration.cross_validation_folds=[4,5] --out "$out/sweep" --quiet
for i in 0 1; do
  step 0 "run_shard_$i" "$testbed" run --no-render "$smoke" --trials 4 --shard "$i/2" \
    --out "$out/shard_$i" --quiet
done
step 0 merge "$testbed" merge "$out/shard_0" "$out/shard_1" --out "$out/merged" \
  --junit "$out/merged.xml"
step 0 run_multi "$testbed" run --no-render "$smoke" scenarios/smoke_ur5e.yaml \
  scenarios/kr5_circle_point_from_readings.yaml --out "$out/multi" --quiet
if command -v ffmpeg >/dev/null; then
  step 0 run_video "$testbed" run scenarios/smoke_ur5e.yaml --video --out "$out/video" --quiet
fi
step 0 compare_single "$testbed" compare "$out/single" "$out/single_again"
step 0 compare_monte_carlo "$testbed" compare "$out/mc" "$out/merged" --junit "$out/compare.xml"
step 0 compare_sweep "$testbed" compare "$out/sweep" "$out/sweep"
step 0 compare_multi "$testbed" compare "$out/multi" "$out/multi" --only-expected
for f in scenarios/*.yaml; do
  step 0 "validate_$(basename "$f" .yaml)" "$testbed" validate "$f"
  step 0 "dump_$(basename "$f" .yaml)" "$testbed" dump "$f"
done
step 0 describe "$testbed" describe
while read -r type; do
  step 0 "describe_$type" "$testbed" describe "$type"
done < <("$testbed" describe | sed -n 's/^  \([a-z_]*\)  .*/\1/p' | sort -u)
step 0 describe_cameras "$testbed" describe cameras scene
step 2 bad_input "$testbed" run "$out/no_such.yaml"
echo "sanitize_cli: every subcommand clean"
