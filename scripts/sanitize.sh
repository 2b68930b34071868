#!/usr/bin/env bash
# Sanitizer run (CI, after scripts/test.sh): configures and builds the CMake
# preset "asan" (Clang, ASan + UBSan, recovery off, build-asan/), runs the
# unit tests and the fuzz regressions (everything but the labels "scenario"
# and "slurm"), a short scenario subset headless and every subcommand
# (scripts/sanitize_cli.sh). Needs
# `scripts/install_deps.sh sanitize` (Clang and its runtimes). Any ASan, UBSan or LeakSanitizer report aborts its process
# with a non-zero exit, so the script fails. Leaks of third-party libraries
# only are suppressed in tests/sanitizers/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

cmake --preset asan >/dev/null
cmake --build --preset asan

# Unit tests (the CLI tests in tests/runner run build-asan/testbed).
ctest --preset asan "$@"

# A short scenario subset: every robot once, plus a calibration (Ceres, Eigen's
# SVD under ceres::Covariance).
scenarios=(smoke_panda smoke_kr5 smoke_yumi panda_calibration)
out=$root/build-asan/sanitize_runs
for s in "${scenarios[@]}"; do
  echo "sanitize: scenario $s"
  build-asan/testbed run --no-render --out "$out/$s" "scenarios/$s.yaml" >"$out.$s.log" 2>&1 || {
    cat "$out.$s.log"
    echo "sanitize: scenario $s failed" >&2
    exit 1
  }
done
# Every subcommand (run in its forms, merge, compare, dump, validate,
# describe) on the sanitized binary.
scripts/sanitize_cli.sh build-asan/testbed "$root/build-asan/sanitize_cli"
echo "sanitize: clean (unit tests, ${#scenarios[@]} scenarios and every subcommand)"
