#!/usr/bin/env bash
# Fuzzes the input formats with libFuzzer, one target after the other:
#   scenario     the scenario loader and validator (scenario_fuzz_target.cc)
#   readings     the readings parsers: tracker, circle point, compliance, ToF
#   description  robot description files (description_fuzz_target.cc)
#   urdf         the URDF chain reader (urdf_fuzz_target.cc)
#   report       report.json as `compare` reads it (report_fuzz_target.cc)
#   partial      partial.json as `merge` reads it (partial_fuzz_target.cc)
#   overrides    --set / --sweep values on a bundled scenario
#                (overrides_fuzz_target.cc)
# (all under tests/fuzz/). Usage:
#   scripts/fuzz.sh [SECONDS] [TARGET...]    a timed run per target (default
#       60 s), random seed, the corpus kept between runs;
#   scripts/fuzz.sh --runs N [TARGET...]     N executions per target from
#       seed 1 and the seeds alone: the same inputs on every machine, what CI
#       runs, so that a CI verdict depends neither on speed nor on luck;
#   scripts/fuzz.sh --campaign [TARGET...]   1,000,000 executions per target
#       from seed 1, then the corpus minimised (libFuzzer -merge=1) into
#       build-asan/fuzz/<target>/corpus.min; the figures of each target
#       (executions, time, rate, findings, corpus sizes) are appended to
#       build-asan/fuzz/campaign.txt.
# Builds the targets in the "asan" tree (Clang, ASan + UBSan), seeds each
# corpus from the bundled files and the regression files, and uses a
# dictionary of every word the bundled files use plus the format's own
# syntax, generated here so it cannot drift from the files. A finding fails
# the script and is saved under build-asan/fuzz/<target>/findings/; fix it,
# then keep the input as a regression file in tests/fuzz/regressions/<target>/
# (the scenario target's are tests/fuzz/regressions/*.yaml); the ctests
# "<target>_fuzz_regressions" replay them with the seeds.
set -euo pipefail
shopt -s nullglob  # a target without regression files yet
cd "$(dirname "$0")/.."
all_targets=(scenario readings description urdf report partial overrides)
campaign=0
case "${1:-}" in
  --runs)
    budget=(-runs="${2:?--runs needs a count}" -seed=1)
    what="${2} executions per target from seed 1"
    shift 2
    ;;
  --campaign)
    campaign=1
    budget=(-runs=1000000 -seed=1)
    what="a campaign of 1,000,000 executions per target from seed 1"
    shift
    ;;
  '' | [0-9]*)
    budget=(-max_total_time="${1:-60}")
    what="${1:-60} s per target"
    [ $# -gt 0 ] && shift
    ;;
  *) budget=(-max_total_time=60) what="60 s per target" ;;
esac
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in
    *" $t "*) ;;
    *) echo "fuzz.sh: unknown target '$t' (expected one of: ${all_targets[*]})" >&2; exit 2 ;;
  esac
done

# A campaign records two frames of each allocation's stack, not 30: recording
# them is 30 % of an execution over the scenario loader (ASan's stack depot),
# and a finding is replayed with full stacks by its regression ctest.
context=""
[ "$campaign" = 1 ] && context=":malloc_context_size=2"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${context}${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

# One configure and build of the tree at a time: campaigns of different
# targets may run side by side (one per core).
mkdir -p build-asan
(
  flock 9
  cmake --preset asan >/dev/null
  cmake --build --preset asan --target "${targets[@]/%/_fuzzer}"
) 9>build-asan/.fuzz_build.lock

# The syntax tokens each format's dictionary adds to its words.
yaml_tokens=(': ' '- ' '{' '}' '[' ']' ', ' '&a ' '*a' '<<: ' '!!str ' '!!binary ' '~' 'null'
             '.nan' '.inf' '-.inf' '1e308' '-1' '0' '0x10' '"' "'" '#' '|' '>' '---' '...' '%YAML 1.2')
csv_tokens=(',' '\n' '\r\n' '#' 'nan' 'inf' '-inf' '1e308' '-1' '0' '0x10' '1e-320' ' ' '"')
xml_tokens=('<' '>' '/>' '</' '="' '" ' '<?xml version="1.0"?>' '<!--' '-->' '&amp;' '&#0;'
            '<robot name="r">' '<link name="' '<joint name="' '" type="revolute">'
            '" type="continuous">' '" type="fixed">' '" type="prismatic">' '<parent link="'
            '<child link="' '<origin xyz="' '" rpy="' '<axis xyz="' '<limit lower="' '" upper="'
            '" velocity="' '" effort="' '<inertial>' '<mass value="' '<mimic joint="'
            'nan' 'inf' '-inf' '1e308' '-1' '0' '0 0 0' '0 0 1' '1e-320')
json_tokens=('{' '}' '[' ']' ': ' ', ' '"' '""' 'null' 'true' 'false' '1e308' '-1e308' '-1' '0'
             '0.5' '2147483648' '-2147483649' '18446744073709551615' '18446744073709551616'
             '"\u0000"' '[]' '{}')
override_tokens=('set ' 'sweep ' 'file ' 'seed ' 'trials ' '\n' '=' ',' '[' ']' '{' '}' ': '
                 ', ' '.' '[0]' '.0.' '~' 'null' '.nan' '.inf' '1e308' '-1' '0' '"' "'" '#'
                 '18446744073709551615' '100000' '100001')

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
  case $name in
    scenario | description) tokens=("${yaml_tokens[@]}") ;;
    readings) tokens=("${csv_tokens[@]}") ;;
    urdf) tokens=("${xml_tokens[@]}") ;;
    report | partial) tokens=("${json_tokens[@]}") ;;
    overrides) tokens=("${override_tokens[@]}") ;;
  esac
  {
    grep -ohE '[A-Za-z_][A-Za-z0-9_]*' "${words[@]}" | sort -u | sed 's/.*/"&"/'
    for token in "${tokens[@]}"; do
      printf '"%s"\n' "$(printf '%s' "$token" | sed 's/\\/\\\\/g; s/"/\\"/g')"
    done
  } >"$dict"
  # -timeout: one input may take at most 10 s (a hang is a finding);
  # -rss_limit_mb: an input that makes the parser allocate 2 GB is a finding.
  local started=$SECONDS status
  set +e
  "build-asan/tests/fuzz/${name}_fuzzer" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
    -dict="$dict" -artifact_prefix="$work/findings/" -print_final_stats=1 "$work/corpus" \
    >"$work/last_run.log" 2>&1
  status=$?
  set -e
  local seconds=$((SECONDS - started))
  echo "fuzz $name:"
  grep -E "^(#[0-9]+ +DONE|stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|SUMMARY|[a-z]+ fuzzer:)" \
    "$work/last_run.log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$work/last_run.log" >&2
    echo "fuzz: $name finding (exit $status), see $work/last_run.log and $work/findings/" >&2
    exit 1
  fi
  if [ "$campaign" = 1 ]; then
    # Corpus minimisation: the smallest set of inputs with the same coverage.
    rm -rf "$work/corpus.min"
    mkdir -p "$work/corpus.min"
    "build-asan/tests/fuzz/${name}_fuzzer" -merge=1 -timeout=10 -rss_limit_mb=2048 \
      "$work/corpus.min" "$work/corpus" >"$work/merge.log" 2>&1
    stat() { grep -oE "^stat::$1: *[0-9]+" "$work/last_run.log" | grep -oE '[0-9]+$'; }
    printf '%s %s: %s executions in %d s (%s/s), 0 findings, peak %s MB, corpus %d -> %d inputs\n' \
      "$(date -u +%FT%TZ)" "$name" "$(stat number_of_executed_units)" "$seconds" \
      "$(stat average_exec_per_sec)" "$(stat peak_rss_mb)" "$(ls "$work/corpus" | wc -l)" \
      "$(ls "$work/corpus.min" | wc -l)" | tee -a build-asan/fuzz/campaign.txt
  fi
}

here=tests/fuzz
for target in "${targets[@]}"; do
  case $target in
    scenario)
      fuzz_target scenario scenarios/*.yaml scenarios/base/*.yaml $here/regressions/*.yaml -- \
        scenarios/*.yaml scenarios/base/*.yaml models/robots/*.yaml ;;
    readings)
      fuzz_target readings scenarios/data/*.csv $here/regressions/readings/*.csv -- \
        scenarios/data/*.csv $here/regressions/readings/*.csv ;;
    description)
      fuzz_target description models/robots/*.yaml examples/robots/*/*.yaml tests/models/data/*.yaml \
        tests/models/data/urdf/*.yaml $here/regressions/description/*.yaml -- \
        models/robots/*.yaml models/robots/README.md examples/robots/*/*.yaml ;;
    urdf)
      fuzz_target urdf examples/robots/*/*.urdf tests/models/data/urdf/*.urdf $here/regressions/urdf/*.urdf -- \
        examples/robots/*/*.urdf tests/models/data/urdf/*.urdf ;;
    report)
      fuzz_target report $here/seeds/report/*.json $here/regressions/report/*.json -- \
        $here/seeds/report/*.json runner/report/baseline_compare.cc ;;
    partial)
      fuzz_target partial $here/seeds/partial/*.json $here/regressions/partial/*.json -- \
        $here/seeds/partial/*.json runner/run/partial_result.cc ;;
    overrides)
      fuzz_target overrides $here/seeds/overrides/*.txt $here/regressions/overrides/*.txt -- \
        scenarios/*.yaml $here/seeds/overrides/*.txt ;;
  esac
done
echo "fuzz: $what without a finding"
