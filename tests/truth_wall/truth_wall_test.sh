#!/usr/bin/env bash
# The truth wall is a build fact (cmake/TestbedTruthWall.cmake): each probe in
# this folder is compiled as a file of calib/, planning/ or control/ with
# that library's include view. A probe that includes the simulated world or
# the truth, however it is spelled, must fail to compile because the file is
# not there; the allowed probe must compile (so the others fail for the wall
# alone); and a walled library that links the world must fail to configure.
# `truth_wall_test.sh BUILD_DIR`
set -uo pipefail
build=$1
here="$(cd "$(dirname "$0")" && pwd)"
fail=0
for probe in calib_angle_brackets calib_parent_segment planning_through_own_folder \
             control_sensor control_spaces; do
  if output=$(cmake --build "$build" --target "truth_wall_probe_$probe" 2>&1); then
    echo "truth wall: $probe.cc compiled, but includes what its folder may not see"
    fail=1
  elif ! grep -qE 'No such file or directory|file not found' <<<"$output"; then
    echo "truth wall: $probe.cc failed for another reason than a missing header:"
    echo "$output" | tail -20
    fail=1
  fi
done
if ! output=$(cmake --build "$build" --target truth_wall_probe_control_allowed 2>&1); then
  echo "truth wall: control_allowed.cc did not compile:"
  echo "$output" | tail -20
  fail=1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
common=(-S "$here/link_probe" -DTESTBED_CMAKE_DIR="$here/../../cmake")
if output=$(cmake "${common[@]}" -B "$scratch/linked" -DLINK_WORLD=ON 2>&1); then
  echo "truth wall: a walled calib that links the simulated world configured"
  fail=1
elif ! grep -q 'truth wall: testbed_calib links testbed_sim' <<<"$output"; then
  echo "truth wall: the linked probe failed without naming the link:"
  echo "$output" | tail -20
  fail=1
fi
if ! output=$(cmake "${common[@]}" -B "$scratch/unlinked" -DLINK_WORLD=OFF 2>&1); then
  echo "truth wall: the unlinked probe did not configure:"
  echo "$output" | tail -20
  fail=1
fi
[ "$fail" -eq 0 ] && echo "truth wall: 5 forbidden includes refused, 1 allowed, 1 forbidden link refused"
exit "$fail"
