// A robot of the user's own, with its own description file and MJCF, is
// simulated as described (issue 25): an injected geometry error perturbs
// that arm, not the bundled table of the same name; a description that fits
// neither the model nor a calibration of it is refused.
//
// The user's arm here is a UR5e with the upper arm and forearm of a UR10e
// (a = −0.6127, −0.5716 m): a copy of the bundled MJCF with those two body
// offsets changed, and a copy of the bundled description with those two
// table entries changed.

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int exit_code = -1;
  std::string output;
};

CliResult RunCli(const std::string& args) {
  const std::string command = std::string(TESTBED_CLI_PATH) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof(buffer), pipe)) r.output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class OwnRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("testbed_own_robot_" + std::to_string(getpid()));
    fs::remove_all(root_);
    const fs::path models = fs::path(TESTBED_SCENARIOS_DIR).parent_path() / "models";
    Write(root_ / "long_arm.xml", Replace(Read(models / "ur5e.xml"), "<!-- Generated",
                                          "<!-- Copied, two links longer; generated"));
    Write(root_ / "ur5e" / "common.xml", Read(models / "ur5e" / "common.xml"));
    std::string chain = Read(models / "ur5e" / "chain.xml");
    chain = Replace(chain, "<body name=\"ur5e_forearm\" pos=\"-0.425 0 0\"",
                    "<body name=\"ur5e_forearm\" pos=\"-0.6127 0 0\"");
    chain = Replace(chain, "<body name=\"ur5e_wrist1\" pos=\"-0.3922 0 0\"",
                    "<body name=\"ur5e_wrist1\" pos=\"-0.5716 0 0\"");
    Write(root_ / "ur5e" / "chain.xml", chain);
    std::string description = Read(models / "robots" / "ur5e.yaml");
    description = Replace(description, "a_m: -0.425,", "a_m: -0.6127,");
    description = Replace(description, "a_m: -0.3922,", "a_m: -0.5716,");
    Write(root_ / "long_arm.yaml", description);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A calibration scenario on `model` with `description`, and a 0.1 mm
  // error on d4 (plus the bundled scenario's random errors).
  fs::path Scenario(const std::string& model, const std::string& description) {
    const fs::path file = root_ / "calibrate.yaml";
    Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/ur5e_calibration.yaml\n" +
                    "robots:\n  - {name: ur5e, description: " + description + "}\n" +
                    "world:\n  model: " + model + "\n");
    return file;
  }
  fs::path root_;
};

// Before the fix the geometry error rebuilt the bodies from the bundled
// UR5e table: the long arm became a UR5e and the calibration started from
// 280 mm off. Simulated as described, it starts from the injected errors'
// millimetre or so and ends at the tracker's floor.
TEST_F(OwnRobotTest, AnInjectedErrorPerturbsTheScenariosOwnArm) {
  const fs::path scenario = Scenario("long_arm.xml", "long_arm.yaml");
  const CliResult r =
      RunCli("run --no-render " + scenario.string() + " --out " + (root_ / "out").string() +
             " --set steps.calibration.poses=30 --set "
             "steps.calibration.candidates=300");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(root_ / "out" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const double before = report["metrics"]["calibration.position_rms_before_mm"];
  const double after = report["metrics"]["calibration.position_rms_after_mm"];
  EXPECT_LT(before, 10.0);
  EXPECT_LT(after, 0.013);
}

// The long arm's description on the bundled UR5e model: 0.37 m of flange
// difference, far beyond any calibration: refused, located, nothing run.
TEST_F(OwnRobotTest, ADescriptionOfAnotherArmIsRefused) {
  const fs::path models = fs::path(TESTBED_SCENARIOS_DIR).parent_path() / "models";
  const fs::path scenario = Scenario((models / "ur5e.xml").string(), "long_arm.yaml");
  const CliResult r = RunCli("validate " + scenario.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("it describes another arm, not a calibration of this one"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("calibrate.yaml"), std::string::npos) << r.output;
}

// The user's MJCF without its description: the bundled table does not fit.
TEST_F(OwnRobotTest, AModelTheBundledTableDoesNotFitNeedsItsDescription) {
  const fs::path file = root_ / "bare.yaml";
  Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/ur5e_calibration.yaml\n" +
                  "world:\n  model: long_arm.xml\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not fit the bundled ur5e table"), std::string::npos) << r.output;
}

// Two robot_geometry entries for one robot: the second used to replace the
// first silently (a 5 mm d4 error vanished); refused at the second entry.
TEST_F(OwnRobotTest, TwoGeometryEntriesForOneRobotAreRefused) {
  const fs::path file = root_ / "twice.yaml";
  Write(
      file,
      "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/ur5e_calibration.yaml\n" +
          "world:\n  errors:\n"
          "    - {type: robot_geometry, robot: ur5e, table: {d4: 0.005}}\n"
          "    - {type: robot_geometry, robot: ur5e, joint_offsets_rad: [0, 0.001, 0, 0, 0, 0]}\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("twice.yaml:5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a second robot_geometry entry for robot 'ur5e'"), std::string::npos)
      << r.output;
}

// A table error on an alpha plus random errors in one entry: the random
// part's irreducible model needs aligned axes, and every calibrate_geometry
// run used to stop late with "joint 3's axis is not aligned"; refused at
// load now, located at the table.
TEST_F(OwnRobotTest, AnAlphaErrorWithRandomErrorsIsRefusedAtLoad) {
  const fs::path file = root_ / "alpha.yaml";
  Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/ur5e_calibration.yaml\n" +
                  "world:\n  errors:\n"
                  "    - type: robot_geometry\n      robot: ur5e\n"
                  "      table: {alpha2: 0.0005, d4: 0.0003}\n"
                  "      random: {translation_m: 0.0005, rotation_rad: 0.0005}\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("alpha.yaml:6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("table entry 'alpha2' tilts a joint axis"), std::string::npos)
      << r.output;
}

}  // namespace

// A loaded description's base is the chain's pose on its base body: a
// calibrated export carries one. track_joint_trajectory used to overwrite it
// with the body's pose (a calibrated model then tracked worse than the
// nominal table); now it stays on top, as plan_joint_path composes it. Here
// the loaded UR5e says its chain sits 3 mm along x on the bundled body, the
// simulated arm does not: the flange the step scores is 3 mm off the model,
// where ignoring the base scored it at the servo's sub-millimetre error.
TEST_F(OwnRobotTest, TrackingKeepsALoadedDescriptionsBase) {
  const fs::path models = fs::path(TESTBED_SCENARIOS_DIR).parent_path() / "models";
  Write(root_ / "shifted.yaml",
        Replace(Read(models / "robots" / "ur5e.yaml"), "kinematics:\n",
                "kinematics:\n  base: {position_m: [0.003, 0, 0], rpy_deg: [0, 0, 0]}\n"));
  const fs::path file = root_ / "track.yaml";
  Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/smoke_ur5e.yaml\n" +
                  "robots:\n  - {name: ur5e, description: shifted.yaml}\n" +
                  "world:\n  model: " + (models / "ur5e.xml").string() + "\n");
  const CliResult r =
      RunCli("run --no-render " + file.string() + " --out " + (root_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(root_ / "out" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const double rms = report["metrics"]["track.ee_rms_error_mm"];
  EXPECT_GT(rms, 2.0);
  EXPECT_LT(rms, 4.5);
}

// Planning on the user's own arm and MJCF: the collision shapes used to be
// placed in the link frames by the bundled table, so a link of the long arm
// "did not move rigidly" and no plan was possible; placed by the arm's own
// description they are, and the long arm plans and executes the bundled
// UR5e task (goals inside its longer reach).
TEST_F(OwnRobotTest, TheUsersArmPlansOnItsOwnModel) {
  const fs::path file = root_ / "plan.yaml";
  Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/ur5e_planning.yaml\n" +
                  "robots:\n  - {name: ur5e, description: long_arm.yaml}\n" +
                  "world:\n  model: long_arm.xml\n");
  const CliResult r =
      RunCli("run --no-render " + file.string() + " --out " + (root_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(root_ / "out" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_GE(static_cast<double>(report["metrics"]["plan.min_clearance_mm"]), 0.0);
  EXPECT_LT(static_cast<double>(report["metrics"]["control.goal_error_mm"]), 1.0);
}

// A robot the catalog does not know, under its own name, from its
// description file alone: the long arm again, every name "longarm" instead
// of "ur5e", three reflectors placed in the file, and its MJCF generated by
// `testbed mjcf` (no hand-written model). The same steps as for the bundled
// UR5e run on it: a joint tour, a calibration with injected errors, a plan
// around the sphere and its execution, the calibrated handoff. (Before, any
// name but a bundled one was refused, and a model needed Python.)
class OwnNamedRobotTest : public OwnRobotTest {
 protected:
  void SetUp() override {
    OwnRobotTest::SetUp();
    const auto rename = [](std::string text) {
      for (size_t at = text.find("ur5e"); at != std::string::npos; at = text.find("ur5e", at)) {
        text.replace(at, 4, "longarm");
      }
      return text;
    };
    // The bundled UR5e's reflector plate: 70 mm around the flange axis, 30 mm out.
    Write(root_ / "longarm.yaml",
          Replace(rename(Read(root_ / "long_arm.yaml")), "  reflector_sites:",
                  "  reflector_positions_m: [[0.07, 0, 0.03], [-0.035, 0.0606218, 0.03], "
                  "[-0.035, -0.0606218, 0.03]]\n  reflector_sites:"));
    const CliResult generated = RunCli("mjcf " + (root_ / "longarm.yaml").string() + " --out " +
                                       (root_ / "longarm.xml").string());
    ASSERT_EQ(generated.exit_code, 0) << generated.output;
  }
  // `base` (a bundled UR5e scenario) on the long arm: every "ur5e" of the
  // scenario's robot and step entries becomes "longarm".
  fs::path OnLongArm(const std::string& base, const std::string& steps) {
    const fs::path file = root_ / ("longarm_" + base);
    Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/" + base + "\n" +
                    "robots:\n  - {name: longarm, description: longarm.yaml}\n" +
                    "world:\n  model: longarm.xml\n" + steps);
    return file;
  }
  nlohmann::json Run(const fs::path& scenario, const std::string& extra = "") {
    const CliResult r = RunCli("run --no-render " + scenario.string() + " --out " +
                               (root_ / "out").string() + " " + extra);
    // Exit 1 is a missed expectation of the bundled UR5e file, not what
    // these tests check.
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
    std::ifstream in(root_ / "out" / "report.json");
    return nlohmann::json::parse(in, nullptr, false)["metrics"];
  }
};

TEST_F(OwnNamedRobotTest, ATourRunsOnARobotTheCatalogDoesNotKnow) {
  const nlohmann::json m = Run(OnLongArm("smoke_ur5e.yaml",
                                         "steps:\n  - name: track\n    robot: longarm\n"
                                         "    render: {camera: longarm_view}\n"));
  // The UR5e's gains on a longer, heavier arm: the bundled tour's joint
  // bound holds; the flange lags by millimetres.
  EXPECT_LT(static_cast<double>(m["track.joint_rms_rad"]), 0.01);
  EXPECT_LT(static_cast<double>(m["track.ee_rms_error_mm"]), 10.0);
}

TEST_F(OwnNamedRobotTest, ItCalibratesDownToTheTrackerFloor) {
  const nlohmann::json m =
      Run(OnLongArm("ur5e_calibration.yaml",
                    "  errors:\n    - type: robot_geometry\n      robot: longarm\n      random:\n"
                    "        translation_m: 0.0005\n        rotation_rad: 0.0005\n"
                    "        joint_offset_rad: 0.0005\n        base_translation_m: 0.001\n"
                    "        base_rotation_rad: 0.001\n        reflector_m: 0.0002\n"
                    "steps:\n  - name: calibration\n    robot: longarm\n"));
  EXPECT_GT(static_cast<double>(m["calibration.position_rms_before_mm"]), 0.5);
  EXPECT_LT(static_cast<double>(m["calibration.position_rms_after_mm"]), 0.013);
  EXPECT_TRUE(fs::is_regular_file(root_ / "out" / "models" / "calibration_longarm.urdf"));
}

TEST_F(OwnNamedRobotTest, ItPlansAndExecutesOnItsOwnModel) {
  const nlohmann::json m =
      Run(OnLongArm("ur5e_planning.yaml", "steps:\n  - name: plan\n    robot: longarm\n"));
  EXPECT_GE(static_cast<double>(m["plan.min_clearance_mm"]), 0.0);
  EXPECT_LT(static_cast<double>(m["control.goal_error_mm"]), 1.0);
}

// Without its description file a name the catalog does not know is refused,
// and the message says what to give.
TEST_F(OwnNamedRobotTest, AnUnknownNameWithoutADescriptionIsRefused) {
  const fs::path file = root_ / "bare.yaml";
  Write(file, "extends: " + std::string(TESTBED_SCENARIOS_DIR) + "/smoke_ur5e.yaml\n" +
                  "robots: [longarm]\nworld:\n  model: longarm.xml\n"
                  "steps:\n  - name: track\n    robot: longarm\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bare.yaml:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a robot of your own needs its description file"), std::string::npos)
      << r.output;
}

// The handoff on a robot of one's own: its calibrated export, loaded by a
// later run of the same cell (same injected errors), with `simulated_as`
// naming the description its MJCF is built from; the plan then reaches its
// goal far closer than on the nominal description. Without simulated_as the
// calibration cannot be simulated, and the message says so.
TEST_F(OwnNamedRobotTest, ItsCalibratedExportHandsOffToALaterRun) {
  const std::string errors =
      "  errors:\n    - type: robot_geometry\n      robot: longarm\n      random:\n"
      "        translation_m: 0.0005\n        rotation_rad: 0.0005\n"
      "        joint_offset_rad: 0.0005\n        base_translation_m: 0.001\n"
      "        base_rotation_rad: 0.001\n        reflector_m: 0.0002\n";
  // The tracker registered to the cell (placement error 0, as in
  // panda_pipeline), so that the calibrated base is known in the world.
  Run(OnLongArm("ur5e_calibration.yaml",
                errors + "steps:\n  - name: calibration\n    robot: longarm\n"),
      "--set world.sensors.tracker.placement_sigma_m=0 "
      "--set world.sensors.tracker.placement_sigma_deg=0");
  const fs::path calibrated = root_ / "calibrated.yaml";
  fs::copy_file(root_ / "out" / "models" / "calibration_longarm.yaml", calibrated);
  const std::string plan = errors + "seed: 7\nsteps:\n  - name: plan\n    robot: longarm\n";
  const double nominal_mm = Run(OnLongArm("ur5e_planning.yaml", plan))["control.goal_error_mm"];
  const fs::path handoff = root_ / "handoff.yaml";
  Write(handoff,
        "extends: longarm_ur5e_planning.yaml\n"
        "robots:\n  - {name: longarm, description: calibrated.yaml, "
        "simulated_as: longarm.yaml}\n");
  const double calibrated_mm = Run(handoff)["control.goal_error_mm"];
  EXPECT_GT(nominal_mm, 0.5);
  EXPECT_GE(nominal_mm / calibrated_mm, 10.0)
      << "nominal " << nominal_mm << " mm, calibrated " << calibrated_mm << " mm";
  Write(handoff,
        "extends: longarm_ur5e_planning.yaml\n"
        "robots:\n  - {name: longarm, description: calibrated.yaml}\n");
  const CliResult refused = RunCli("validate " + handoff.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("add simulated_as"), std::string::npos) << refused.output;
}
