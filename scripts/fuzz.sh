#!/usr/bin/env bash
# Fuzzes the input formats with libFuzzer, one target after the other:
#   scenario  the scenario loader and validator (tests/fuzz/scenario_fuzz_target.cc)
#   readings  the readings parsers: tracker, circle point, compliance, ToF
#             (tests/fuzz/readings_fuzz_target.cc)
# `scripts/fuzz.sh [SECONDS]` (default 60 per target) for a time-boxed run
# with a random seed, or `scripts/fuzz.sh --runs N` for N executions per
# target from seed 1 from the seeds alone: the same sequence of inputs on
# every machine, what CI runs, so that a CI verdict depends neither on speed
# nor on luck. Builds the targets in the "asan" tree (Clang, ASan + UBSan),
# seeds each corpus from the bundled files and the regression files, and
# uses a dictionary of every word the bundled files use plus the format's
# own syntax, generated here so it cannot drift from the files. A finding
# fails the script and is saved under build-asan/fuzz/<target>/findings/;
# fix it, then keep the input as a regression file in tests/fuzz/regressions/
# (readings: regressions/readings/); the ctests "fuzz_regressions" and
# "readings_fuzz_regressions" replay them.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--runs" ]; then
  budget=(-runs="${2:?--runs needs a count}" -seed=1)
  what="${2} executions per target from seed 1"
else
  budget=(-max_total_time="${1:-60}")
  what="${1:-60} s per target"
fi

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

cmake --preset asan >/dev/null
cmake --build --preset asan --target scenario_fuzzer readings_fuzzer

# The syntax tokens each format's dictionary adds to its words.
yaml_tokens=(': ' '- ' '{' '}' '[' ']' ', ' '&a ' '*a' '<<: ' '!!str ' '!!binary ' '~' 'null'
             '.nan' '.inf' '-.inf' '1e308' '-1' '0' '0x10' '"' "'" '#' '|' '>' '---' '...' '%YAML 1.2')
csv_tokens=(',' '\n' '\r\n' '#' 'nan' 'inf' '-inf' '1e308' '-1' '0' '0x10' '1e-320' ' ' '"')

fuzz_target() {  # name, seed files..., --, word files...
  local name=$1
  shift
  local seeds=() words=()
  while [ "$1" != "--" ]; do seeds+=("$1"); shift; done
  shift
  words=("$@")
  local work=build-asan/fuzz/$name
  # A counted run starts from the seeds alone, as on a fresh CI machine; a
  # timed run keeps what earlier runs found.
  if [ "${budget[0]}" != "${budget[0]#-runs=}" ]; then rm -rf "$work/corpus"; fi
  mkdir -p "$work/corpus" "$work/findings"
  cp "${seeds[@]}" "$work/corpus/" 2>/dev/null || true
  local dict=$work/$name.dict tokens
  if [ "$name" = scenario ]; then tokens=("${yaml_tokens[@]}"); else tokens=("${csv_tokens[@]}"); fi
  {
    grep -ohE '[A-Za-z_][A-Za-z0-9_]*' "${words[@]}" | sort -u | sed 's/.*/"&"/'
    for token in "${tokens[@]}"; do
      printf '"%s"\n' "$(printf '%s' "$token" | sed 's/\\/\\\\/g; s/"/\\"/g')"
    done
  } >"$dict"
  # -timeout: one input may take at most 10 s (a hang is a finding);
  # -rss_limit_mb: an input that makes the parser allocate 2 GB is a finding.
  set +e
  "build-asan/tests/fuzz/${name}_fuzzer" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
    -dict="$dict" -artifact_prefix="$work/findings/" -print_final_stats=1 "$work/corpus" \
    >"$work/last_run.log" 2>&1
  local status=$?
  set -e
  echo "fuzz $name:"
  grep -E "^(#[0-9]+ +DONE|stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|SUMMARY|[a-z]+ fuzzer:)" \
    "$work/last_run.log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$work/last_run.log" >&2
    echo "fuzz: $name finding (exit $status), see $work/last_run.log and $work/findings/" >&2
    exit 1
  fi
}

fuzz_target scenario scenarios/*.yaml scenarios/base/*.yaml tests/fuzz/regressions/*.yaml -- \
  scenarios/*.yaml scenarios/base/*.yaml models/robots/*.yaml
fuzz_target readings scenarios/data/*.csv tests/fuzz/regressions/readings/*.csv -- \
  scenarios/data/*.csv tests/fuzz/regressions/readings/*.csv
echo "fuzz: $what without a finding"
