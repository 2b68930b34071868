// A study over planners writes OMPL's benchmark log beside its report (one
// planner entry per sweep point, one run per trial, with the planning time,
// outcome, validity checks and path lengths), and the wall-clock failsafe
// is an error of the run, never a data point.

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using testbed::testing::BundledScenario;
using testbed::testing::CommandResult;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;

TEST(PlannerBenchmarkTest, AStudyOverPlannersWritesOmplsBenchmarkLog) {
  const fs::path out = FreshTempDir("planner_benchmark");
  const CommandResult r = RunCli(
      "run --no-render -q --trials 3 --sweep steps.plan.planner=rrt_connect,biest --set "
      "steps.plan.max_validity_checks=2000 --out " +
      out.string() + " " + BundledScenario("panda_benchmark_shelf.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream log(ReadTextFile(out / "planner_benchmark.log"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(log, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 20u);
  EXPECT_EQ(lines[0], "OMPL version 1.5.2");
  EXPECT_EQ(lines[1], "Experiment panda_benchmark_shelf");
  // Two planners, each with its five properties and three runs.
  std::vector<size_t> planners;
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i] == "rrt_connect" || lines[i] == "biest") planners.push_back(i);
  ASSERT_EQ(planners.size(), 2u);
  EXPECT_NE(std::find(lines.begin(), lines.end(), "2 planners"), lines.end());
  const nlohmann::json report = nlohmann::json::parse(ReadTextFile(out / "report.json"));
  for (size_t p = 0; p < planners.size(); ++p) {
    const size_t at = planners[p];
    EXPECT_EQ(lines[at + 2], "5 properties for each run") << lines[at];
    EXPECT_EQ(lines[at + 3], "simplified solution length REAL");
    EXPECT_EQ(lines[at + 7], "validity checks INTEGER");
    EXPECT_EQ(lines[at + 8], "3 runs");
    int solved = 0;
    for (int k = 1; k <= 3; ++k) {
      // "<simplified>; <length>; <solved>; <time>; <checks>; ", lengths empty when unsolved.
      const std::string& run = lines[at + 8 + static_cast<size_t>(k)];
      EXPECT_EQ(std::count(run.begin(), run.end(), ';'), 5) << run;
      const bool ok = run.find("; 1; ") != std::string::npos;
      EXPECT_EQ(run.rfind("; ; 0; ", 0) == 0, !ok) << run;
      solved += ok ? 1 : 0;
    }
    EXPECT_EQ(lines[at + 12], ".");
    // The report's success rate of that point is the log's share of solved runs.
    EXPECT_DOUBLE_EQ(report["points"][p]["metrics"]["plan.success_rate"].get<double>(),
                     solved / 3.0)
        << lines[at];
  }
  fs::remove_all(out);
}

TEST(PlannerBenchmarkTest, TheWallClockFailsafeIsAnErrorNotAFailedTrial) {
  // RRT needs about a second on the bookshelf before it gives up; with a
  // failsafe of 0.1 s the wall clock ends it, which no seed could reproduce.
  const fs::path out = FreshTempDir("planner_failsafe");
  const CommandResult r = RunCli(
      "run --no-render -q --trials 2 --sweep steps.plan.planner=rrt --set "
      "steps.plan.failsafe_time_s=0.1 --set steps.plan.max_validity_checks=100000000 --out " +
      out.string() + " " + BundledScenario("panda_benchmark_bookshelf.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hit the failsafe time limit of 0.1 s"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "report.json"));
  fs::remove_all(out);
}

}  // namespace
