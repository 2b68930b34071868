#include "runner/report/planner_benchmark.h"

#include <cstdio>

#include "runner/steps/plan_joint_path_step.h"

namespace testbed::runner {
namespace {

// "rrt_connect", or "rrt_connect [steps.plan.goal_m=…]" with the point's
// values of other keys than the planner's.
std::string PlannerName(const Study& study, int point, const std::string& step,
                        const PlanJointPathConfig& config) {
  std::string name = planning::PlannerTypeName(config.planner.type);
  std::string others;
  for (size_t a = 0; a < study.axes.size(); ++a) {
    if (study.axes[a].key == "steps." + step + ".planner") continue;
    others += (others.empty() ? "" : ", ") + study.axes[a].key + "=" +
              study.points[static_cast<size_t>(point)].values[a];
  }
  return others.empty() ? name : name + " [" + others + "]";
}

double Value(const std::map<std::string, double>& values, const std::string& key) {
  const auto it = values.find(key);
  return it == values.end() ? 0.0 : it->second;
}

}  // namespace

std::optional<planning::BenchmarkLog> PlannerBenchmarkOf(const Study& study,
                                                         const std::vector<TrialResult>& results,
                                                         double total_s) {
  if (study.jobs() < 2) return std::nullopt;
  planning::BenchmarkLog log;
  log.experiment = study.base.name;
  log.seed = static_cast<unsigned int>(study.request.seed.value_or(study.base.seed));
  log.total_s = total_s;
  bool timed = false;
  for (size_t p = 0; p < study.points.size(); ++p) {
    for (const StepSpec& spec : study.points[p].scenario.steps) {
      const auto* plan = dynamic_cast<const PlanJointPathStep*>(spec.step.get());
      if (plan == nullptr) continue;
      const PlanJointPathConfig& c = plan->config();
      if (log.setup.empty()) {
        char setup[256];
        std::snprintf(setup, sizeof(setup),
                      "%s: %s from (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f) m among %zu objects",
                      spec.name.c_str(), c.robot.c_str(), c.start_m.x(), c.start_m.y(),
                      c.start_m.z(), c.goal_m.x(), c.goal_m.y(), c.goal_m.z(),
                      study.points[p].scenario.world.objects.size());
        log.setup = setup;
        log.max_time_s = c.planner.failsafe_time_s;
      }
      planning::PlannerRuns runs;
      runs.name = PlannerName(study, static_cast<int>(p), spec.name, c);
      for (int t = 0; t < study.trials; ++t) {
        const TrialResult& r = results[p * study.trials + t];
        const auto time = r.timings.find(spec.name + ".planning_s");
        if (time == r.timings.end()) continue;  // the step did not plan (an earlier one failed)
        timed = true;
        planning::BenchmarkRun run;
        run.time_s = time->second;
        run.validity_checks = static_cast<long>(Value(r.timings, spec.name + ".validity_checks"));
        run.solved = r.failed_step != spec.name;
        run.length = Value(r.metrics, spec.name + ".path_length_raw_rad");
        run.simplified_length = Value(r.metrics, spec.name + ".path_length_final_rad");
        runs.runs.push_back(run);
      }
      log.planners.push_back(std::move(runs));
    }
  }
  if (!timed) return std::nullopt;
  return log;
}

}  // namespace testbed::runner
