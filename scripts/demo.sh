#!/usr/bin/env bash
# Command 1 of the README: install, build, run the default scenarios headless
# (every file in scenarios/). Prints a score table per scenario and writes
# renders/<scenario>/ (report.json, timings.json, frames/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
build/testbed run scenarios/*.yaml --out renders "$@"
