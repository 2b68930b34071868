// The testbed in someone else's CI: --junit (a case per expectation, one per
// scenario that could not run), --keep-going, the end-of-run summary and
// DIR/summary.json, duplicate scenario names, and `testbed compare`.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "runner/report/baseline_compare.h"
#include "runner/report/provenance.h"
#include "runner/report/junit.h"
#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::runner::CompareOptions;
using testbed::runner::CompareRunDirs;
using testbed::runner::Comparison;
using testbed::runner::MetricChange;
using testbed::testing::CommandResult;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

void WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CiOutputs, KeepGoingRunsEveryGoodFileAndJUnitHasACasePerExpectation) {
  const fs::path out = FreshTempDir("ci_keep_going");
  const fs::path junit = out / "junit" / "results.xml";
  const CommandResult r =
      RunCli("run --no-render --keep-going --junit " + junit.string() + " --out " + out.string() +
             " " + RunnerData("valid_panda.yaml") + " " + RunnerData("unknown_key.yaml") + " " +
             RunnerData("missed_bound.yaml"));
  // A file that could not load makes the run's status 2 even though the
  // others ran.
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(out / "tiny_panda" / "report.json"));
  EXPECT_TRUE(fs::exists(out / "tiny_panda_missed" / "report.json"));
  EXPECT_NE(r.output.find("run summary (3 scenario files)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 passed, 1 failed, 1 could not run"), std::string::npos) << r.output;

  const std::string xml = ReadTextFile(junit);
  EXPECT_NE(xml.find("<testsuites name=\"testbed\" tests=\"3\" failures=\"1\" errors=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(
      xml.find("<testcase classname=\"tiny_panda\" name=\"track.joint_rms_rad &lt;= 0.05\"/>"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"track.joint_rms_rad &lt;= 1e-12\">\n      <failure message=\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(Count(xml, "<error message="), 1u);
  EXPECT_NE(xml.find("unknown key"), std::string::npos) << xml;

  const auto summary = nlohmann::json::parse(ReadTextFile(out / "summary.json"));
  ASSERT_EQ(summary["scenarios"].size(), 3u);
  EXPECT_EQ(summary["scenarios"][0]["verdict"], "passed");
  EXPECT_EQ(summary["scenarios"][1]["verdict"], "ERROR");
  EXPECT_EQ(summary["scenarios"][2]["verdict"], "FAILED");
  EXPECT_EQ(summary["scenarios"][2]["missed"][0], "track.joint_rms_rad");
  EXPECT_FALSE(summary["passed"].get<bool>());
  fs::remove_all(out);
}

TEST(CiOutputs, WithoutKeepGoingABadFileStopsTheRunAndJUnitSaysWhatDidNotRun) {
  const fs::path out = FreshTempDir("ci_stop");
  const fs::path junit = out / "results.xml";
  const CommandResult r =
      RunCli("run --no-render --junit " + junit.string() + " --out " + out.string() + " " +
             RunnerData("valid_panda.yaml") + " " + RunnerData("unknown_key.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out / "tiny_panda" / "report.json"));
  const std::string xml = ReadTextFile(junit);
  EXPECT_EQ(Count(xml, "<error message="), 2u) << xml;
  EXPECT_NE(xml.find("not run: another file could not be loaded"), std::string::npos) << xml;
  fs::remove_all(out);
}

TEST(CiOutputs, TwoScenariosWithOneNameAreRefusedBeforeEitherRuns) {
  const fs::path out = FreshTempDir("ci_duplicate");
  // verdict_under_trials.yaml extends valid_panda.yaml and keeps its name.
  const std::string files =
      RunnerData("valid_panda.yaml") + " " + RunnerData("verdict_under_trials.yaml");
  const CommandResult run = RunCli("run --no-render --out " + out.string() + " " + files);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("the scenario name 'tiny_panda' is also the name of"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "tiny_panda" / "report.json"));
  const CommandResult validate = RunCli("validate " + files);
  EXPECT_EQ(validate.exit_code, 2) << validate.output;
  EXPECT_NE(validate.output.find("is also the name of"), std::string::npos) << validate.output;
  fs::remove_all(out);
}

TEST(CiOutputs, ARunRemovesTheFramesOfAnEarlierRunEvenWithoutRendering) {
  const fs::path out = FreshTempDir("ci_frames");
  WriteFile(out / "frames" / "frame_00000.png", "stale");
  const CommandResult r =
      RunCli("run --no-render --out " + out.string() + " " + RunnerData("valid_panda.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "frames"));
  fs::remove_all(out);
}

TEST(JUnit, EscapesWhatXmlCannotHoldVerbatim) {
  const std::string xml = testbed::runner::JUnitXml(
      {testbed::runner::SuiteForError("a<b", "f&\"g'.yaml", "bad\x01 <input>")});
  EXPECT_NE(xml.find("name=\"a&lt;b\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("file=\"f&amp;&quot;g&apos;.yaml\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"bad? &lt;input&gt;\""), std::string::npos) << xml;
}

// Two report.json files that differ in chosen metrics.
class CompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = FreshTempDir("ci_compare");
    WriteReport(root_ / "old", 1.0, 5.0, 3.0);
  }
  void TearDown() override { fs::remove_all(root_); }

  // error_mm has `max` (lower is better), coverage a `min` (higher is
  // better), count no expectation (any change is a regression).
  static void WriteReport(const fs::path& dir, double error_mm, double coverage, double count,
                          bool with_count = true) {
    nlohmann::ordered_json j;
    j["scenario"] = "s";
    j["metrics"] = {{"a.error_mm", error_mm}, {"a.coverage", coverage}};
    if (with_count) j["metrics"]["a.count"] = count;
    j["expectations"] = nlohmann::json::array(
        {{{"metric", "a.error_mm"}, {"max", 2.0}, {"value", error_mm}, {"passed", true}},
         {{"metric", "a.coverage"}, {"min", 1.0}, {"value", coverage}, {"passed", true}}});
    WriteFile(dir / "report.json", j.dump(2));
  }

  Comparison Compare(const CompareOptions& options = {}) {
    return CompareRunDirs((root_ / "old").string(), (root_ / "new").string(), options);
  }

  fs::path root_;
};

TEST_F(CompareTest, IdenticalRunsHaveNoRegression) {
  WriteReport(root_ / "new", 1.0, 5.0, 3.0);
  const Comparison c = Compare();
  EXPECT_FALSE(c.regressed);
  EXPECT_EQ(c.metrics, 3);
  EXPECT_TRUE(c.changes.empty());
  EXPECT_NE(c.ToText().find("no regression"), std::string::npos);
}

// The runs' provenance.json (what made them) is compared too: a different
// CPU or kernel instruction set is named, as why numbers may differ; the
// same provenance says nothing.
TEST_F(CompareTest, DifferentProvenanceIsNamed) {
  WriteReport(root_ / "new", 1.0, 5.0, 3.0);
  nlohmann::ordered_json p = testbed::runner::Provenance();
  ASSERT_TRUE(p.contains("mujoco") && p.contains("kernel_isa") && p.contains("git_revision"));
  WriteFile(root_ / "old" / "provenance.json", p.dump(2));
  WriteFile(root_ / "new" / "provenance.json", p.dump(2));
  EXPECT_EQ(Compare().provenance_differences, "");
  p["kernel_isa"] = "elsewhere";
  WriteFile(root_ / "new" / "provenance.json", p.dump(2));
  const Comparison c = Compare();
  EXPECT_NE(c.provenance_differences.find("kernel_isa: \""), std::string::npos)
      << c.provenance_differences;
  EXPECT_NE(c.ToText().find("the runs were made differently"), std::string::npos);
  EXPECT_FALSE(c.regressed);
}

// A report whose shape is not a report's: `compare` exits 2 naming the
// file and what was expected, never "compared 1 metrics" ({"metrics": 3}
// used to pass as one metric named "").
TEST_F(CompareTest, AMalformedReportExitsTwoWithTheReason) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"metrics": 3})", "expected \"metrics\" to be an object of numbers"},
      {R"({"metrics": {"a.x": "1"}})", "metric 'a.x' is not a number"},
      {R"({"metrics": {}, "expectations": {}})", "expected \"expectations\" to be an array"},
      {R"({"points": 7})", "expected \"points\" to be an array"},
      {R"([1, 2])", "not a JSON object"},
  };
  for (const auto& [text, message] : cases) {
    WriteFile(root_ / "new" / "report.json", text);
    const CommandResult r =
        RunCli("compare " + (root_ / "old").string() + " " + (root_ / "new").string());
    EXPECT_EQ(r.exit_code, 2) << text << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << text << "\n" << r.output;
    EXPECT_NE(r.output.find((root_ / "new" / "report.json").string()), std::string::npos)
        << r.output;
  }
}

// A sweep report (points with their values) compared with itself: the
// point labels were read through a dangling reference (items() of a
// temporary) and every sweep report failed ("type must be string, but is
// null", exit 2).
TEST_F(CompareTest, ASweepReportComparedWithItselfHasNoRegression) {
  nlohmann::ordered_json j;
  j["scenario"] = "s";
  j["sweep_keys"] = {"steps.plan.planner", "steps.plan.range_rad"};
  for (int p = 0; p < 3; ++p) {
    nlohmann::ordered_json x;
    x["point"] = p;
    x["values"] = {{"steps.plan.planner", p == 0 ? "rrt" : "rrt_connect"},
                   {"steps.plan.range_rad", std::to_string(0.1 * (p + 1))}};
    x["metrics"] = {{"a.error_mm", 1.0 + p}};
    x["expectations"] = nlohmann::json::array();
    j["points"].push_back(x);
  }
  WriteFile(root_ / "sweep_old" / "report.json", j.dump(2));
  WriteFile(root_ / "sweep_new" / "report.json", j.dump(2));
  const Comparison c =
      CompareRunDirs((root_ / "sweep_old").string(), (root_ / "sweep_new").string(), {});
  EXPECT_FALSE(c.regressed);
  EXPECT_EQ(c.metrics, 3);
  j["points"][1]["metrics"]["a.error_mm"] = 9.0;
  WriteFile(root_ / "sweep_new" / "report.json", j.dump(2));
  const Comparison changed =
      CompareRunDirs((root_ / "sweep_old").string(), (root_ / "sweep_new").string(), {});
  EXPECT_TRUE(changed.regressed);
  EXPECT_NE(changed.ToText().find("steps.plan.planner=rrt_connect"), std::string::npos)
      << changed.ToText();
}

TEST_F(CompareTest, TheBaselinesBoundsTellWhichWayIsBetter) {
  WriteReport(root_ / "new", 0.5, 6.0, 3.0);  // lower error, higher coverage
  Comparison c = Compare();
  EXPECT_FALSE(c.regressed) << c.ToText();
  ASSERT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.changes[0].kind, MetricChange::Kind::kImproved);
  EXPECT_EQ(c.changes[1].kind, MetricChange::Kind::kImproved);

  WriteReport(root_ / "new", 1.5, 5.0, 3.0);  // higher error
  c = Compare();
  EXPECT_TRUE(c.regressed);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].metric, "a.error_mm");
  EXPECT_EQ(c.changes[0].kind, MetricChange::Kind::kRegressed);

  WriteReport(root_ / "new", 1.0, 5.0, 2.0);  // no expectation: either way
  EXPECT_TRUE(Compare().regressed);
}

TEST_F(CompareTest, TolerancesAreRelativePlusAbsolute) {
  WriteReport(root_ / "new", 1.0, 5.0, 3.0 * (1 + 1e-7));
  EXPECT_TRUE(Compare().regressed);
  EXPECT_FALSE(Compare({.rtol = 1e-6, .atol = 0}).regressed);
  EXPECT_FALSE(Compare({.rtol = 0, .atol = 1e-6}).regressed);
}

TEST_F(CompareTest, OnlyExpectedComparesTheMetricsTheBaselinesBoundsJudge) {
  WriteReport(root_ / "new", 1.0, 5.0, 2.0);  // only the metric without a bound changed
  EXPECT_TRUE(Compare().regressed);
  const Comparison c = Compare({.rtol = 1e-9, .atol = 0, .only_expected = true});
  EXPECT_FALSE(c.regressed) << c.ToText();
  EXPECT_EQ(c.metrics, 2);
  WriteReport(root_ / "new", 1.5, 5.0, 2.0);  // and a bounded one regressed
  EXPECT_TRUE(Compare({.rtol = 1e-9, .atol = 0, .only_expected = true}).regressed);
}

TEST_F(CompareTest, TheBaselineScenariosOwnTolerancesApplyToTheirMetrics) {
  // The baseline's scenario allows a.count to move by 0.5 absolute.
  nlohmann::ordered_json j = nlohmann::json::parse(ReadTextFile(root_ / "old" / "report.json"));
  j["tolerances"] = {{"a.count", {{"rtol", 0.0}, {"atol", 0.5}}}};
  WriteFile(root_ / "old" / "report.json", j.dump(2));
  WriteReport(root_ / "new", 1.0, 5.0, 3.4);
  EXPECT_FALSE(Compare().regressed) << Compare().ToText();
  WriteReport(root_ / "new", 1.0 + 1e-6, 5.0, 3.4);  // the others keep the command line's
  EXPECT_TRUE(Compare().regressed);
  WriteReport(root_ / "new", 1.0, 5.0, 3.6);
  EXPECT_TRUE(Compare().regressed);
  j["tolerances"] = {{"a.count", {{"rtol", -1.0}}}};
  WriteFile(root_ / "old" / "report.json", j.dump(2));
  EXPECT_THROW(Compare(), std::invalid_argument);
}

TEST(Tolerances, AScenariosToleranceBlockIsCarriedInItsReportAndChecked) {
  const fs::path out = FreshTempDir("tolerances_run");
  const CommandResult r =
      RunCli("run --no-render --out " + out.string() + " " + RunnerData("tolerances.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(out / "report.json"));
  EXPECT_EQ(j["tolerances"]["plan.path_length_final_rad"]["rtol"].get<double>(), 0.05);
  EXPECT_EQ(j["tolerances"]["plan.duration_s"]["atol"].get<double>(), 0.02);
  for (const auto& [set, message] :
       {std::pair<std::string, std::string>{"tolerances.nowhere.x={rtol: 1}",
                                            "with a step of this scenario, got 'nowhere.x'"},
        {"tolerances.plan.duration_s={rtol: -1}", "tolerances.plan.duration_s.rtol"},
        {"tolerances.plan.duration_s={}", "expected at least one of 'rtol' or 'atol'"}}) {
    const CommandResult bad =
        RunCli("validate " + RunnerData("tolerances.yaml") + " --set '" + set + "'");
    EXPECT_EQ(bad.exit_code, 2) << set;
    EXPECT_NE(bad.output.find(message), std::string::npos) << set << ": " << bad.output;
  }
  fs::remove_all(out);
}

TEST_F(CompareTest, AMissingMetricIsARegressionAndANewOneIsNot) {
  WriteReport(root_ / "new", 1.0, 5.0, 3.0, /*with_count=*/false);
  Comparison c = Compare();
  EXPECT_TRUE(c.regressed);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].kind, MetricChange::Kind::kMissing);

  WriteReport(root_ / "old", 1.0, 5.0, 3.0, /*with_count=*/false);
  WriteReport(root_ / "new", 1.0, 5.0, 3.0);
  c = Compare();
  EXPECT_FALSE(c.regressed);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].kind, MetricChange::Kind::kNew);
}

TEST_F(CompareTest, JUnitHasACasePerBaselineMetric) {
  WriteReport(root_ / "new", 1.5, 5.0, 3.0);
  const std::string xml = testbed::runner::JUnitXml(Compare().junit);
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"a.error_mm\">\n      <failure message=\"1.5 against the "
                     "baseline&apos;s 1\"/>"),
            std::string::npos)
      << xml;
}

TEST_F(CompareTest, BadFoldersAreRefusedWithTheirPath) {
  WriteFile(root_ / "new" / "report.json", "{ not json");
  EXPECT_THROW(Compare(), std::invalid_argument);
  fs::create_directories(root_ / "empty");
  try {
    CompareRunDirs((root_ / "empty").string(), (root_ / "new").string(), {});
    FAIL() << "an empty baseline folder was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no report.json"), std::string::npos) << e.what();
  }
  const CommandResult r =
      RunCli("compare " + (root_ / "old").string() + " " + (root_ / "new").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("new/report.json: not a report.json"), std::string::npos) << r.output;
}

// JSON of the right syntax and the wrong types is refused with what was
// expected, never a JSON library error (each found by the report fuzzer).
TEST_F(CompareTest, WrongTypesAreRefusedWithWhatWasExpected) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"scenario": "s", "metrics": {}, "scenario": {"x": 1}})",
       "expected \"scenario\" to be a string"},
      {R"({"scenario": "s", "points": ["x"]})", "expected each point to be an object"},
      {R"({"scenario": "s", "points": [{"point": "0", "values": {}, "metrics": {}}]})",
       "with an integer \"point\""},
  };
  for (const auto& [text, expected] : cases) {
    WriteFile(root_ / "old" / "report.json", text);
    try {
      CompareRunDirs((root_ / "old").string(), (root_ / "old").string(), {});
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST_F(CompareTest, TheCliExitsOneOnARegressionAndComparesMultiFileRuns) {
  // A multi-file run's layout: DIR/<scenario>/report.json.
  WriteReport(root_ / "base_multi" / "s", 1.0, 5.0, 3.0);
  WriteReport(root_ / "new_multi" / "s", 1.5, 5.0, 3.0);
  const fs::path junit = root_ / "compare.xml";
  const CommandResult r = RunCli("compare " + (root_ / "base_multi").string() + " " +
                                 (root_ / "new_multi").string() + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("s/a.error_mm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("REGRESSED"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(junit));
  WriteReport(root_ / "new_multi" / "s", 1.0, 5.0, 3.0);
  EXPECT_EQ(
      RunCli("compare " + (root_ / "base_multi").string() + " " + (root_ / "new_multi").string())
          .exit_code,
      0);
}

}  // namespace
