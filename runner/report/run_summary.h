#pragma once
// The end of a multi-file run: one line per scenario file (passed, failed,
// or could not run, with the reason), printed and written as
// DIR/summary.json, so that a CI log ends with every verdict in one place.

#include <string>
#include <vector>

#include "runner/report/report.h"

namespace testbed::runner {

struct ScenarioOutcome {
  enum class Status { kPassed, kFailed, kError };
  std::string file;  ///< the scenario file, as given
  std::string name;  ///< the scenario's name (the file's stem if it did not load)
  Status status = Status::kError;
  int expectations = 0;  ///< judged expectations (every point of a sweep)
  int expectations_missed = 0;
  std::vector<std::string> missed;  ///< the metrics that missed their bound
  std::string error;                ///< kError: why the scenario did not run
  std::string out_dir;              ///< where its report is

  static ScenarioOutcome FromReport(const std::string& file, const std::string& out_dir,
                                    const Report& report);
  static ScenarioOutcome FromError(const std::string& file, const std::string& message);
};

/// A table of the outcomes and a last line with the totals.
std::string RunSummaryTable(const std::vector<ScenarioOutcome>& outcomes);

/// The outcomes as JSON (no times: the same results give the same bytes).
std::string RunSummaryJson(const std::vector<ScenarioOutcome>& outcomes);

}  // namespace testbed::runner
