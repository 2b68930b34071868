#!/usr/bin/env bash
# Command 1 of the README: install, build, run the default scenarios headless.
# Prints a score table per scenario and writes renders/<scenario>/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
build/testbed run scenarios/smoke_panda.yaml scenarios/smoke_kr5.yaml scenarios/smoke_yumi.yaml \
  --out renders "$@"
