// The CLI end to end: every class of bad input gives exit 2 and one precise
// message (file:line:column, key path, what was expected); a valid file
// passes; two runs with the same seed give byte-identical reports and frames.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using testbed::testing::CommandResult;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;

std::string Data(const std::string& name) {
  return std::string(TESTBED_TEST_DATA_DIR) + "/" + name;
}

struct BadInputCase {
  const char* file;
  const char* expected_message;  // must appear verbatim
};

class BadInputTest : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInputTest, ExitsTwoWithPreciseMessage) {
  const BadInputCase& c = GetParam();
  for (const char* command : {"validate", "run --no-render"}) {
    const CommandResult r = RunCli(std::string(command) + " " + Data(c.file));
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected_message), std::string::npos)
        << command << ": expected \"" << c.expected_message << "\" in:\n"
        << r.output;
    // One message, not a cascade.
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryErrorClass, BadInputTest,
    ::testing::Values(
        BadInputCase{"unknown_key.yaml",
                     "unknown_key.yaml:3:1: colour: unknown key 'colour' (expected one of:"},
        BadInputCase{"wrong_type.yaml", "wrong_type.yaml:2:7: seed: expected an integer"},
        BadInputCase{
            "out_of_range.yaml",
            "out_of_range.yaml:4:15: world.timestep_s: expected a number in [1e-05, 0.01], "
            "got 0.5"},
        BadInputCase{"missing_model.yaml",
                     "missing_model.yaml:4:10: world.model: model file not found"},
        BadInputCase{"missing_steps.yaml", "missing_steps.yaml:1:1: missing required key 'steps'"},
        BadInputCase{"unknown_step_type.yaml",
                     "unknown_step_type.yaml:5:11: steps[0].type: unknown step type 'teleport' "
                     "(expected one of: track_joint_trajectory"},  // more types follow
        BadInputCase{"outside_limits.yaml",
                     "outside_limits.yaml:9:9: steps[0].waypoints_rad[1]: joint 4 = 0.5000 rad is "
                     "outside the panda's limits [-3.0718, -0.0698]"},
        BadInputCase{"validation_sweep_outside_limits.yaml",
                     "validation_sweep_outside_limits.yaml:23:9: steps[0].validation_sweeps[0]: "
                     "joint 1 angle 200.00 deg (table convention) is outside the limits "
                     "[-170.0, 170.0]"},
        BadInputCase{"plan_start_equals_goal.yaml",
                     "plan_start_equals_goal.yaml:11:13: steps[0].goal_m: the goal is within 1 mm "
                     "of start_m: there is nothing to plan"},
        BadInputCase{"harmonic_too_large.yaml",
                     "harmonic_too_large.yaml:9:19: world.errors[0].harmonics[0]: expected [joint "
                     "1..6, error 0..4 (dx dy dz ex ey), amplitude (mm or deg, at most 10)"},
        BadInputCase{"zero_range_sweep.yaml",
                     "zero_range_sweep.yaml:19:9: steps[0].sweeps[2]: joint 3 sweeps from its "
                     "start angle to the same angle: a sweep must turn the joint"},
        BadInputCase{"unknown_controller_angles.yaml",
                     "unknown_controller_angles.yaml:12:13: steps[0].angles: expected one of the "
                     "kr5's conventions ('table', 'kuka_controller'), got 'fanuc_controller'"},
        BadInputCase{"unknown_metric.yaml",
                     "unknown_metric.yaml:12:3: expect.track.speed_of_light: step 'track' "
                     "(track_joint_trajectory) has no metric 'speed_of_light'"},
        BadInputCase{"monte_carlo_metric_without_trials.yaml",
                     "monte_carlo_metric_without_trials.yaml:4:3: "
                     "expect.track.joint_rms_rad.p95: 'track.joint_rms_rad.p95' is a Monte "
                     "Carlo summary: it needs monte_carlo: {trials: N} with N > 1"},
        BadInputCase{"syntax_error.yaml", "syntax_error.yaml:3:"},
        BadInputCase{"model_not_mjcf.yaml", "model_not_mjcf.yaml:5:10: world.model: cannot load "},
        BadInputCase{"duplicate_key.yaml",
                     "duplicate_key.yaml:7:3: key 'timestep_s' appears twice in one map (first at "
                     "line 6)"},
        BadInputCase{
            "wrong_vector_size.yaml",
            "wrong_vector_size.yaml:8:9: steps[0].waypoints_rad[0]: expected a sequence of "
            "7 numbers, got a sequence of 3"},
        BadInputCase{"robot_not_in_model.yaml", "robots: robot 'kr5' is not in model"},
        BadInputCase{"calibration_unknown_sensor.yaml",
                     "calibration_unknown_sensor.yaml:9:14: steps[0].tracker: no sensor named "
                     "'tracker' under world.sensors"},
        BadInputCase{"calibration_not_identifiable.yaml",
                     "calibration_not_identifiable.yaml:12:27: steps[0].parameters[1]: parameter "
                     "'dq1' is not identifiable: joint 1's offset"},
        BadInputCase{"description_missing.yaml",
                     "description_missing.yaml:3:32: robots[0].description: description file not "
                     "found: "},
        BadInputCase{"description_name_mismatch.yaml",
                     "description_name_mismatch.yaml:3:32: robots[0].description: the file "
                     "describes robot 'kr5', expected 'panda'"},
        BadInputCase{"description_wrong_joints.yaml",
                     "description_wrong_joints.yaml:3:32: robots[0].description: the file's chain "
                     "has 6 joints, the panda in the model has 7"},
        // A malformed loaded file is reported at its own line and key.
        BadInputCase{"description_malformed.yaml",
                     "descriptions/panda_malformed.yaml:26:28: limits.tau_max_Nm[3]: expected a "
                     "finite number, got 'strong'"},
        BadInputCase{"unknown_error_type.yaml",
                     "unknown_error_type.yaml:5:14: world.errors[0].type: unknown type "
                     "'gravity_error' (expected one of: robot_geometry"}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(CliTest, ImpossibleCalibrationStopsWithAClearMessage) {
  // Valid on paper (validate passes), but no pose is visible to the tracker.
  EXPECT_EQ(RunCli("validate " + Data("too_few_candidates.yaml")).exit_code, 0);
  const CommandResult r =
      RunCli("run --no-render " + Data("too_few_candidates.yaml") + " --out " +
             (std::filesystem::temp_directory_path() / "testbed_too_few").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run did not complete: only 0 usable candidate poses ("),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("invisible to the tracker, of 300 drawn); need 20"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "testbed_too_few" /
                                       "report.json"));
  // A failed calibration exports no model.
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "testbed_too_few" /
                                       "models"));
}

TEST(CliTest, MissingScenarioFileExitsTwo) {
  const CommandResult r = RunCli("validate " + Data("does_not_exist.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does_not_exist.yaml"), std::string::npos) << r.output;
}

TEST(CliTest, ValidFileValidates) {
  const CommandResult r = RunCli("validate " + Data("valid_panda.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// A file from an earlier version that asks for more frames than its step
// lasts (it used to get the frames there were) keeps working: one located
// warning, and the frames that exist are rendered (issue 26: warn, don't
// break).
TEST(CliTest, MoreFramesThanTheStepLastsWarnsAndRendersThoseThereAre) {
  const fs::path out = testbed::testing::FreshTempDir("frames_clamped");
  const CommandResult r =
      RunCli("run --out " + out.string() + " " + Data("frames_beyond_duration.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + Data("frames_beyond_duration.yaml") +
                          ":6:22: steps[0].render.frames: asks for 10 frames, but the step lasts "
                          "0.5 s: at 6 fps it gives at most 4, and renders those"),
            std::string::npos)
      << r.output;
  int pngs = 0;
  for (const auto& e : fs::recursive_directory_iterator(out))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 4);
  fs::remove_all(out);
}

TEST(CliTest, HelpExitsZero) {
  EXPECT_EQ(RunCli("--help").exit_code, 0);
  EXPECT_EQ(RunCli("run --help").exit_code, 0);
  EXPECT_EQ(RunCli("validate --help").exit_code, 0);
}

TEST(CliTest, RunsAreByteIdenticalAndReportIsComplete) {
  const fs::path root =
      fs::temp_directory_path() / ("testbed_cli_test_" + std::to_string(getpid()));
  fs::remove_all(root);
  for (const char* run : {"a", "b"}) {
    const CommandResult r =
        RunCli("run " + Data("valid_panda.yaml") + " --out " + (root / run).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string report = ReadTextFile(root / "a" / "report.json");
  EXPECT_EQ(report, ReadTextFile(root / "b" / "report.json"));
  for (const char* key :
       {"\"scenario\": \"tiny_panda\"", "\"seed\": 42", "\"versions\"", "\"metrics\"",
        "\"track.joint_rms_rad\"", "\"expectations\"", "\"passed\": true"}) {
    EXPECT_NE(report.find(key), std::string::npos) << key << " missing from\n" << report;
  }
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", i);
    ASSERT_TRUE(fs::exists(root / "a" / "frames" / name)) << name;
    EXPECT_EQ(ReadTextFile(root / "a" / "frames" / name),
              ReadTextFile(root / "b" / "frames" / name))
        << name;
  }
  EXPECT_FALSE(fs::exists(root / "a" / "frames" / "frame_00003.png"));
  EXPECT_FALSE(fs::exists(root / "a" / "report.json.tmp"));
  // The series and the page: the same bytes too.
  const std::string csv = ReadTextFile(root / "a" / "series" / "track_tracking.csv");
  EXPECT_EQ(csv, ReadTextFile(root / "b" / "series" / "track_tracking.csv"));
  EXPECT_EQ(csv.rfind("time_s,q_planned1_rad,", 0), 0u) << csv.substr(0, 200);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 500);  // header + 0.5 s at 1 kHz
  const std::string page = ReadTextFile(root / "a" / "index.html");
  EXPECT_EQ(page, ReadTextFile(root / "b" / "index.html"));
  EXPECT_NE(page.find("<img src=\"frames/frame_00002.png\""), std::string::npos);
  EXPECT_TRUE(fs::exists(root / "a" / "chart.min.js"));
  fs::remove_all(root);
}

TEST(CliTest, ARunThatDoesNotCompleteLeavesNoSeriesOrPage) {
  const fs::path dir =
      fs::temp_directory_path() / ("testbed_cli_stale_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(
      RunCli("run --no-render " + Data("valid_panda.yaml") + " --out " + dir.string()).exit_code,
      0);
  ASSERT_TRUE(fs::exists(dir / "series" / "track_tracking.csv"));
  ASSERT_TRUE(fs::exists(dir / "index.html"));
  // The same folder, a run that stops with an error: nothing of either stays.
  EXPECT_EQ(RunCli("run --no-render " + Data("too_few_candidates.yaml") + " --out " + dir.string())
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(dir / "series"));
  EXPECT_FALSE(fs::exists(dir / "index.html"));
  EXPECT_FALSE(fs::exists(dir / "report.json"));
  fs::remove_all(dir);
}

TEST(CliTest, SeveralScenariosGetAnIndexLinkingTheirPages) {
  const fs::path dir =
      fs::temp_directory_path() / ("testbed_cli_index_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CommandResult r = RunCli("run --no-render " + Data("valid_panda.yaml") + " " +
                                 Data("too_few_candidates.yaml") + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string index = ReadTextFile(dir / "index.html");
  EXPECT_NE(index.find("<a href=\"tiny_panda/index.html\">tiny_panda</a></td><td "
                       "class=\"ok\">PASSED</td><td>0 of 1</td>"),
            std::string::npos)
      << index;
  EXPECT_NE(index.find("did not complete: only 0 usable candidate poses"), std::string::npos)
      << index;
  EXPECT_TRUE(fs::exists(dir / "tiny_panda" / "index.html"));
  fs::remove_all(dir);
}

TEST(CliTest, MissedExpectationExitsOne) {
  const fs::path root =
      fs::temp_directory_path() / ("testbed_cli_missed_" + std::to_string(getpid()));
  fs::create_directories(root);
  // Same scenario, impossible bound.
  std::string text = ReadTextFile(Data("valid_panda.yaml"));
  text.replace(text.find("{max: 0.05}"), 11, "{max: 0.0}");
  text.replace(text.find("../../../models/panda.xml"), 25,
               fs::path(Data("../../../models/panda.xml")).lexically_normal().string());
  std::ofstream(root / "missed.yaml") << text;
  const CommandResult r = RunCli("run " + (root / "missed.yaml").string() + " --no-render --out " +
                                 (root / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("MISSED"), std::string::npos) << r.output;
  EXPECT_NE(ReadTextFile(root / "out" / "report.json").find("\"passed\": false"),
            std::string::npos);
  fs::remove_all(root);
}

}  // namespace
