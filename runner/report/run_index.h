#pragma once
// DIR/index.html of a run of several scenario files: one line per scenario
// with its verdict, the expectations it missed (value against bound), its
// headline metrics (metric_meanings.h) and a link to its own page
// (DIR/<scenario>/index.html).

#include <string>
#include <vector>

#include "runner/report/metric_meanings.h"
#include "runner/report/report.h"

namespace testbed::runner {

struct IndexEntry {
  std::string scenario;
  std::string description;
  std::string folder;   ///< relative to the index
  std::string verdict;  ///< "PASSED", "FAILED" or "did not complete: <why>"
  int expectations = 0;
  int missed = 0;
  /// "metric = value (bound)" of each missed expectation (a sweep's prefixed
  /// "point P: ").
  std::vector<std::string> missed_expectations;
  /// "step.metric = value unit" of the headline metrics produced (under
  /// Monte Carlo, the mean).
  std::vector<std::string> headlines;
};

/// The entry of a completed run of a scenario with `steps` whose page is in
/// `folder`.
IndexEntry IndexEntryOf(const Report& report, const std::string& folder,
                        const std::vector<PageStep>& steps);

/// The index page's HTML (the same entries give the same bytes).
std::string RunIndexHtml(const std::vector<IndexEntry>& entries);

/// Writes DIR/index.html atomically.
void WriteRunIndex(const std::string& dir, const std::vector<IndexEntry>& entries);

}  // namespace testbed::runner
