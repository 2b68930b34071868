#!/usr/bin/env bash
# The picture of docs/architecture.md, generated from the build: CMake's
# graph of the testbed's targets (cmake --graphviz), each target drawn with
# its folder and its side of the truth wall. Writes docs/architecture.dot,
# and docs/architecture.svg when Graphviz's `dot` is installed.
#   scripts/architecture_graph.sh [BUILD_DIR]          regenerate
#   scripts/architecture_graph.sh --check [BUILD_DIR]  fail if docs/architecture.dot is stale
set -euo pipefail
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
build=$(realpath "${1:-$(dirname "$0")/../build}")
cd "$(dirname "$0")/.."
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
(cd "$scratch" && cmake --graphviz=targets.dot "$build" > /dev/null)

# target -> "folder|style": the estimators behind the wall, the simulated
# world (the truth), the plain data and adapter both sides use, the runner.
describe() {
  case $1 in
    testbed_calib) echo 'calib/|wall' ;;
    testbed_planning) echo 'planning/|wall' ;;
    testbed_control) echo 'control/|wall' ;;
    testbed_models) echo 'models/ (kinematics, dynamics)|shared' ;;
    testbed_robot_description) echo 'models/description/|shared' ;;
    testbed_mujoco) echo 'mujoco_adapter/|shared' ;;
    testbed_sim) echo 'sim/ (the truth)|truth' ;;
    testbed_render) echo 'sim/render/|truth' ;;
    testbed_runner) echo 'runner/|runner' ;;
    testbed) echo 'testbed (CLI)|runner' ;;
    *) echo "?|?" ;;
  esac
}
declare -A label
while read -r id name; do label[$id]=$name; done < <(
  sed -n 's/^ *"\(node[0-9]*\)" \[ label = "\([^"]*\)".*/\1 \2/p' "$scratch/targets.dot")
{
  echo 'digraph testbed {'
  echo '  rankdir = BT;'
  echo '  node [shape = box, style = "rounded,filled", fontname = "Helvetica", fontsize = 11];'
  echo '  edge [color = "#555555"];'
  # Only the project's libraries and the CLI: no tests, benchmarks, probes
  # or third-party targets.
  for name in $(printf '%s\n' "${label[@]}" | sort); do
    IFS='|' read -r folder side < <(describe "$name")
    [ "$side" = "?" ] && continue
    case $side in
      wall) fill='#d6e8fa' ;;
      truth) fill='#f9d9d5' ;;
      shared) fill='#e8e8e8' ;;
      *) fill='#fff2c6' ;;
    esac
    echo "  \"$name\" [label = \"$name\\n$folder\", fillcolor = \"$fill\"];"
  done
  echo '  subgraph cluster_wall {'
  echo '    label = "behind the truth wall: see readings and nominal models only";'
  echo '    style = dashed; color = "#3b6ea5"; fontname = "Helvetica"; fontsize = 11;'
  echo '    "testbed_calib"; "testbed_planning"; "testbed_control";'
  echo '  }'
  sed -n 's/^ *"\(node[0-9]*\)" -> "\(node[0-9]*\)".*/\1 \2/p' "$scratch/targets.dot" |
    while read -r from to; do
      [[ $(describe "${label[$from]}") == *'|?' || $(describe "${label[$to]}") == *'|?' ]] && continue
      echo "  \"${label[$from]}\" -> \"${label[$to]}\";"
    done | sort
  echo '}'
} > "$scratch/architecture.dot"

if [ "$check" -eq 1 ]; then
  if ! diff -u docs/architecture.dot "$scratch/architecture.dot"; then
    echo "docs/architecture.dot is stale: run scripts/architecture_graph.sh"
    exit 1
  fi
  exit 0
fi
cp "$scratch/architecture.dot" docs/architecture.dot
if command -v dot > /dev/null; then
  dot -Tsvg docs/architecture.dot -o docs/architecture.svg
  echo "wrote docs/architecture.dot, docs/architecture.svg"
else
  echo "wrote docs/architecture.dot (install graphviz to draw docs/architecture.svg)"
fi
