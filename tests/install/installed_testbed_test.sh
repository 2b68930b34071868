#!/usr/bin/env bash
# The relocatable install: `cmake --install BUILD --prefix P` into a
# temporary folder, then the installed binary reads its own data
# (P/share/testbed/models, `--version` says so), validates and runs a
# bundled scenario from P/share/testbed/scenarios, and TESTBED_MODELS_DIR or
# --models-dir overrides the folder (one that does not exist is an error).
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
tb=$prefix/bin/testbed
version=$("$tb" --version)
echo "$version"
grep -qF "data: $prefix/share/testbed/models (installed)" <<<"$version"
[ -f "$prefix/share/testbed/models/robots/panda.yaml" ]
[ ! -e "$prefix/share/testbed/models/kinematics" ]  # sources stay out
cd "$prefix"
"$tb" validate share/testbed/scenarios/smoke_ur5e.yaml >/dev/null
"$tb" run share/testbed/scenarios/smoke_ur5e.yaml --no-render --out "$prefix/out" >/dev/null
grep -q '"passed": true' "$prefix/out/report.json"
other=$prefix/other_models
cp -r "$prefix/share/testbed/models" "$other"
TESTBED_MODELS_DIR=$other "$tb" --version | grep -qF "data: $other (environment)"
"$tb" --models-dir "$other" --version | grep -qF "data: $other (option)"
# A models folder that does not exist is refused, never silently replaced.
status=0
message=$(TESTBED_MODELS_DIR=$prefix/nowhere "$tb" --version 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -qF "TESTBED_MODELS_DIR=$prefix/nowhere: not a folder" <<<"$message"
status=0
message=$("$tb" --models-dir "$prefix/nowhere" validate share/testbed/scenarios/smoke_ur5e.yaml 2>&1) || status=$?
[ "$status" -ne 0 ] && grep -qF "nowhere" <<<"$message"
echo "installed testbed: ok"
