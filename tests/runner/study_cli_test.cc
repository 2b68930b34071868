// Studies through the CLI: sweeps × Monte Carlo, -j, --trial, --shard and
// merge give the same bytes as one serial process; bad study input exits 2
// with one message; every expectation gets a verdict row.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using testbed::testing::CommandResult;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const char* const kOutputs[] = {"report.json", "trials.csv", "summary.csv"};

// One serial run of the small study, shared by the tests that compare with it.
class StudyCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    serial_ = new fs::path(FreshTempDir("study_serial"));
    const CommandResult r = RunCli("run --no-render -j 1 --out " + serial_->string() + " " +
                                   RunnerData("study_small.yaml"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*serial_);
    delete serial_;
  }
  static fs::path* serial_;
};

fs::path* StudyCliTest::serial_ = nullptr;

TEST_F(StudyCliTest, TrialsAndSummaryHaveOneRowPerTrialAndPoint) {
  const std::vector<std::string> trials = Lines(ReadTextFile(*serial_ / "trials.csv"));
  ASSERT_EQ(trials.size(), 1u + 2 * 3);  // header, 2 points × 3 trials
  EXPECT_EQ(
      trials[0].rfind("point,steps.calibration.poses,trial,seed,status,failure,calibration.", 0),
      0u)
      << trials[0];
  EXPECT_EQ(trials[1].rfind("0,15,0,", 0), 0u) << trials[1];
  EXPECT_EQ(trials[6].rfind("1,20,2,", 0), 0u) << trials[6];
  const std::vector<std::string> summary = Lines(ReadTextFile(*serial_ / "summary.csv"));
  ASSERT_EQ(summary.size(), 1u + 2);
  EXPECT_NE(summary[0].find("calibration.position_rms_after_true_mm.p95"), std::string::npos);
  EXPECT_NE(summary[0].find("calibration.pooled_rms_ratio_random_vs_optimal_ci95_low"),
            std::string::npos);
  EXPECT_EQ(summary[2].rfind("1,20,3,", 0), 0u) << summary[2];
  // Common random numbers: trial k has the same seed at every point.
  EXPECT_EQ(trials[1].substr(7, 12), trials[4].substr(7, 12));
  const std::string report = ReadTextFile(*serial_ / "report.json");
  EXPECT_NE(report.find("\"points\": ["), std::string::npos);
  EXPECT_NE(report.find("\"steps.calibration.poses\": \"20\""), std::string::npos);
}

TEST_F(StudyCliTest, TwoThreadsGiveTheSameBytesAsOne) {
  const fs::path out = FreshTempDir("study_j2");
  const CommandResult r =
      RunCli("run --no-render -j 2 --out " + out.string() + " " + RunnerData("study_small.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : kOutputs) EXPECT_EQ(ReadTextFile(out / f), ReadTextFile(*serial_ / f)) << f;
  fs::remove_all(out);
}

TEST_F(StudyCliTest, QuietPrintsVerdictsAndExpectationsOnlyAndWritesTheSameFiles) {
  const fs::path out = FreshTempDir("study_quiet");
  const CommandResult r = RunCli("run --no-render -j 1 --quiet --out " + out.string() + " " +
                                 RunnerData("study_small.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : kOutputs) EXPECT_EQ(ReadTextFile(out / f), ReadTextFile(*serial_ / f)) << f;
  // The scenario line, per point a verdict, a header and the 2 expectation
  // rows, the report's path and the timing: 11 lines, no other metric.
  EXPECT_EQ(Lines(r.output).size(), 11u) << r.output;
  EXPECT_NE(r.output.find("calibration.efficiency"), std::string::npos);
  EXPECT_EQ(r.output.find("calibration.position_rms_before_mm"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("calibrated model"), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST_F(StudyCliTest, ShardsMergeIntoTheSameBytes) {
  const fs::path root = FreshTempDir("study_shards");
  std::string dirs;
  for (int i = 0; i < 4; ++i) {
    const fs::path dir = root / ("shard_" + std::to_string(i));
    const CommandResult r =
        RunCli("run --no-render -j 1 --shard " + std::to_string(i) + "/4 --out " + dir.string() +
               " " + RunnerData("study_small.yaml"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "partial.json"));
    EXPECT_FALSE(fs::exists(dir / "report.json"));
    dirs += " " + dir.string();
  }
  const CommandResult merged = RunCli("merge --out " + (root / "merged").string() + " --junit " +
                                      (root / "junit.xml").string() + dirs);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  for (const char* f : kOutputs) {
    EXPECT_EQ(ReadTextFile(root / "merged" / f), ReadTextFile(*serial_ / f)) << f;
  }
  // The first trial's calibrated model and readings come along (from shard 0), and the
  // JUnit file has a case per expectation of each point.
  const fs::path model = fs::path("models") / "calibration_panda.yaml";
  ASSERT_TRUE(fs::exists(*serial_ / model));
  EXPECT_EQ(ReadTextFile(root / "merged" / model), ReadTextFile(*serial_ / model));
  const fs::path readings = fs::path("readings") / "calibration.csv";
  ASSERT_TRUE(fs::exists(*serial_ / readings));
  EXPECT_EQ(ReadTextFile(root / "merged" / readings), ReadTextFile(*serial_ / readings));
  const std::string junit = ReadTextFile(root / "junit.xml");
  size_t cases = 0;
  for (size_t at = junit.find("<testcase"); at != std::string::npos;
       at = junit.find("<testcase", at + 1))
    ++cases;
  EXPECT_EQ(cases, 4u) << junit;
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;

  // Shards missing: refused, each named with the command that reruns it;
  // an empty folder given (a shard that failed) is where its rerun goes.
  const fs::path failed = root / "failed" / "shard_1";
  fs::create_directories(failed);
  const CommandResult missing = RunCli("merge --out " + (root / "m2").string() + " --junit " +
                                       (root / "junit_missing.xml").string() + " " +
                                       (root / "shard_0").string() + " " + failed.string());
  EXPECT_NE(ReadTextFile(root / "junit_missing.xml").find("<error message=\"merge: 3 of 4 shards"),
            std::string::npos);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("3 of 4 shards did not finish: 1/4 (" + failed.string() +
                                " has no partial.json), 2/4, 3/4. Rerun each"),
            std::string::npos)
      << missing.output;
  const std::string rerun_prefix = "\n  testbed run ";
  const size_t rerun = missing.output.find(rerun_prefix);
  ASSERT_NE(rerun, std::string::npos) << missing.output;
  const std::string rerun_args =
      missing.output.substr(rerun + rerun_prefix.size() - 4, missing.output.find('\n', rerun + 1) -
                                                                 (rerun + rerun_prefix.size() - 4));
  EXPECT_NE(rerun_args.find("--shard 1/4 --out " + failed.string()), std::string::npos)
      << rerun_args;
  ASSERT_EQ(RunCli(rerun_args).exit_code, 0) << rerun_args;
  EXPECT_EQ(ReadTextFile(failed / "partial.json"), ReadTextFile(root / "shard_1" / "partial.json"));
  EXPECT_NE(missing.output.find("--shard 3/4 --out " + (root / "shard_3").string()),
            std::string::npos)
      << missing.output;
  const CommandResult twice =
      RunCli("merge --out " + (root / "m3").string() + dirs + " " + (root / "shard_2").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.output.find("shard 2 is given twice"), std::string::npos) << twice.output;

  // A shard of another seed: refused.
  const fs::path other = root / "other_seed";
  ASSERT_EQ(RunCli("run --no-render --seed 6 --shard 3/4 --out " + other.string() + " " +
                   RunnerData("study_small.yaml"))
                .exit_code,
            0);
  const std::string mixed = (root / "shard_0").string() + " " + (root / "shard_1").string() + " " +
                            (root / "shard_2").string() + " " + other.string();
  const CommandResult wrong = RunCli("merge --out " + (root / "m4").string() + " " + mixed);
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.output.find("is not a part of the same run"), std::string::npos) << wrong.output;

  // A shard of another scenario: refused.
  const fs::path tiny = root / "other_scenario";
  ASSERT_EQ(RunCli("run --no-render --trials 4 --shard 3/4 --out " + tiny.string() + " " +
                   RunnerData("valid_panda.yaml"))
                .exit_code,
            0);
  const CommandResult foreign =
      RunCli("merge --out " + (root / "m5").string() + " " + (root / "shard_0").string() + " " +
             (root / "shard_1").string() + " " + (root / "shard_2").string() + " " + tiny.string());
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.output.find("(scenario tiny_panda, seed 42"), std::string::npos)
      << foreign.output;
  fs::remove_all(root);
}

TEST_F(StudyCliTest, OneTrialRerunAloneReproducesItsRow) {
  const std::vector<std::string> rows = Lines(ReadTextFile(*serial_ / "trials.csv"));
  const fs::path out = FreshTempDir("study_rerun");
  const CommandResult r = RunCli("run --no-render --trial 2 --point 1 --out " + out.string() + " " +
                                 RunnerData("study_small.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> rerun = Lines(ReadTextFile(out / "trials.csv"));
  ASSERT_EQ(rerun.size(), 2u);
  EXPECT_EQ(rerun[0], rows[0]);
  EXPECT_EQ(rerun[1], rows[6]);  // point 1, trial 2
  // With its own series (the first trial's are the full run's), report and
  // page: the trial's own metrics and seed, no expectation judged.
  EXPECT_TRUE(fs::is_regular_file(out / "series" / "calibration_identification_readings.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "index.html"));
  const std::string report = ReadTextFile(out / "report.json");
  EXPECT_NE(report.find("\"rerun_of\": {\n    \"point\": 1,\n    \"trial\": 2\n  }"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("\"seed\": " + rows[6].substr(7, rows[6].find(',', 7) - 7) + ","),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("\"expectations\": []"), std::string::npos);
  EXPECT_NE(report.find("\"calibration.position_rms_after_mm\": "), std::string::npos);
  const fs::path first = FreshTempDir("study_rerun_first");
  ASSERT_EQ(RunCli("run --no-render --trial 0 --point 0 --out " + first.string() + " " +
                   RunnerData("study_small.yaml"))
                .exit_code,
            0);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(*serial_ / "series")) {
    EXPECT_EQ(ReadTextFile(first / "series" / entry.path().filename()), ReadTextFile(entry.path()))
        << entry.path().filename();
    ++compared;
  }
  EXPECT_GT(compared, 0);
  fs::remove_all(first);

  // Which point, when there are several, must be said.
  const CommandResult no_point = RunCli("run --no-render --trial 2 --out " + out.string() + " " +
                                        RunnerData("study_small.yaml"));
  EXPECT_EQ(no_point.exit_code, 2);
  EXPECT_NE(no_point.output.find("--point P"), std::string::npos) << no_point.output;
  const CommandResult out_of_range = RunCli("run --no-render --trial 3 --point 0 --out " +
                                            out.string() + " " + RunnerData("study_small.yaml"));
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_NE(out_of_range.output.find("--trial 3: the study has trials 0..2"), std::string::npos)
      << out_of_range.output;
  fs::remove_all(out);
}

struct BadStudyCase {
  const char* args;
  const char* expected_message;  // must appear verbatim
};

class BadStudyInputTest : public ::testing::TestWithParam<BadStudyCase> {};

TEST_P(BadStudyInputTest, ExitsTwoWithOneMessage) {
  const fs::path out = FreshTempDir("study_bad");
  const CommandResult r = RunCli(std::string("run --no-render --out ") + out.string() + " " +
                                 GetParam().args + " " + RunnerData("study_small.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected_message), std::string::npos) << r.output;
  EXPECT_EQ(Lines(r.output).size(), 1u) << r.output;
  EXPECT_FALSE(fs::exists(out / "report.json"));
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadStudyInputTest,
    ::testing::Values(
        BadStudyCase{"--sweep steps.calibration.posess=10,20",
                     "error: sweep steps.calibration.posess=10: steps[0].posess: unknown key"},
        BadStudyCase{"--sweep steps.calibration.poses=10,many",
                     "error: sweep steps.calibration.poses=many: steps[0].poses: expected an "
                     "integer"},
        BadStudyCase{"--sweep steps.calibration=1,2",
                     "a sweep value here replaces a map: it must be a map"},
        BadStudyCase{"--sweep 'steps.calibration.poses=[10, 20'",
                     "--sweep steps.calibration.poses=[10, 20: the list of values is not valid "
                     "YAML"},
        BadStudyCase{"--sweep 'steps.calibration.poses=[]'",
                     "expected a non-empty YAML list of values"},
        BadStudyCase{"--sweep steps.calibration.poses", "expected key.path=v1,v2"},
        BadStudyCase{"--shard 4/4", "--shard 4/4: the shard index must be in 0..3"},
        BadStudyCase{"--shard 1of4", "--shard 1of4: expected i/N"}));

// A sweep value may be any YAML value: here a position, as a --sweep list
// and in the scenario's sweep: block; a scalar cannot replace it.
TEST(StudyBlockTest, ASweepValueMayBeAList) {
  const std::string goals = "[[0.45, -0.25, 0.5], [0.4, -0.3, 0.45]]";
  const std::string common =
      " --no-render --trials 1 --set steps.plan.planner=rrt_connect "
      "--set steps.plan.max_validity_checks=100000 ";
  const fs::path out = FreshTempDir("study_list_sweep");
  const CommandResult r =
      RunCli("run" + common + "--sweep 'steps.plan.goal_m=" + goals + "' --out " + out.string() +
             " " + RunnerData("plan_budget_study.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> rows = Lines(ReadTextFile(out / "trials.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("0,\"[0.45, -0.25, 0.5]\",0,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("1,\"[0.4, -0.3, 0.45]\",0,", 0), 0u) << rows[2];
  // The same grid from the scenario's own sweep: block gives the same bytes.
  const fs::path block = FreshTempDir("study_list_sweep_block");
  const CommandResult b =
      RunCli("run" + common + "--set 'sweep={steps.plan.goal_m: " + goals + "}' --out " +
             block.string() + " " + RunnerData("plan_budget_study.yaml"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(ReadTextFile(block / "trials.csv"), ReadTextFile(out / "trials.csv"));
  const CommandResult scalar = RunCli("run" + common + "--sweep steps.plan.goal_m=1,2 --out " +
                                      out.string() + " " + RunnerData("plan_budget_study.yaml"));
  EXPECT_EQ(scalar.exit_code, 2);
  EXPECT_NE(scalar.output.find("steps[0].goal_m: a sweep value here replaces a list: it must be a "
                               "list"),
            std::string::npos)
      << scalar.output;
  fs::remove_all(out);
  fs::remove_all(block);
}

TEST(StudyBlockTest, ASweepEntryMustListItsValues) {
  const CommandResult r = RunCli("validate " + RunnerData("sweep_not_a_list.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sweep_not_a_list.yaml:4:28: sweep.steps.calibration.poses: expected a "
                          "non-empty list of values"),
            std::string::npos)
      << r.output;
}

// A scenario without monte_carlo, run with --trials: its plain metric names
// are judged on the mean, and each gets its verdict row.
TEST(StudyVerdictTest, PlainMetricUnderTrialsGetsAVerdictRow) {
  const fs::path out = FreshTempDir("study_verdict");
  const CommandResult r = RunCli("run --no-render --trials 2 --out " + out.string() + " " +
                                 RunnerData("verdict_under_trials.yaml"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAILED"), std::string::npos);
  EXPECT_NE(r.output.find("track.joint_rms_rad.mean"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("MISSED"), std::string::npos) << r.output;
  EXPECT_NE(ReadTextFile(out / "report.json").find("\"judged_on\": \"track.joint_rms_rad.mean\""),
            std::string::npos);
  fs::remove_all(out);
}

// --trials 1 on a Monte Carlo scenario stays a Monte Carlo run: its summary
// expectations get values.
TEST(StudyVerdictTest, OneTrialOfAMonteCarloScenarioKeepsItsSummaries) {
  const fs::path out = FreshTempDir("study_one_trial");
  const CommandResult r = RunCli(
      "run --no-render --trials 1 --sweep steps.calibration.poses=20 "
      "--out " +
      out.string() + " " + RunnerData("study_small.yaml"));
  EXPECT_LE(r.exit_code, 1) << r.output;
  const std::string report = ReadTextFile(out / "report.json");
  EXPECT_EQ(report.find("\"value\": null"), std::string::npos) << report;
  EXPECT_NE(report.find("\"calibration.efficiency\""), std::string::npos);
  EXPECT_NE(report.find("\"calibration.position_rms_after_mm.p95\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
