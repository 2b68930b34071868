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
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> value;  ///< nullopt if the metric was not produced
  bool passed = false;
};

/// A table a step prints and stores in the report (values pre-formatted, so
/// the text is identical on every run).
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  std::string ToText() const;
};

struct Report {
  std::string scenario;
  std::string description;
  std::uint64_t seed = 0;
  int trials = 1;  ///< > 1: metrics are Monte Carlo summaries
  std::map<std::string, std::string> versions;
  std::map<std::string, double> metrics;  ///< sorted: stable output
  std::vector<ExpectationResult> expectations;
  std::vector<Table> tables;
  /// MuJoCo's warnings during the run (unstable simulation, full contact
  /// buffers, bad inertia): how many, and the first ones' texts. A result
  /// computed through a warning is suspect, so the CLI says so too.
  int mujoco_warning_count = 0;
  std::vector<std::string> mujoco_warnings;
  bool passed = false;

  /// Pretty JSON text (2-space indent, trailing newline).
  std::string ToJson() const;
  /// Human-readable table of metrics and verdicts.
  std::string SummaryTable() const;
};

/// Versions of the testbed and of the libraries it was built with.
std::map<std::string, std::string> BuildVersions();

/// Writes `text` to `path` through a temporary file in the same directory and
/// a rename, so readers never see a half-written file. Throws on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace testbed::runner
