#!/usr/bin/env bash
# The report page in a real browser (headless Chromium): the page of a short
# rendered run and of a small two-key Monte Carlo study must draw every
# plot (its bands too) with data, with no
# console message or script error, and keep a screenshot; the YuMi's
# sensor-loss run must mark its events (trip, mode changes) on its time
# plots; the run's page
# must open with its summary, listing every expectation of its report.json
# before the metric tables. Then the check itself is checked: the same page
# without chart.min.js, and with its plot data emptied, must be reported as
# broken.
#
# usage: report_page_test.sh TESTBED SOURCE_DIR WORK_DIR
# Exit 0 passed, 1 failed, 77 skipped (no chromium).
set -euo pipefail
testbed=$1
source_dir=$2
work=$(realpath -m "$3")  # file:// needs an absolute path

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium not installed (scripts/install_deps.sh installs it)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
fixture="$source_dir/tests/runner/data/valid_panda.yaml"

# Loads a page, writes its DOM and console log; screenshot optional.
load() {  # page.html dom.html log.txt [screenshot.png]
  local shot=()
  [ $# -ge 4 ] && shot=(--window-size=1000,2600 "--screenshot=$4")
  timeout 60 "$browser" --headless=new --no-sandbox --disable-gpu --hide-scrollbars \
    --user-data-dir="$work/profile" --enable-logging=stderr --v=0 \
    --virtual-time-budget=5000 "${shot[@]}" --dump-dom "file://$1" >"$2" 2>"$3"
}

status_of() {  # dom.html → the text of <pre id="status">
  perl -0ne 'print $1 if /<pre id="status"[^>]*>(.*?)<\/pre>/s' "$1"
}

failed=0
check_page() {  # name page_dir
  local name=$1 dir=$2
  local canvases
  canvases=$(grep -o '<canvas ' "$dir/index.html" | wc -l)
  load "$dir/index.html" "$work/$name.dom.html" "$work/$name.log" "$work/$name.png"
  local status
  status=$(status_of "$work/$name.dom.html")
  # "ok: N plots", or "ok: N plots, E events marked" where a plot has events.
  if [ "$canvases" -lt 1 ] || [[ "$status" != "ok: $canvases plots" && "$status" != "ok: $canvases plots, "*" events marked" ]]; then
    echo "FAIL $name: $canvases canvases, status: $status"
    failed=1
  elif grep -q ':CONSOLE' "$work/$name.log"; then
    echo "FAIL $name: console output:"
    grep ':CONSOLE' "$work/$name.log"
    failed=1
  else
    echo "ok   $name: $status, screenshot $work/$name.png"
  fi
}

check_broken() {  # name page_dir expected-status-text
  local name=$1 dir=$2 expected=$3
  load "$dir/index.html" "$work/$name.dom.html" "$work/$name.log"
  local status
  status=$(status_of "$work/$name.dom.html")
  if [[ "$status" == *"$expected"* ]]; then
    echo "ok   $name: reported as broken ($expected)"
  else
    echo "FAIL $name: the check did not see the fault; status: $status"
    failed=1
  fi
}

start=$(date +%s%N)
"$testbed" run "$fixture" --out "$work/run" >"$work/run.txt"
"$testbed" run --no-render "$fixture" --sweep steps.track.control_rate_hz=250,500,1000 \
  --sweep steps.track.settle_s=0,0.2 --trials 3 \
  --out "$work/sweep" >"$work/sweep.txt"
"$testbed" run --no-render "$source_dir/scenarios/yumi_sensor_loss.yaml" --out "$work/events" \
  >"$work/events.txt"
ran=$(date +%s%N)

check_page run "$work/run"
check_page sweep "$work/sweep"
check_page events "$work/events"
# The sensor-loss run's trip and mode changes are marked on its time plots
# (the page itself checks that each plot drew every event in its range).
if [[ "$(status_of "$work/events.dom.html")" != *" events marked" ]]; then
  echo "FAIL events: no event marked on the sensor-loss run's plots"
  failed=1
fi

# The summary as the browser laid it out: one row per expectation of
# report.json, in the section that comes before the metric tables.
summary_check() {  # dom.html report.json
  perl -MJSON::PP -0e '
    open(my $d, "<", $ARGV[0]) or die; my $dom = do { local $/; <$d> };
    open(my $r, "<", $ARGV[1]) or die; my $report = decode_json(do { local $/; <$r> });
    my $want = scalar @{$report->{expectations}};
    my ($summary) = $dom =~ /<section class="summary" id="summary">(.*?)<\/section>/s
      or die "no summary section\n";
    index($dom, "<section class=\"summary\"") < index($dom, "<h2>Metrics</h2>")
      or die "the summary is not above the metric tables\n";
    my ($table) = $summary =~ /<table class="expectations">(.*?)<\/table>/s
      or die "no expectations table in the summary\n";
    my $rows = () = $table =~ /<tr><td>/g;
    $rows == $want or die "the summary lists $rows expectations, report.json has $want\n";
    for my $e (@{$report->{expectations}}) {
      my $m = $e->{judged_on} // $e->{metric};
      index($table, "<td>$m</td>") >= 0 or die "expectation $m is not in the summary\n";
    }
    print "$rows expectations\n";
  ' "$1" "$2"
}
if listed=$(summary_check "$work/run.dom.html" "$work/run/report.json" 2>&1); then
  echo "ok   run summary: $listed"
else
  echo "FAIL run summary: $listed"
  failed=1
fi

mkdir -p "$work/no_chart"
cp "$work/run/index.html" "$work/no_chart/"
check_broken no_chart "$work/no_chart" "Chart.js did not load"

mkdir -p "$work/blank"
cp "$work/run/chart.min.js" "$work/blank/"
sed -e 's/"points":\[\[[^]]*\]\(,\[[^]]*\]\)*\]/"points":[]/g' "$work/run/index.html" \
  >"$work/blank/index.html"
check_broken blank "$work/blank" "drew no data"

mkdir -p "$work/no_events"
cp "$work/events/chart.min.js" "$work/no_events/"
sed -e 's/plugins: \[events\],//' "$work/events/index.html" >"$work/no_events/index.html"
check_broken no_events "$work/no_events" "drew 0 of its"

end=$(date +%s%N)
awk -v a="$start" -v b="$ran" -v c="$end" 'BEGIN { printf "runs %.1f s, browser checks %.1f s\n", (b - a) / 1e9, (c - b) / 1e9 }'
exit $failed
