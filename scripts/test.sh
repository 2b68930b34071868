#!/usr/bin/env bash
# Command 2 of the README (and CI): install, build, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
ctest --preset default "$@"
