#pragma once
// DIR/index.html: the page a person reads instead of report.json. The
// scenario, its summary (page_summary.h: verdict, expectations with margins,
// headline metrics), its metric tables by step with units, a sweep's
// metrics over its points, the report's tables, a plot per series plot and
// a strip of the frames. The tables are plain HTML; the plots are drawn by
// Chart.js (Debian's libjs-chart.js, copied beside the page as
// chart.min.js) from data embedded in the page, so the page works offline
// from file://. After drawing, the page writes what it found into
// <pre id="status">: "ok: N plots" or the errors (script errors,
// console.error, a plot with no data pixels), which the browser test reads.

#include <map>
#include <string>
#include <vector>

#include "runner/report/metric_meanings.h"
#include "runner/report/report.h"
#include "runner/report/series.h"

namespace testbed::runner {

/// What the page shows besides the report.
/// Per sweep point, each metric's value in every trial that completed (in
/// trial order): the points a study plot shows on demand.
using TrialValues = std::vector<std::map<std::string, std::vector<double>>>;

struct PageContent {
  std::vector<PageStep> steps;  ///< the scenario's steps: units, meanings, headlines
  std::vector<const Series*> series;
  std::vector<std::string> frames;  ///< frame files, relative to the page
  bool chart_js = true;             ///< chart.min.js is beside the page
  bool video = false;               ///< video.mp4 is beside the page (run --video)
  TrialValues trials;               ///< a Monte Carlo study's trials, per point
};

/// The page's HTML (no dates or times: the same run gives the same bytes).
std::string ReportPageHtml(const Report& report, const PageContent& content);

/// Where the build found Chart.js (empty if it did not).
std::string ChartJsSource();

/// Writes DIR/index.html (and copies chart.min.js beside it) for `report`
/// of a scenario with `steps`, the enabled `series` and the frames in
/// DIR/frames/; atomically.
void WriteReportPage(const std::string& out_dir, const Report& report,
                     const std::vector<Series>& series, const std::vector<PageStep>& steps,
                     const TrialValues& trials = {});

/// The points a plot keeps of `x`, `y` (NaN: a gap): every row when there
/// are at most 2 × buckets, else per bucket of consecutive rows the ones
/// with the smallest and largest y, in row order (peaks survive).
std::vector<size_t> DecimatedRows(const std::vector<double>& y, size_t buckets);

}  // namespace testbed::runner
