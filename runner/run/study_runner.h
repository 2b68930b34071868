#pragma once
// Runs the trials of a study, on worker threads, and turns their results into
// report.json, trials.csv and summary.csv. The outputs depend only on the
// trials' results taken in job order (job = point × trials + trial), never on
// which thread, process or machine ran a trial: any -j, any --shard split
// merged again, gives the same bytes.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/report/metric_meanings.h"
#include "runner/report/report.h"
#include "runner/report/report_page.h"
#include "runner/run/run_context.h"
#include "runner/run/study.h"

namespace testbed::runner {

/// The scenario's expectations judged on `metrics`. A metric named plainly
/// but produced only as Monte Carlo summaries (a single-run file under
/// --trials) is judged on its mean, except a safety or clearance metric
/// (MetricDoc::worst_case), judged on the worst trial: a min: bound on
/// `.min`, a max: bound on `.max`.
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const std::map<std::string, double>& metrics);
/// Whether <step>.<metric> is documented as a safety or clearance metric.
bool IsWorstCaseMetric(const Scenario& scenario, const std::string& metric);

/// What one trial produced.
struct TrialResult {
  int point = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  std::map<std::string, double> metrics;
  std::map<std::string, RunContext::EstimationRecord> estimations;
  std::map<std::string, RunContext::RatioSample> ratios;
  std::vector<Table> tables;   ///< kept for the study's first job only
  std::vector<Series> series;  ///< recorded by the first job only (series.h)
  int mujoco_warning_count = 0;
  std::vector<std::string> mujoco_warnings;  ///< the first ones
  /// Wall-clock seconds per step (timings.json only; never in a report).
  std::vector<std::pair<std::string, double>> step_seconds;
  /// Simulated seconds the trial's world advanced (timings.json only).
  double simulated_s = 0.0;
  /// RunContext::RecordTiming's values (never in a report; not in a
  /// partial, so a merged study has none).
  std::map<std::string, double> timings;
  /// The step that failed on this trial's draw (runner/steps/step_failure.h)
  /// and its message; empty when every step completed. The steps after it
  /// did not run; the metrics are those of the steps before it.
  std::string failed_step;
  std::string failure;

  bool failed() const { return !failed_step.empty(); }

  int Job(const Study& study) const { return point * study.trials + trial; }
};

/// `--shard i/N`: this process runs the jobs j with j mod N == i.
struct Shard {
  int index = 0;
  int count = 1;
};

/// Parses "i/N" (0 ≤ i < N). Throws std::invalid_argument naming the text.
Shard ParseShard(const std::string& text);

struct StudyRunOptions {
  std::string out_dir;  ///< frames/ and files steps write (the first job only)
  bool render = true;
  int threads = 1;  ///< worker threads (the calling thread is one of them)
  bool show_progress = true;
  /// --quiet: no progress, no step output, and the printed table keeps the
  /// verdicts and expectation rows only (the files are the same).
  bool quiet = false;
  Shard shard;
  /// --trial K (with --point P): run that one trial alone.
  std::optional<int> only_trial;
  int only_point = 0;
  /// --video: the path of ffmpeg, which encodes DIR/video.mp4 from the
  /// frames once they are written; empty: no video.
  std::string ffmpeg;
  /// --fail-fast: a step failure stops the study with exit 2 instead of
  /// being recorded (a single run always stops).
  bool fail_fast = false;
};

/// The jobs these options select, in job order. Throws std::invalid_argument
/// for a trial or point out of range.
std::vector<int> SelectJobs(const Study& study, const StudyRunOptions& options);

/// Whether a step failure (StepFailure, calib::NotConverged) is recorded as
/// the trial's outcome: in a study of more than one trial, unless --fail-fast.
bool FailuresAsData(const Study& study, const StudyRunOptions& options);

/// Runs `jobs` on options.threads threads; results in the order of `jobs`.
/// The first job renders (if options.render) on the calling thread. A step
/// failure is recorded in the trial's result when FailuresAsData(); any
/// other error (and then a step failure too) is rethrown, the first in job
/// order.
std::vector<TrialResult> RunJobs(const Study& study, const std::vector<int>& jobs,
                                 const StudyRunOptions& options);

struct StudyOutputs {
  Report report;
  std::string trials_csv;
  std::string summary_csv;
  std::vector<Series> series;   ///< the first job's (none after a merge)
  std::vector<PageStep> steps;  ///< the scenario's, for the report page
  TrialValues trials;           ///< per point, each completed trial's metrics
};

/// The scenario's steps as the report page names them.
std::vector<PageStep> PageSteps(const Scenario& scenario);

/// Summarises a complete study; `results` holds every job once, in job order.
/// Summary statistics cover the trials that completed (a failed trial counts
/// in the success rates only, its row of trials.csv keeps what its steps
/// before the failure measured); in a study every
/// step has <step>.success_rate (the fraction of the point's trials in which
/// it completed; a single run has them when an expectation names one), and a step that failed in
/// some trial without an expectation on its success rate adds the expectation
/// `<step>.success_rate: {min: 1}`, failed: a study fails by its
/// expectations, and a failure nobody declared acceptable is not one.
StudyOutputs Summarize(const Study& study, const std::vector<TrialResult>& results);

/// The report of one trial rerun alone (--trial K): its plain metrics and
/// tables, its seed, its failure if its step failed; no expectation (a trial
/// of a study judges none), passed unless a step failed.
Report TrialReport(const Study& study, const TrialResult& result);

/// trials.csv: one row per result (point, sweep values, trial, seed, every
/// metric with the shortest text that reads back exactly).
std::string TrialsCsv(const Study& study, const std::vector<TrialResult>& results);

/// Writes DIR/series/*.csv, DIR/trials.csv, DIR/summary.csv, DIR/index.html
/// and, last, DIR/report.json (each atomically).
void WriteStudyOutputs(const std::string& out_dir, const StudyOutputs& outputs);

}  // namespace testbed::runner
