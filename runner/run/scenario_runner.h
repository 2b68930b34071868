#pragma once
// Runs a study end to end — every point of its sweep, every trial — and
// writes its outputs: the whole study (report.json, trials.csv,
// summary.csv), one shard of it (partial.json) or one trial (trials.csv).

#include <cstdint>
#include <optional>
#include <string>

#include "runner/report/report.h"
#include "runner/run/study.h"
#include "runner/run/study_runner.h"
#include "runner/scenario/scenario.h"

namespace testbed::runner {

/// -j, --shard, --trial/--point, --out, --no-render (see study_runner.h).
using RunOptions = StudyRunOptions;

/// What RunStudy did.
struct StudyRunResult {
  enum class Kind { kComplete, kShard, kSingleTrial };
  Kind kind = Kind::kComplete;
  Report report;     ///< kComplete only
  std::string text;  ///< what to print: the report's table, or what was written
  int trials_run = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< process CPU time, all threads
};

/// Checks what LoadScenario cannot: the model loads and holds every robot the
/// scenario names. Throws std::runtime_error (or MujocoError) with the reason.
void CheckScenarioAgainstModel(const Scenario& scenario);

/// Runs the study (or the shard or trial the options select) and writes its
/// outputs into options.out_dir (atomically; stale outputs are removed
/// first, so that a run that cannot complete leaves no report.json behind).
/// Throws on a run that cannot complete (check the options first with
/// SelectJobs, which throws std::invalid_argument for a trial, point or
/// shard that does not exist).
StudyRunResult RunStudy(const Study& study, const RunOptions& options);

/// Merges the partial results in `dirs` into `*out_dir` (empty: the default
/// of `run`, renders/<scenario>, set on return): the report.json, trials.csv
/// and summary.csv one process would have written, byte for byte, and the
/// first trial's models/ (from shard 0). `*scenario_file` (if given) gets the
/// study's scenario file. Throws std::invalid_argument for partials that do
/// not make one complete study.
Report MergeStudy(const std::vector<std::string>& dirs, std::string* out_dir,
                  std::string* scenario_file = nullptr);

}  // namespace testbed::runner
