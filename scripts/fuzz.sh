#!/usr/bin/env bash
# Fuzzes the scenario loader and validator (tests/fuzz/scenario_fuzz_target.cc)
# with libFuzzer: `scripts/fuzz.sh [SECONDS]` (default 60) for a time-boxed
# run with a random seed, or `scripts/fuzz.sh --runs N` for N executions from
# seed 1 from the seeds alone: the same sequence of inputs on every machine,
# what CI runs, so that a CI verdict depends neither on speed nor on luck.
# Builds the target in the "asan" tree (Clang, ASan + UBSan), seeds the corpus
# from the bundled scenarios and the regression files, and uses a dictionary
# of every word the bundled scenarios and robot files use (keys, step types,
# robot names, metric names) plus YAML's own syntax, generated here so it
# cannot drift from the files. A finding fails the script and is saved under
# build-asan/fuzz/findings/; fix it, then keep the input as a regression file
# in tests/fuzz/regressions/ (the ctest "fuzz_regressions" replays them).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--runs" ]; then
  budget=(-runs="${2:?--runs needs a count}" -seed=1)
  what="${2} executions from seed 1"
else
  budget=(-max_total_time="${1:-60}")
  what="${1:-60} s"
fi

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

cmake --preset asan >/dev/null
cmake --build --preset asan --target scenario_fuzzer

work=build-asan/fuzz
# A counted run starts from the seeds alone, as on a fresh CI machine; a
# timed run keeps what earlier runs found.
if [ "${budget[0]}" != "${budget[0]#-runs=}" ]; then rm -rf "$work/corpus"; fi
mkdir -p "$work/corpus" "$work/findings"
cp scenarios/*.yaml scenarios/base/*.yaml tests/fuzz/regressions/*.yaml "$work/corpus/" 2>/dev/null || true

dict=$work/scenario.dict
{
  grep -ohE '[A-Za-z_][A-Za-z0-9_]*' scenarios/*.yaml scenarios/base/*.yaml models/robots/*.yaml |
    sort -u | sed 's/.*/"&"/'
  for token in ': ' '- ' '{' '}' '[' ']' ', ' '&a ' '*a' '<<: ' '!!str ' '!!binary ' '~' 'null' \
               '.nan' '.inf' '-.inf' '1e308' '-1' '0' '0x10' '"' "'" '#' '|' '>' '---' '...' '%YAML 1.2'; do
    printf '"%s"\n' "$(printf '%s' "$token" | sed 's/\\/\\\\/g; s/"/\\"/g')"
  done
} >"$dict"

# -timeout: one input may take at most 10 s (a hang is a finding);
# -rss_limit_mb: an input that makes the loader allocate 2 GB is a finding.
set +e
build-asan/tests/fuzz/scenario_fuzzer "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
  -dict="$dict" -artifact_prefix="$work/findings/" -print_final_stats=1 "$work/corpus" \
  >"$work/last_run.log" 2>&1
status=$?
set -e
grep -E "^(#[0-9]+ +DONE|stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|SUMMARY|scenario fuzzer:)" \
  "$work/last_run.log" || true
if [ "$status" -ne 0 ]; then
  tail -n 40 "$work/last_run.log" >&2
  echo "fuzz: finding (exit $status), see $work/last_run.log and $work/findings/" >&2
  exit 1
fi
echo "fuzz: $what without a finding"
