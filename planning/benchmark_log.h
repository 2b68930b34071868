#pragma once
// A planner benchmark as OMPL's benchmark log (the text that
// ompl_benchmark_statistics.py turns into the SQLite database Planner Arena
// plots), written by OMPL's own ompl::tools::Benchmark from runs the testbed
// made itself: a scenario study over planners (DIR/planner_benchmark.log).

#include <string>
#include <vector>

namespace testbed::planning {

struct BenchmarkRun {
  double time_s = 0.0;  ///< planning time, wall clock
  bool solved = false;
  long validity_checks = 0;
  double length = 0.0;             ///< the planner's path length (rad); solved runs
  double simplified_length = 0.0;  ///< after shortcutting and smoothing (rad); solved runs
};

struct PlannerRuns {
  std::string name;  ///< the planner (and any other swept values)
  std::vector<BenchmarkRun> runs;
};

struct BenchmarkLog {
  std::string experiment;  ///< the scenario's name
  std::string setup;       ///< free text: the problem (robot, start, goal, obstacles)
  unsigned int seed = 0;
  double total_s = 0.0;   ///< the study's wall-clock time
  double max_time_s = 0;  ///< the failsafe time limit of one run
  std::vector<PlannerRuns> planners;
};

/// `log` in OMPL's benchmark log format.
std::string OmplBenchmarkLogText(const BenchmarkLog& log);

}  // namespace testbed::planning
