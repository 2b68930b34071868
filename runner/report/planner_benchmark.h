#pragma once
// A study's planning steps as OMPL's benchmark log (DIR/planner_benchmark.log,
// for Planner Arena): one "planner" per sweep point and plan step, named by
// the planner and the point's other values, one run per trial with its
// planning time, outcome, validity checks and path lengths. Times vary with
// the machine, so the log stands beside report.json, never in it.

#include <optional>
#include <vector>

#include "planning/benchmark_log.h"
#include "runner/run/study.h"
#include "runner/run/study_runner.h"

namespace testbed::runner {

/// The log of a study of more than one trial whose scenario plans
/// (plan_joint_path); nullopt otherwise, or when no trial recorded a
/// planning time (a merged study).
std::optional<planning::BenchmarkLog> PlannerBenchmarkOf(const Study& study,
                                                         const std::vector<TrialResult>& results,
                                                         double total_s);

}  // namespace testbed::runner
