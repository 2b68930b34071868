#pragma once
// The result of one scenario run: metrics, expectations and their verdicts.
// report.json holds no wall-clock time or date, so two runs with the same
// seed compare byte for byte; timings go to timings.json beside it.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace testbed::runner {

struct ExpectationResult {
  std::string metric;
  /// The metric the verdict was made on: `metric`, or under Monte Carlo
  /// `metric`.mean for a plain metric name.
  std::string judged;
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> value;  ///< nullopt if the metric was not produced
  bool passed = false;
  /// Nothing to judge: the metric's step completed in no trial of the
  /// point, and the scenario's bound on that step's success rate accepts
  /// that (passed; a planner benchmark's planner that never solved).
  bool not_applicable = false;
};

/// A metric value as every report prints it (6 significant digits).
std::string FormatValue(double v);
/// An expectation's bound as text: "<= 2", ">= 1", "in [1, 2]".
std::string Bound(const ExpectationResult& e);

/// A table a step prints and stores in the report (values pre-formatted, so
/// the text is identical on every run).
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  std::string ToText() const;
};

/// One point of a sweep: its values and its verdicts.
struct PointReport {
  std::vector<std::string> values;  ///< one per Report::sweep_keys entry
  std::map<std::string, double> metrics;
  std::vector<ExpectationResult> expectations;
  bool passed = false;
};

/// A trial of a study whose step failed on its draw (study_runner.h).
struct TrialFailure {
  int point = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  std::string step;
  std::string reason;
};

struct Report {
  std::string scenario;
  std::string description;
  std::uint64_t seed = 0;
  int trials = 1;  ///< > 1: metrics are Monte Carlo summaries
  std::map<std::string, std::string> versions;
  std::map<std::string, double> metrics;  ///< sorted: stable output
  std::vector<ExpectationResult> expectations;
  /// A sweep: its key paths and one entry per point (then `metrics` and
  /// `expectations` above are empty).
  std::vector<std::string> sweep_keys;
  std::vector<PointReport> points;
  std::vector<Table> tables;
  /// MuJoCo's warnings during the run (unstable simulation, full contact
  /// buffers, bad inertia): how many, and the first ones' texts. A result
  /// computed through a warning is suspect, so the CLI says so too.
  int mujoco_warning_count = 0;
  std::vector<std::string> mujoco_warnings;
  /// The trials whose step failed, in job order ("failures" in report.json,
  /// absent when there are none).
  std::vector<TrialFailure> failures;
  /// `--trial K --point P`: the one trial of a study this report is of (its
  /// plain metrics; a trial judges no expectation).
  std::optional<std::pair<int, int>> rerun_of;  ///< point, trial
  /// The scenario's `tolerances:` (rtol, atol per metric) for `compare`
  /// ("tolerances" in report.json, absent when none).
  std::map<std::string, std::pair<double, double>> tolerances;
  bool passed = false;

  /// Pretty JSON text (2-space indent, trailing newline).
  std::string ToJson() const;
  /// Human-readable table of metrics and verdicts; `expectations_only`
  /// (--quiet): the verdicts and the expectation rows, no other metric.
  std::string SummaryTable(bool expectations_only = false) const;
};

/// One line of the metric table (stdout and the report page): a metric with
/// the expectation judged on it, or an expectation whose metric was not
/// produced (value "-"), so that a failure always shows where it is.
struct MetricRow {
  std::string metric;
  std::string value;     ///< "%.6g", or "-" if not produced
  std::string expected;  ///< "<= 0.01", ">= 1", "in [a, b]" or empty
  std::string verdict;   ///< "ok", "MISSED", "MISSED (not produced)" or empty
};
std::vector<MetricRow> MetricTableRows(const std::map<std::string, double>& metrics,
                                       const std::vector<ExpectationResult>& expectations);

/// Versions of the testbed and of the libraries it was built with.
std::map<std::string, std::string> BuildVersions();

/// Writes `text` to `path` through a temporary file in the same directory and
/// a rename, so readers never see a half-written file. Throws on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace testbed::runner
