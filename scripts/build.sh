#!/usr/bin/env bash
# Configures (CMake preset "default": Release, Ninja, ccache) and builds into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build --preset default
