// Failures as data: a trial whose step fails on its draw (here a planner
// that runs out of its validity-check budget) is recorded with its status
// and reason in trials.csv and report.json, counts in <step>.success_rate,
// and the study is judged by its expectations; --fail-fast stops instead; a
// single run still stops with exit 2; shards carry failures through merge;
// trials.csv's 64-bit seeds rerun a trial with --seed.

#include <cctype>
#include <filesystem>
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

std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream fs_in(line);
    for (std::string f; std::getline(fs_in, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class FailuresAsDataTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(FreshTempDir("failures_as_data"));
    run_ = new CommandResult(RunCli("run --no-render -j 2 --out " + out_->string() + " " +
                                    RunnerData("plan_budget_study.yaml")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete out_;
    delete run_;
  }
  static fs::path* out_;
  static CommandResult* run_;
};

fs::path* FailuresAsDataTest::out_ = nullptr;
CommandResult* FailuresAsDataTest::run_ = nullptr;

TEST_F(FailuresAsDataTest, FailedTrialsAreRowsAndTheStudyIsJudgedByItsExpectation) {
  // 3 of 6 trials find no path within 300 validity checks: the declared
  // bound (success rate ≥ 0.3) is met, so the study passes.
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const auto rows = CsvRows(ReadTextFile(*out_ / "trials.csv"));
  ASSERT_EQ(rows.size(), 7u);
  const size_t status = Column(rows[0], "status");
  const size_t failure = Column(rows[0], "failure");
  const size_t checks = Column(rows[0], "plan.validity_checks");
  int failed = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][status] == "failed") {
      ++failed;
      EXPECT_EQ(rows[r][failure],
                "plan: no path found: biest found no path to the goal within 300 validity checks");
      EXPECT_EQ(rows[r][checks], "") << "a failed step has no metrics";
    } else {
      EXPECT_EQ(rows[r][status], "ok");
      EXPECT_EQ(rows[r][failure], "");
      EXPECT_NE(rows[r][checks], "");
    }
  }
  EXPECT_EQ(failed, 3);
  const std::string report = ReadTextFile(*out_ / "report.json");
  EXPECT_NE(report.find("\"plan.success_rate\": 0.5"), std::string::npos) << report;
  // Its 95 % Wilson interval for 3 of 6: [0.1876, 0.8124].
  EXPECT_NE(report.find("\"plan.success_rate_ci95_low\": 0.1876"), std::string::npos) << report;
  EXPECT_NE(report.find("\"plan.success_rate_ci95_high\": 0.8123"), std::string::npos) << report;
  EXPECT_NE(report.find("\"failures\": ["), std::string::npos);
  EXPECT_NE(report.find("\"step\": \"plan\""), std::string::npos);
  EXPECT_NE(run_->output.find("3 trial(s) failed; the first: point 0, trial 1"), std::string::npos)
      << run_->output;
}

TEST_F(FailuresAsDataTest, AFailureNobodyDeclaredAcceptableFailsTheStudy) {
  // Without an expectation on the success rate, the failures fail the study
  // (exit 1, with its report): the bound `plan.success_rate >= 1` is added.
  // A declared bound of 1 does the same.
  for (const std::string set :
       {"expect.plan.success_rate=null", "expect.plan.success_rate.min=1"}) {
    const fs::path out = FreshTempDir("failures_undeclared");
    const CommandResult r = RunCli("run --no-render -j 2 --out " + out.string() + " " +
                                   RunnerData("plan_budget_study.yaml") + " --set " + set);
    EXPECT_EQ(r.exit_code, 1) << set << "\n" << r.output;
    EXPECT_NE(r.output.find("plan.success_rate                              0.5  >= 1"),
              std::string::npos)
        << r.output;
    EXPECT_NE(ReadTextFile(out / "report.json").find("\"metric\": \"plan.success_rate\""),
              std::string::npos);
    fs::remove_all(out);
  }
}

TEST_F(FailuresAsDataTest, ABoundOnTheRatesIntervalDeclaresFailuresAcceptable) {
  const fs::path out = FreshTempDir("failures_interval");
  const CommandResult r = RunCli(
      "run --no-render -q --out " + out.string() + " " + RunnerData("plan_budget_study.yaml") +
      " --set expect.plan.success_rate=null --set expect.plan.success_rate_ci95_high.min=0.6");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find(">= 1 "), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST_F(FailuresAsDataTest, ABoundOnAStepThatNeverCompletedIsNotApplicableWhereFailuresAreData) {
  // One validity check: no trial plans. With failures declared acceptable,
  // the bound on the plan's length has nothing to judge (n/a, passed);
  // without that declaration it is missed, as is the undeclared failure.
  const std::string run = "run --no-render -q " + RunnerData("plan_budget_study.yaml") +
                          " --set steps.plan.max_validity_checks=1"
                          " --set expect.plan.path_length_final_rad.mean.max=100";
  const fs::path out = FreshTempDir("failures_never");
  const CommandResult accepted =
      RunCli(run + " --set expect.plan.success_rate.min=0 --out " + out.string());
  EXPECT_EQ(accepted.exit_code, 0) << accepted.output;
  EXPECT_NE(accepted.output.find("n/a (its step completed in no trial)"), std::string::npos)
      << accepted.output;
  EXPECT_NE(ReadTextFile(out / "report.json").find("\"not_applicable\": true"), std::string::npos);
  const CommandResult undeclared =
      RunCli(run + " --set expect.plan.success_rate=null --out " + out.string());
  EXPECT_EQ(undeclared.exit_code, 1) << undeclared.output;
  EXPECT_NE(undeclared.output.find("MISSED (not produced)"), std::string::npos)
      << undeclared.output;
  fs::remove_all(out);
}

TEST_F(FailuresAsDataTest, FailFastStopsAtTheFirstFailureAndWritesNothing) {
  const fs::path out = FreshTempDir("failures_fail_fast");
  const CommandResult r = RunCli("run --no-render --fail-fast --out " + out.string() + " " +
                                 RunnerData("plan_budget_study.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no path found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "report.json"));
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
  fs::remove_all(out);
}

TEST_F(FailuresAsDataTest, ATrialSeedRerunsThatTrialAsASingleRun) {
  const auto rows = CsvRows(ReadTextFile(*out_ / "trials.csv"));
  const size_t seed = Column(rows[0], "seed");
  const size_t status = Column(rows[0], "status");
  const size_t checks = Column(rows[0], "plan.validity_checks");
  bool ran_ok = false, ran_failed = false;
  for (size_t r = 1; r < rows.size(); ++r) {
    const bool ok = rows[r][status] == "ok";
    if ((ok && ran_ok) || (!ok && ran_failed)) continue;
    const fs::path out = FreshTempDir("failures_rerun");
    // A single run (not a one-trial Monte Carlo, whose trial seed would be
    // drawn from S) with the trial's seed.
    const CommandResult rerun =
        RunCli("run --no-render --set monte_carlo.trials=1 --seed " + rows[r][seed] + " --out " +
               out.string() + " " + RunnerData("plan_budget_study.yaml"));
    if (ok) {
      // The same draw: the same number of validity checks, to the digit.
      ran_ok = true;
      ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
      const std::string report = ReadTextFile(out / "report.json");
      const std::string field = "\"plan.validity_checks\": " + rows[r][checks];
      const size_t at = report.find(field);
      ASSERT_NE(at, std::string::npos) << rows[r][checks] << "\n" << report;
      EXPECT_FALSE(std::isdigit(static_cast<unsigned char>(report[at + field.size()])));
    } else {
      // A single run that cannot complete stops, as it always did.
      ran_failed = true;
      EXPECT_EQ(rerun.exit_code, 2) << rerun.output;
      EXPECT_NE(rerun.output.find("within 300 validity checks"), std::string::npos) << rerun.output;
    }
    fs::remove_all(out);
  }
  EXPECT_TRUE(ran_ok && ran_failed);
}

TEST_F(FailuresAsDataTest, ShardsCarryFailuresThroughTheMerge) {
  const fs::path root = FreshTempDir("failures_shards");
  std::vector<std::string> dirs;
  for (const std::string shard : {"0", "1"}) {
    dirs.push_back((root / ("shard_" + shard)).string());
    ASSERT_EQ(RunCli("run --no-render --shard " + shard + "/2 --out " + dirs.back() + " " +
                     RunnerData("plan_budget_study.yaml"))
                  .exit_code,
              0);
  }
  const CommandResult merged =
      RunCli("merge --out " + (root / "merged").string() + " " + dirs[0] + " " + dirs[1]);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  for (const char* f : {"report.json", "trials.csv", "summary.csv"}) {
    EXPECT_EQ(ReadTextFile(root / "merged" / f), ReadTextFile(*out_ / f)) << f;
  }
  fs::remove_all(root);
}

}  // namespace
