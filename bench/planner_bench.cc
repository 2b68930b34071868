// Planning on seed 001's task (planning/seed_task.h): the median planning time
// of our pipeline (planning::PlanJointPath: locally seeded samplers, check
// budget, path extraction) against bare OMPL (SimpleSetup + the same planner
// and the same FCL validity checker), and an ompl::tools::Benchmark run of
// RRT, RRTConnect and RRT* (50 runs each) written in OMPL's own .log format
// to ./planner_benchmark.log (readable by ompl_benchmark_statistics.py and
// Planner Arena). Counters: median_ms, success_rate; BM_OmplBenchmarkLog
// reports per-planner medians and success rates.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "planning/joint_space_planner.h"
#include "planning/path_postprocessing.h"
#include "planning/seed_task.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using testbed::planning::SeedTask;

SeedTask& Task() {
  static SeedTask task = testbed::planning::MakeSeedTask(0.01);
  return task;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

constexpr double kResolutionRad = 0.02;  // as scenarios/panda_planning.yaml

// A SimpleSetup of the seed task with our validity checker, as a user of
// bare OMPL would write it.
std::shared_ptr<og::SimpleSetup> BareSetup() {
  SeedTask& task = Task();
  auto space = std::make_shared<ob::RealVectorStateSpace>(7);
  ob::RealVectorBounds bounds(7);
  for (unsigned i = 0; i < 7; ++i) {
    bounds.setLow(i, task.q_min[i]);
    bounds.setHigh(i, task.q_max[i]);
  }
  space->setBounds(bounds);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  testbed::planning::CollisionWorld* world = task.world.get();
  ss->setStateValidityChecker([world](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return world->IsCollisionFree(Eigen::Map<const Eigen::VectorXd>(v, 7));
  });
  ss->getSpaceInformation()->setStateValidityCheckingResolution(kResolutionRad /
                                                                space->getMaximumExtent());
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (unsigned i = 0; i < 7; ++i) {
    start[i] = task.q_start[i];
    goal[i] = task.q_goal[i];
  }
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

void BM_PipelineRrtConnect(benchmark::State& state) {
  SeedTask& task = Task();
  testbed::planning::CollisionWorld* world = task.world.get();
  const testbed::planning::StateValidityFn valid = [world](const Eigen::VectorXd& q) {
    return world->IsCollisionFree(q);
  };
  std::vector<double> times;
  int solved = 0;
  std::uint32_t seed = 1;
  for (auto _ : state) {
    testbed::planning::PlannerOptions options;
    options.type = testbed::planning::PlannerType::kRrtConnect;
    options.motion_resolution_rad = kResolutionRad;
    options.seed = seed++;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = testbed::planning::PlanJointPath(task.q_start, task.q_goal, task.q_min,
                                                    task.q_max, valid, options);
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    solved += r.solved();
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["median_ms"] = Median(times);
  state.counters["success_rate"] = static_cast<double>(solved) / static_cast<double>(times.size());
}
BENCHMARK(BM_PipelineRrtConnect)->Iterations(200)->Unit(benchmark::kMillisecond);

void BM_BareOmplRrtConnect(benchmark::State& state) {
  testbed::planning::InitOmplOnce();
  std::vector<double> times;
  int solved = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto ss = BareSetup();
    ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
    // A non-threaded time condition: Planner::solve(double ≥ 1 s) would start
    // a timer thread per call, which is OMPL overhead, not the planner's.
    const ob::PlannerStatus status = ss->solve(ob::timedPlannerTerminationCondition(60.0));
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    solved += status == ob::PlannerStatus::EXACT_SOLUTION;
  }
  state.counters["median_ms"] = Median(times);
  state.counters["success_rate"] = static_cast<double>(solved) / static_cast<double>(times.size());
}
BENCHMARK(BM_BareOmplRrtConnect)->Iterations(200)->Unit(benchmark::kMillisecond);

// Post-processing cost on top of planning (shortcut + Bézier + timing).
void BM_PostProcessing(benchmark::State& state) {
  SeedTask& task = Task();
  testbed::planning::CollisionWorld* world = task.world.get();
  const testbed::planning::StateValidityFn valid = [world](const Eigen::VectorXd& q) {
    return world->IsCollisionFree(q);
  };
  testbed::planning::PlannerOptions options;
  const auto plan = testbed::planning::PlanJointPath(task.q_start, task.q_goal, task.q_min,
                                                     task.q_max, valid, options);
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const auto shortcut = testbed::planning::ShortcutPath(plan.path, valid, rng);
    const auto smooth = testbed::planning::BezierSmooth(shortcut, valid);
    benchmark::DoNotOptimize(smooth.data());
  }
}
BENCHMARK(BM_PostProcessing)->Unit(benchmark::kMillisecond);

// OMPL's own benchmark tool: RRT (the seed's), RRTConnect, RRT*, 50 runs
// each, 2 s per run (RRT* always uses all of it: it optimises until the
// limit), written to planner_benchmark.log.
void BM_OmplBenchmarkLog(benchmark::State& state) {
  testbed::planning::InitOmplOnce();
  for (auto _ : state) {
    auto ss = BareSetup();
    ompl::tools::Benchmark bench(*ss, "seed001_panda_sphere");
    bench.addPlanner(std::make_shared<og::RRT>(ss->getSpaceInformation()));
    bench.addPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
    bench.addPlanner(std::make_shared<og::RRTstar>(ss->getSpaceInformation()));
    ompl::tools::Benchmark::Request request;
    request.maxTime = 2.0;
    request.maxMem = 4096.0;
    request.runCount = 50;
    request.displayProgress = false;
    bench.benchmark(request);
    bench.saveResultsToFile("planner_benchmark.log");
    for (const auto& planner : bench.getRecordedExperimentData().planners) {
      std::vector<double> times;
      int solved = 0;
      for (const auto& run : planner.runs) {
        const auto t = run.find("time REAL");
        if (t != run.end()) times.push_back(1e3 * std::atof(t->second.c_str()));
        const auto s = run.find("solved BOOLEAN");
        if (s != run.end()) solved += s->second == "1";
        // RRT* keeps optimising: "solved" counts its exact solutions.
      }
      std::string name = planner.name.substr(planner.name.find('_') + 1);
      state.counters[name + "_median_ms"] = Median(times);
      state.counters[name + "_success"] =
          static_cast<double>(solved) / static_cast<double>(planner.runs.size());
    }
  }
}
BENCHMARK(BM_OmplBenchmarkLog)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
