#pragma once
// DIR/index.html of a run of several scenario files: one line per scenario
// with its verdict and a link to its own page (DIR/<scenario>/index.html).

#include <string>
#include <vector>

#include "runner/report/report.h"

namespace testbed::runner {

struct IndexEntry {
  std::string scenario;
  std::string description;
  std::string folder;   ///< relative to the index
  std::string verdict;  ///< "PASSED", "FAILED" or "did not complete: <why>"
  int expectations = 0;
  int missed = 0;
};

/// The entry of a completed run whose page is in `folder`.
IndexEntry IndexEntryOf(const Report& report, const std::string& folder);

/// The index page's HTML (the same entries give the same bytes).
std::string RunIndexHtml(const std::vector<IndexEntry>& entries);

/// Writes DIR/index.html atomically.
void WriteRunIndex(const std::string& dir, const std::vector<IndexEntry>& entries);

}  // namespace testbed::runner
