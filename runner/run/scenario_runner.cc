#include "runner/run/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "runner/report/planner_benchmark.h"
#include "runner/report/provenance.h"
#include "runner/report/report_page.h"
#include "runner/report/series.h"
#include "runner/run/output_lock.h"
#include "runner/world/simulated_robot.h"
#include "runner/scenario/scenario_error.h"
#include "runner/run/partial_result.h"
#include "mujoco_adapter/model_cache.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "sim/world.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

void CheckScenarioAgainstModel(const Scenario& scenario) {
  sim::World::Options options;
  options.mjcf_path = scenario.world.model_path;
  options.timestep_s = scenario.world.timestep_s;
  options.objects = scenario.world.objects;
  options.robots = scenario.OwnRobots();
  std::unique_ptr<sim::World> loaded;
  try {
    loaded = std::make_unique<sim::World>(options);
  } catch (const std::exception& e) {
    // MuJoCo's message spans lines; one line keeps the error greppable.
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw ScenarioError(scenario.world.model_where, "world.model", message);
  }
  const sim::World& world = *loaded;
  for (const StepSpec& step : scenario.steps) step.step->CheckModel(*world.model());
  for (const WorldFeatureEntry& entry : scenario.world.errors) entry.feature->CheckWorld(world);
  for (const std::string& robot : scenario.robots) {
    if (!world.HasRobot(robot)) {
      throw std::runtime_error(scenario.file + ": robots: robot '" + robot + "' is not in model " +
                               scenario.world.model_path);
    }
    SimulatedDescription(scenario, world, robot);  // throws if no description fits the model
  }
}

StudyRunResult RunStudy(const Study& study, const RunOptions& options) {
  const fs::path out(options.out_dir);
  const std::vector<int> jobs = SelectJobs(study, options);

  // The folder is this run's until it returns; nothing of an earlier run
  // stays beside what this one writes.
  const OutputLock lock(options.out_dir);
  for (const char* stale :
       {"report.json", "trials.csv", "summary.csv", "partial.json", "timings.json",
        "provenance.json", "index.html", "chart.min.js", "video.mp4", "planner_benchmark.log"})
    fs::remove(out / stale);
  // Old frames and series too, even under --no-render: they would sit beside
  // a report they do not belong to.
  fs::remove_all(out / "frames");
  fs::remove_all(out / "series");

  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = CpuSeconds();
  std::vector<TrialResult> results;
  try {
    results = RunJobs(study, jobs, options);
  } catch (...) {
    // A run that did not complete leaves nothing half done behind.
    if (options.render) fs::remove_all(out / "frames");
    fs::remove(out / "video.mp4");
    throw;
  }
  StudyRunResult result;
  result.trials_run = static_cast<int>(results.size());

  const std::string where = options.out_dir;
  if (options.only_trial) {
    result.kind = StudyRunResult::Kind::kSingleTrial;
    const std::string csv = TrialsCsv(study, results);
    // The trial's own report, page and series, to look into what its row
    // says; all or none (report.json last).
    StudyOutputs outputs;
    outputs.report = TrialReport(study, results.front());
    outputs.trials_csv = csv;
    outputs.series = results.front().series;
    outputs.steps = PageSteps(study.base);
    try {
      WriteSeriesFiles(options.out_dir, outputs.series);
      WriteFileAtomically((out / "trials.csv").string(), csv);
      WriteReportPage(options.out_dir, outputs.report, outputs.series, outputs.steps);
      WriteFileAtomically((out / "report.json").string(), outputs.report.ToJson());
    } catch (...) {
      fs::remove_all(out / "series");
      fs::remove(out / "index.html");
      throw;
    }
    result.text = "trial " + std::to_string(*options.only_trial) + " of point " +
                  std::to_string(options.only_point) + " (seed " +
                  std::to_string(results.front().seed) + ") rerun alone: " + where +
                  "/report.json, index.html, trials.csv" +
                  (results.front().series.empty() ? "" : ", series/") + "\n" + csv;
  } else if (options.shard.count > 1) {
    result.kind = StudyRunResult::Kind::kShard;
    WriteFileAtomically((out / "partial.json").string(),
                        PartialJson(study, options.shard, results));
    result.text = "shard " + std::to_string(options.shard.index) + "/" +
                  std::to_string(options.shard.count) + ": " + std::to_string(results.size()) +
                  " of " + std::to_string(study.jobs()) + " trials, partial result: " + where +
                  "/partial.json\n";
  } else {
    StudyOutputs outputs = Summarize(study, results);
    try {
      WriteStudyOutputs(options.out_dir, outputs);
    } catch (...) {
      // report.json is written last: without it nothing of this run stays.
      fs::remove_all(out / "series");
      fs::remove(out / "index.html");
      throw;
    }
    result.report = std::move(outputs.report);
    // A study that plans: OMPL's benchmark log, for Planner Arena.
    const double total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (const auto log = PlannerBenchmarkOf(study, results, total_s)) {
      WriteFileAtomically((out / "planner_benchmark.log").string(),
                          planning::OmplBenchmarkLogText(*log));
    }
    result.text =
        result.report.SummaryTable(options.quiet) + "  report: " + where + "/report.json\n";
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_s = CpuSeconds() - cpu_start;

  nlohmann::ordered_json timings;
  timings["scenario"] = study.base.name;
  if (!results.empty()) {
    // The first trial's steps, and how fast its world ran against the wall
    // clock (simulated seconds per wall-clock second of its steps).
    double steps_s = 0.0;
    for (const auto& [step, seconds] : results.front().step_seconds) {
      timings["steps"][step + "_s"] = seconds;
      steps_s += seconds;
    }
    timings["simulated_s"] = results.front().simulated_s;
    timings["real_time_factor"] = steps_s > 0.0 ? results.front().simulated_s / steps_s : 0.0;
  }
  timings["threads"] = options.threads;
  timings["trials"] = result.trials_run;
  timings["total_s"] = result.wall_s;
  timings["cpu_s"] = result.cpu_s;
  timings["trials_per_s"] = result.trials_run / result.wall_s;
  // The serial part of the setup: compiling the models (once per process,
  // under the compiler's lock, validation's included); every world of every
  // trial gets a copy.
  const sim::ModelCacheStats cache = sim::ModelCacheStatistics();
  timings["model_compiles"] = cache.compiles;
  timings["model_copies"] = cache.copies;
  timings["model_compile_locked_s"] = cache.locked_s;
  WriteFileAtomically((out / "timings.json").string(), timings.dump(2) + "\n");
  // What produced the run: versions, compiler, CPU (never in report.json,
  // which must be the same bytes on every machine).
  WriteFileAtomically((out / "provenance.json").string(), Provenance().dump(2) + "\n");
  return result;
}

Report MergeStudy(const std::vector<std::string>& dirs, std::string* out_dir,
                  std::string* scenario_file) {
  std::vector<Partial> partials;
  std::vector<std::string> unfinished;  // a shard that failed or still runs
  for (const std::string& dir : dirs) {
    if (HasPartial(dir)) {
      partials.push_back(ReadPartial(dir));
    } else {
      unfinished.push_back(dir);
    }
  }
  Study study;
  const std::vector<TrialResult> results = MergePartials(partials, &study, unfinished);
  if (scenario_file != nullptr) *scenario_file = study.request.file;
  if (out_dir->empty()) *out_dir = (fs::path("renders") / study.base.name).string();
  const OutputLock lock(*out_dir);
  // The files the first trial wrote (calibrated models, the readings its
  // estimators saw) are in shard 0's folder: job 0 is always shard 0's.
  for (const char* files : {"models", "readings"}) {
    fs::remove_all(fs::path(*out_dir) / files);
    for (const Partial& p : partials) {
      const fs::path from = fs::path(p.path).parent_path() / files;
      if (p.shard.index == 0 && fs::is_directory(from)) {
        fs::copy(from, fs::path(*out_dir) / files, fs::copy_options::recursive);
      }
    }
  }
  StudyOutputs outputs = Summarize(study, results);
  WriteStudyOutputs(*out_dir, outputs);
  return outputs.report;
}

}  // namespace testbed::runner
