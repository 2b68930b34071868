#pragma once
// `testbed compare BASELINE_DIR RUN_DIR`: every metric of a stored run
// against a new one, so that CI catches a drift no `expect:` bound covers.
//
// A metric is unchanged when |new − old| ≤ atol + rtol·|old|. Beyond that, the
// direction comes from the baseline's own expectations on the metric: with
// only a `max` lower is better, with only a `min` higher is better, and a
// change the wrong way is a regression while one the right way is an
// improvement (reported, not failed). A metric with no expectation, or with
// both bounds, has no better side: any change is a regression. A metric the
// baseline has and the new run lacks is a regression too; new metrics are
// listed only.

#include <optional>
#include <string>
#include <vector>

#include "runner/report/junit.h"

namespace testbed::runner {

struct CompareOptions {
  double rtol = 1e-9;  ///< relative tolerance (default: reproduction to ~9 digits)
  double atol = 0.0;   ///< absolute tolerance, in the metric's unit
  /// --only-expected: only the metrics the baseline's expectations judge.
  bool only_expected = false;
};

struct MetricChange {
  enum class Kind { kRegressed, kImproved, kMissing, kNew };
  Kind kind = Kind::kRegressed;
  std::string scenario;
  std::string metric;  ///< under a sweep, prefixed "point P: "
  std::optional<double> baseline;
  std::optional<double> current;
};

struct Comparison {
  int scenarios = 0;
  int metrics = 0;  ///< baseline metrics compared
  std::vector<MetricChange> changes;
  std::vector<JUnitSuite> junit;  ///< a case per baseline metric
  bool regressed = false;
  /// Where the runs' provenance.json differ ("key: a -> b" lines; "" if the
  /// same or not both there): why two machines' numbers may differ.
  std::string provenance_differences;

  /// The changed metrics as a table and a one-line verdict.
  std::string ToText() const;
};

/// Compares BASELINE_DIR against RUN_DIR: either both hold a report.json
/// (one scenario), or each subfolder of BASELINE_DIR with a report.json is
/// compared with RUN_DIR's subfolder of the same name (a multi-file run).
/// Throws std::invalid_argument for a folder without reports, an unreadable
/// or malformed report.json, or sweeps that do not match.
Comparison CompareRunDirs(const std::string& baseline_dir, const std::string& run_dir,
                          const CompareOptions& options);

}  // namespace testbed::runner
