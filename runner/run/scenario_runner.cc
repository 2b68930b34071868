#include "runner/run/scenario_runner.h"

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "runner/run/frame_recorder.h"
#include "runner/run/monte_carlo.h"
#include "runner/run/progress.h"
#include "runner/run/run_context.h"
#include "sim/mujoco_handles.h"
#include "sim/world.h"

namespace testbed::runner {
namespace {

std::vector<ExpectationResult> Evaluate(const Scenario& scenario,
                                        const std::map<std::string, double>& metrics) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : scenario.expectations) {
    ExpectationResult r{e.metric, e.min, e.max, std::nullopt, false};
    // Under --trials a plain metric name is judged on its Monte Carlo mean.
    auto it = metrics.find(e.metric);
    if (it == metrics.end()) it = metrics.find(e.metric + ".mean");
    if (it != metrics.end()) {
      r.value = it->second;
      r.passed = (!e.min || it->second >= *e.min) && (!e.max || it->second <= *e.max);
    }
    results.push_back(r);
  }
  return results;
}

}  // namespace

void CheckScenarioAgainstModel(const Scenario& scenario) {
  sim::World::Options options;
  options.mjcf_path = scenario.world.model_path;
  options.timestep_s = scenario.world.timestep_s;
  options.objects = scenario.world.objects;
  const sim::World world(options);
  for (const std::string& robot : scenario.robots) {
    if (!world.HasRobot(robot)) {
      throw std::runtime_error(scenario.file + ": robots: robot '" + robot + "' is not in model " +
                               scenario.world.model_path);
    }
  }
}

Report RunScenario(const Scenario& scenario, const RunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path out(options.out_dir);
  fs::create_directories(out);
  fs::remove(out / "report.json");
  if (options.render) fs::remove_all(out / "frames");

  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const int trials = options.trials.value_or(scenario.monte_carlo_trials);
  FrameRecorder recorder((out / "frames").string());
  Progress progress(options.show_progress);
  MonteCarloSummary summary;
  std::map<std::string, double> metrics;
  std::vector<Table> tables;

  nlohmann::ordered_json timings;
  timings["scenario"] = scenario.name;
  const auto start = std::chrono::steady_clock::now();
  sim::ResetMujocoWarnings();
  for (int trial = 0; trial < trials; ++trial) {
    // A single run uses the seed itself; Monte Carlo trials derive theirs.
    // Only the first trial renders and keeps its tables.
    const std::uint64_t trial_seed = trials == 1 ? seed : TrialSeed(seed, trial);
    RunContext context(scenario, trial_seed, options.render && trial == 0 ? &recorder : nullptr);
    // Files steps write (an exported model) come from the first trial only.
    if (trial == 0) context.set_output_dir(options.out_dir);
    for (size_t i = 0; i < scenario.steps.size(); ++i) {
      const StepSpec& step = scenario.steps[i];
      const int index = static_cast<int>(i);
      const int count = static_cast<int>(scenario.steps.size());
      const std::string label = trials == 1
                                    ? scenario.name
                                    : scenario.name + " trial " + std::to_string(trial + 1) + "/" +
                                          std::to_string(trials);
      context.report_progress = [&](double f) {
        progress.Update(label, index, count, step.name, f);
      };
      const auto step_start = std::chrono::steady_clock::now();
      step.step->Run(step.name, context);
      if (trial == 0) {
        timings["steps"][step.name + "_s"] =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
      }
    }
    if (trial == 0) {
      metrics = context.metrics();
      tables = context.tables();
    }
    summary.AddTrial(context.metrics(), context.estimations());
  }
  recorder.Finish();
  progress.Done();
  timings["frames"] = recorder.frames_captured();
  timings["total_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Report report;
  report.scenario = scenario.name;
  report.description = scenario.description;
  report.seed = seed;
  report.trials = trials;
  report.versions = BuildVersions();
  report.metrics = trials == 1 ? metrics : summary.Metrics();
  report.tables = tables;
  report.mujoco_warning_count = sim::MujocoWarningCount();
  report.mujoco_warnings = sim::MujocoWarnings();
  report.expectations = Evaluate(scenario, report.metrics);
  report.passed = true;
  for (const ExpectationResult& e : report.expectations) report.passed = report.passed && e.passed;

  WriteFileAtomically((out / "timings.json").string(), timings.dump(2) + "\n");
  WriteFileAtomically((out / "report.json").string(), report.ToJson());
  return report;
}

}  // namespace testbed::runner
