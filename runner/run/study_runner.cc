#include "runner/run/study_runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "calib/solver_summary.h"
#include "runner/report/report_page.h"
#include "runner/run/frame_recorder.h"
#include "runner/run/video_encoder.h"
#include "runner/run/monte_carlo.h"
#include "runner/run/progress.h"
#include "runner/scenario/yaml_reader.h"
#include "runner/steps/step_failure.h"
#include "runner/steps/step_types.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::runner {
namespace {

// Shows progress from several threads: one trial's steps when one thread
// runs the trials one by one (as before), else how many trials are done.
class SharedProgress {
 public:
  SharedProgress(bool enabled, int total, bool per_step)
      : progress_(enabled), total_(total), per_step_(per_step) {}

  void Step(const std::string& label, int index, int count, const std::string& step, double f) {
    if (!per_step_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.Update(label, index, count, step, f);
  }
  void TrialDone(const std::string& name) {
    if (per_step_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    progress_.Update(name + " " + std::to_string(done_) + "/" + std::to_string(total_) + " trials",
                     0, 1, "", static_cast<double>(done_) / total_);
  }
  void Done() {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.Done();
  }

 private:
  std::mutex mutex_;
  Progress progress_;
  int total_;
  bool per_step_;
  int done_ = 0;
};

TrialResult RunTrial(const Study& study, int job, FrameRecorder* recorder,
                     const std::string& out_dir, bool keep_tables, bool failures_as_data,
                     bool quiet, SharedProgress* progress) {
  TrialResult r;
  r.point = job / study.trials;
  r.trial = job % study.trials;
  r.seed = study.TrialSeedOf(r.point, r.trial);
  const Scenario& scenario = study.points[static_cast<size_t>(r.point)].scenario;
  // Warnings of this trial only, whatever runs on the other threads.
  const sim::MujocoWarningCapture warnings;
  RunContext context(scenario, r.seed, recorder);
  if (!out_dir.empty()) context.set_output_dir(out_dir);
  context.set_verbose(!quiet);
  std::string label = scenario.name;
  if (study.points.size() > 1) label += " point " + std::to_string(r.point);
  if (study.monte_carlo) {
    label += " trial " + std::to_string(r.trial + 1) + "/" + std::to_string(study.trials);
  }
  const int count = static_cast<int>(scenario.steps.size());
  for (int i = 0; i < count; ++i) {
    const StepSpec& step = scenario.steps[static_cast<size_t>(i)];
    context.report_progress = [&](double f) { progress->Step(label, i, count, step.name, f); };
    const auto start = std::chrono::steady_clock::now();
    context.BeginStepOverlay(step.name, step.type);
    try {
      step.step->Run(step.name, context);
    } catch (const std::runtime_error& e) {
      const bool outcome = dynamic_cast<const StepFailure*>(&e) != nullptr ||
                           dynamic_cast<const calib::NotConverged*>(&e) != nullptr;
      if (!outcome || !failures_as_data) throw;
      r.failed_step = step.name;
      r.failure = e.what();
      const std::string prefix = "step '" + step.name + "': ";  // the step is named already
      if (r.failure.rfind(prefix, 0) == 0) r.failure.erase(0, prefix.size());
      if (recorder != nullptr && recorder->active()) recorder->End();
    }
    r.step_seconds.emplace_back(
        step.name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.failed()) break;
  }
  progress->TrialDone(scenario.name);
  r.simulated_s = context.world().time_s();
  r.metrics = context.metrics();
  r.timings = context.timings();
  r.estimations = context.estimations();
  r.ratios = context.ratios();
  if (keep_tables) r.tables = context.tables();
  r.series.assign(context.series().begin(), context.series().end());
  r.mujoco_warning_count = warnings.count();
  r.mujoco_warnings = warnings.warnings();
  return r;
}

bool AllPassed(const std::vector<ExpectationResult>& expectations) {
  bool passed = true;
  for (const ExpectationResult& e : expectations) passed = passed && e.passed;
  return passed;
}

// RFC 4180: a field with a comma, quote or line break is quoted.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void CsvLine(const std::vector<std::string>& fields, std::ostringstream& os) {
  for (size_t i = 0; i < fields.size(); ++i) os << (i == 0 ? "" : ",") << CsvField(fields[i]);
  os << "\n";
}

// The leading columns of both files: point, then the sweep's key paths.
std::vector<std::string> PointColumns(const Study& study) {
  std::vector<std::string> columns = {"point"};
  for (const SweepAxis& axis : study.axes) columns.push_back(axis.key);
  return columns;
}

std::vector<std::string> PointFields(const Study& study, int point) {
  std::vector<std::string> fields = {std::to_string(point)};
  for (const std::string& v : study.points[static_cast<size_t>(point)].values) fields.push_back(v);
  return fields;
}

// Rows of named values with the union of the names as columns (sorted);
// a value a row lacks is an empty field.
void WideRows(std::vector<std::string> header, const std::vector<std::vector<std::string>>& leads,
              const std::vector<std::map<std::string, double>>& rows, std::ostringstream& os) {
  std::set<std::string> names;
  for (const auto& row : rows)
    for (const auto& entry : row) names.insert(entry.first);
  header.insert(header.end(), names.begin(), names.end());
  CsvLine(header, os);
  for (size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::string> fields = leads[r];
    for (const std::string& name : names) {
      const auto it = rows[r].find(name);
      fields.push_back(it == rows[r].end() ? "" : ShortestDecimal(it->second));
    }
    CsvLine(fields, os);
  }
}

// <step>.success_rate for every step: the fraction of `trials` in which the
// step completed (a failed trial's later steps did not run), with its 95 %
// Wilson score interval (_ci95_low, _ci95_high: sound at 0 and 1 and for few
// trials, where the normal approximation is not).
std::map<std::string, double> SuccessRates(const Scenario& scenario,
                                           const std::vector<TrialResult>& trials) {
  std::map<std::string, double> rates;
  for (const StepSpec& step : scenario.steps) {
    int completed = 0;
    for (const TrialResult& r : trials) {
      bool ran = !r.failed();
      if (!ran) {
        for (const StepSpec& s : scenario.steps) {
          if (s.name == r.failed_step) break;
          if (s.name == step.name) ran = true;
        }
      }
      completed += ran ? 1 : 0;
    }
    const double n = static_cast<double>(trials.size());
    const double p = static_cast<double>(completed) / n;
    constexpr double z = 1.959963984540054;
    const double scale = 1.0 + z * z / n;
    const double center = (p + z * z / (2.0 * n)) / scale;
    const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / scale;
    rates[step.name + ".success_rate"] = p;
    rates[step.name + ".success_rate_ci95_low"] = std::max(0.0, center - half);
    rates[step.name + ".success_rate_ci95_high"] = std::min(1.0, center + half);
  }
  return rates;
}

bool NamesSuccessRate(const Scenario& scenario) {
  for (const Expectation& e : scenario.expectations) {
    if (e.metric.find(".success_rate") != std::string::npos) return true;
  }
  return false;
}

// A bound on a metric of a step that completed in no trial of the point has
// nothing to judge. Where the point meets a declared bound on that step's
// success rate (failures are data there, e.g. a planner benchmark's planner
// that never solved), it is not applicable, not missed; otherwise the
// undeclared failure itself fails the point (below).
void ExcuseStepsThatNeverCompleted(const std::map<std::string, double>& rates,
                                   std::vector<ExpectationResult>* expectations) {
  for (ExpectationResult& e : *expectations) {
    if (e.value) continue;
    const std::string step = e.metric.substr(0, e.metric.find('.'));
    const auto rate = rates.find(step + ".success_rate");
    if (rate == rates.end() || rate->second > 0.0) continue;
    bool accepted = false;
    for (const ExpectationResult& bound : *expectations) {
      accepted = accepted || (bound.metric.rfind(step + ".success_rate", 0) == 0 && bound.value &&
                              bound.passed);
    }
    e.not_applicable = accepted;
    e.passed = accepted;
  }
}

// A step that failed in some trial, with no expectation on its success rate,
// fails the point: `<step>.success_rate: {min: 1}` is added, unmet.
void AddUndeclaredFailures(const Scenario& scenario, const std::map<std::string, double>& rates,
                           std::vector<ExpectationResult>* expectations) {
  for (const auto& [metric, rate] : rates) {
    if (rate >= 1.0 || !metric.ends_with(".success_rate")) continue;
    bool declared = false;
    // A bound on the rate or on its interval declares what failures are acceptable.
    for (const Expectation& e : scenario.expectations)
      declared = declared || e.metric.rfind(metric, 0) == 0;
    if (!declared) expectations->push_back({metric, metric, 1.0, std::nullopt, rate, false});
  }
}

}  // namespace

// Whether <step>.<metric> is documented as a safety or clearance metric.
bool IsWorstCaseMetric(const Scenario& scenario, const std::string& metric) {
  const size_t dot = metric.find('.');
  if (dot == std::string::npos) return false;
  for (const StepSpec& step : scenario.steps) {
    if (step.name != metric.substr(0, dot)) continue;
    const StepTypeInfo* info = FindStepType(step.type);
    const MetricDoc* doc = info ? FindMetricDoc(*info, metric.substr(dot + 1)) : nullptr;
    return doc != nullptr && doc->worst_case;
  }
  return false;
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const std::map<std::string, double>& metrics) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : scenario.expectations) {
    ExpectationResult r{e.metric, e.metric, e.min, e.max, std::nullopt, false};
    auto it = metrics.find(e.metric);
    if (it != metrics.end()) {
      r.value = it->second;
      r.passed = (!e.min || it->second >= *e.min) && (!e.max || it->second <= *e.max);
    } else if (IsWorstCaseMetric(scenario, e.metric)) {
      // Under --trials a safety or clearance metric is judged on the worst
      // trial: a lower bound on the smallest value, an upper on the largest.
      const auto lo = metrics.find(e.metric + ".min");
      const auto hi = metrics.find(e.metric + ".max");
      if (lo != metrics.end() && hi != metrics.end()) {
        const bool low_ok = !e.min || lo->second >= *e.min;
        const bool high_ok = !e.max || hi->second <= *e.max;
        const auto shown = (e.min && (!e.max || !low_ok)) ? lo : hi;
        r.judged = shown->first;
        r.value = shown->second;
        r.passed = low_ok && high_ok;
      }
    } else if (const auto mean = metrics.find(e.metric + ".mean"); mean != metrics.end()) {
      // Any other plain metric under --trials is judged on its mean.
      r.judged = mean->first;
      r.value = mean->second;
      r.passed = (!e.min || mean->second >= *e.min) && (!e.max || mean->second <= *e.max);
    }
    results.push_back(r);
  }
  return results;
}

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 6 ||
        part.find_first_not_of("0123456789") != std::string::npos) {
      throw std::invalid_argument("--shard " + text + ": expected i/N with 0 ≤ i < N (e.g. 0/4)");
    }
    return std::stoi(part);
  };
  if (slash == std::string::npos) number("");
  Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.count < 1 || shard.index >= shard.count) {
    throw std::invalid_argument("--shard " + text + ": the shard index must be in 0.." +
                                std::to_string(std::max(shard.count - 1, 0)) +
                                " (shards are numbered from 0)");
  }
  return shard;
}

std::vector<int> SelectJobs(const Study& study, const StudyRunOptions& options) {
  if (options.only_trial) {
    const int points = static_cast<int>(study.points.size());
    if (*options.only_trial < 0 || *options.only_trial >= study.trials) {
      throw std::invalid_argument("--trial " + std::to_string(*options.only_trial) +
                                  ": the study has trials 0.." + std::to_string(study.trials - 1));
    }
    if (options.only_point < 0 || options.only_point >= points) {
      throw std::invalid_argument("--point " + std::to_string(options.only_point) +
                                  ": the study has points 0.." + std::to_string(points - 1));
    }
    return {options.only_point * study.trials + *options.only_trial};
  }
  std::vector<int> jobs;
  for (int j = options.shard.index; j < study.jobs(); j += options.shard.count) jobs.push_back(j);
  return jobs;
}

bool FailuresAsData(const Study& study, const StudyRunOptions& options) {
  return study.jobs() > 1 && !options.fail_fast;
}

std::vector<TrialResult> RunJobs(const Study& study, const std::vector<int>& jobs,
                                 const StudyRunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path out(options.out_dir);
  if (options.render) fs::remove_all(out / "frames");
  FrameRecorder recorder((out / "frames").string());
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(jobs.size())));
  SharedProgress progress(options.show_progress && !options.quiet, static_cast<int>(jobs.size()),
                          threads == 1);

  const bool failures_as_data = FailuresAsData(study, options);
  std::vector<TrialResult> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<bool> failed{false};
  // The first job renders, keeps its tables and writes the step files; it
  // runs on this thread (the renderer's GL context is made current here).
  auto run = [&](size_t i) {
    try {
      const bool first = i == 0 && (jobs[0] == 0 || options.only_trial);
      results[i] =
          RunTrial(study, jobs[i], first && options.render ? &recorder : nullptr,
                   first ? options.out_dir : "", first, failures_as_data, options.quiet, &progress);
    } catch (...) {
      errors[i] = std::current_exception();
      failed = true;
    }
  };
  std::atomic<size_t> next{1};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size() && !failed; i = next++) run(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (!jobs.empty()) run(0);
  worker();
  for (std::thread& t : pool) t.join();
  progress.Done();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  recorder.Finish();
  // The video plays the frames at the rate of simulated time they were
  // taken at (the first rendered step's fps).
  if (!options.ffmpeg.empty() && recorder.frames_captured() > 0) {
    EncodeVideo(options.ffmpeg, (out / "frames").string(), recorder.first_fps(),
                (out / "video.mp4").string());
  } else if (!options.ffmpeg.empty()) {
    // --video asked for, nothing to encode: say why rather than stay silent.
    std::fprintf(stderr,
                 "warning: --video: %s rendered no frames (no step has a render: block), so no "
                 "video.mp4 is written\n",
                 study.base.name.c_str());
  }
  return results;
}

std::string TrialsCsv(const Study& study, const std::vector<TrialResult>& results) {
  std::vector<std::string> header = PointColumns(study);
  header.push_back("trial");
  header.push_back("seed");
  header.push_back("status");
  header.push_back("failure");
  std::vector<std::vector<std::string>> leads;
  std::vector<std::map<std::string, double>> rows;
  for (const TrialResult& r : results) {
    std::vector<std::string> lead = PointFields(study, r.point);
    lead.push_back(std::to_string(r.trial));
    lead.push_back(std::to_string(r.seed));
    lead.push_back(r.failed() ? "failed" : "ok");
    lead.push_back(r.failed() ? r.failed_step + ": " + r.failure : "");
    leads.push_back(std::move(lead));
    rows.push_back(r.metrics);
  }
  std::ostringstream os;
  WideRows(header, leads, rows, os);
  return os.str();
}

Report TrialReport(const Study& study, const TrialResult& r) {
  Report report;
  report.scenario = study.base.name;
  report.description = study.base.description;
  report.seed = r.seed;
  report.versions = BuildVersions();
  report.metrics = r.metrics;
  report.tables = r.tables;
  report.mujoco_warning_count = r.mujoco_warning_count;
  report.mujoco_warnings = r.mujoco_warnings;
  report.rerun_of = std::make_pair(r.point, r.trial);
  if (r.failed()) report.failures.push_back({r.point, r.trial, r.seed, r.failed_step, r.failure});
  report.passed = !r.failed();
  return report;
}

std::vector<PageStep> PageSteps(const Scenario& scenario) {
  std::vector<PageStep> steps;
  for (const StepSpec& step : scenario.steps) steps.push_back({step.name, step.type});
  return steps;
}

StudyOutputs Summarize(const Study& study, const std::vector<TrialResult>& results) {
  StudyOutputs out;
  out.steps = PageSteps(study.base);
  Report& report = out.report;
  report.scenario = study.base.name;
  report.description = study.base.description;
  report.seed = study.request.seed.value_or(study.base.seed);
  report.trials = study.trials;
  report.versions = BuildVersions();
  for (const SweepAxis& axis : study.axes) report.sweep_keys.push_back(axis.key);
  for (const auto& [metric, t] : study.base.tolerances)
    report.tolerances[metric] = {t.rtol, t.atol};
  report.passed = true;

  std::vector<std::vector<std::string>> leads;
  std::vector<std::map<std::string, double>> summaries;
  for (size_t p = 0; p < study.points.size(); ++p) {
    const Scenario& scenario = study.points[p].scenario;
    const std::vector<TrialResult> trials(results.begin() + p * study.trials,
                                          results.begin() + (p + 1) * study.trials);
    // The statistics are those of the trials that completed: a failed
    // trial counts in the success rates only.
    MonteCarloSummary summary;
    std::map<std::string, std::vector<double>>& trial_values = out.trials.emplace_back();
    for (const TrialResult& r : trials) {
      if (r.failed()) continue;
      summary.AddTrial(r.metrics, r.estimations, r.ratios);
      if (!study.monte_carlo) continue;
      for (const auto& [name, value] : r.metrics) trial_values[name].push_back(value);
    }
    PointReport point;
    point.values = study.points[p].values;
    point.metrics = study.monte_carlo ? summary.Metrics() : trials.front().metrics;
    std::map<std::string, double> rates;
    if (study.jobs() > 1 || NamesSuccessRate(scenario)) rates = SuccessRates(scenario, trials);
    point.metrics.insert(rates.begin(), rates.end());
    point.expectations = EvaluateExpectations(scenario, point.metrics);
    ExcuseStepsThatNeverCompleted(rates, &point.expectations);
    AddUndeclaredFailures(scenario, rates, &point.expectations);
    point.passed = AllPassed(point.expectations);
    report.passed = report.passed && point.passed;
    std::vector<std::string> lead = PointFields(study, static_cast<int>(p));
    lead.push_back(std::to_string(study.trials));
    leads.push_back(std::move(lead));
    std::map<std::string, double> summary_row = summary.Metrics();
    summary_row.insert(rates.begin(), rates.end());
    summaries.push_back(std::move(summary_row));
    if (study.axes.empty()) {
      report.metrics = point.metrics;
      report.expectations = point.expectations;
    } else {
      report.points.push_back(std::move(point));
    }
  }
  for (const TrialResult& r : results) {
    if (r.failed()) report.failures.push_back({r.point, r.trial, r.seed, r.failed_step, r.failure});
    if (!r.tables.empty() && report.tables.empty()) report.tables = r.tables;
    if (!r.series.empty() && out.series.empty()) out.series = r.series;
    report.mujoco_warning_count += r.mujoco_warning_count;
    for (const std::string& w : r.mujoco_warnings) {
      if (report.mujoco_warnings.size() < sim::kMaxKeptMujocoWarnings)
        report.mujoco_warnings.push_back(w);
    }
  }

  out.trials_csv = TrialsCsv(study, results);
  std::vector<std::string> header = PointColumns(study);
  header.push_back("trials");
  std::ostringstream os;
  WideRows(header, leads, summaries, os);
  out.summary_csv = os.str();
  return out;
}

void WriteStudyOutputs(const std::string& out_dir, const StudyOutputs& outputs) {
  const std::filesystem::path out(out_dir);
  WriteSeriesFiles(out_dir, outputs.series);
  WriteFileAtomically((out / "trials.csv").string(), outputs.trials_csv);
  WriteFileAtomically((out / "summary.csv").string(), outputs.summary_csv);
  WriteReportPage(out_dir, outputs.report, outputs.series, outputs.steps, outputs.trials);
  WriteFileAtomically((out / "report.json").string(), outputs.report.ToJson());
}

}  // namespace testbed::runner
