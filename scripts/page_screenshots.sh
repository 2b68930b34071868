#!/usr/bin/env bash
# Screenshots of the report page as a reader first sees it, in headless
# Chromium: a calibration (panda_calibration), a pipeline (panda_pipeline),
# a YuMi run with a trip (yumi_sensor_loss) and a two-key Monte Carlo study
# (panda_calibration_study: 20, 50, 100 poses x 2 designs x 10 trials). Each
# page must report "ok" (every plot drew its data and its events); the
# screenshots (1100 x 2000 px: the page's top, where the summary is, and for
# the runs <page>_plots.png from the plots on, with their events) go to
# docs/screenshots/ or OUT_DIR. About 1 min.
#
# usage: scripts/page_screenshots.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-docs/screenshots}")
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "page_screenshots: chromium is not installed (scripts/install_deps.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

build/testbed run scenarios/panda_calibration.yaml --out "$work/calibration" >/dev/null
build/testbed run scenarios/panda_pipeline.yaml --out "$work/pipeline" >/dev/null
build/testbed run scenarios/yumi_sensor_loss.yaml --out "$work/yumi" >/dev/null
build/testbed run --no-render scenarios/panda_calibration_study.yaml --trials 10 \
  --sweep steps.calibration.poses=20,50,100 --sweep steps.calibration.design=d_optimal,random \
  --out "$work/study" >/dev/null || [ -f "$work/study/index.html" ]  # a missed expectation still makes a page

shot() {  # page, page file, screenshot file
  timeout 90 "$browser" --headless=new --no-sandbox --disable-gpu --hide-scrollbars \
    --user-data-dir="$work/profile" --virtual-time-budget=8000 --window-size=1100,2000 \
    --screenshot="$3" --dump-dom "file://$work/$1/$2" >"$work/$1.dom.html" 2>/dev/null
  status=$(perl -0ne 'print $1 if /<pre id="status"[^>]*>(.*?)<\/pre>/s' "$work/$1.dom.html")
  echo "$1/$2: $status -> $3"
  [[ "$status" == ok:* ]] || { echo "page_screenshots: $1's page reports: $status" >&2; exit 1; }
}
for page in calibration pipeline yumi study; do
  shot "$page" index.html "$out/$page.png"
done
# The plots of the runs, with their events (the study's are at its top): the
# page with what comes before its "Series" heading hidden.
for page in calibration pipeline yumi; do
  sed 's|</head>|<style>body > :not(#series):not(#series ~ *) { display: none }</style></head>|' \
    "$work/$page/index.html" >"$work/$page/plots.html"
  shot "$page" plots.html "$out/${page}_plots.png"
done
