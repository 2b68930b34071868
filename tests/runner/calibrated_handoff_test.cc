// A calibration's exported model used by a later scenario: panda_pipeline's
// calibrate_geometry step writes DIR/models/calibration_panda.yaml; a second
// scenario (data/handoff/plan_and_execute.yaml, the same cell and the same
// injected errors) loads it in place of the bundled Panda and plans and
// executes seed 001's task far more accurately than with the nominal model.
// The KR5's circle point export likewise loads as a table a scenario runs on.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <mujoco/mujoco.h>

#include <random>

#include "models/description/robot_catalog.h"
#include "models/description/robot_file.h"
#include "models/description/urdf_writer.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "tests/random_joints.h"

namespace {

namespace fs = std::filesystem;

int RunCli(const std::string& args) {
  const std::string command = std::string(TESTBED_CLI_PATH) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json ReadReport(const fs::path& dir) {
  std::ifstream in(dir / "report.json");
  return nlohmann::json::parse(in);
}

// The largest flange distance (m) between MuJoCo's compile of an exported
// file and the exported description's chain, at 1000 random joint vectors;
// the flange is a body (the URDF's flange link) or a site (the MJCF's).
double FlangeMismatch(const fs::path& file, const testbed::models::RobotDescription& robot,
                      mjtObj flange_type, const std::string& flange_name) {
  const testbed::sim::MjModelPtr model = testbed::sim::LoadModel(file.string());
  mjData* data = mj_makeData(model.get());
  const int flange = mj_name2id(model.get(), flange_type, flange_name.c_str());
  if (flange < 0) return 1.0;
  const mjtNum* positions = flange_type == mjOBJ_SITE ? data->site_xpos : data->xpos;
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q = testbed::testing::SetRandomJoints(robot, model.get(), data, &rng);
    mj_kinematics(model.get(), data);
    const Eigen::Vector3d p(positions[3 * flange], positions[3 * flange + 1],
                            positions[3 * flange + 2]);
    worst = std::max(worst, (p - robot.chain.ToolPose(q).translation()).norm());
  }
  mj_deleteData(data);
  return worst;
}

double UrdfFlangeMismatch(const fs::path& urdf, const testbed::models::RobotDescription& robot) {
  return FlangeMismatch(urdf, robot, mjOBJ_BODY, testbed::models::UrdfFlangeLink(robot));
}

double MjcfFlangeMismatch(const fs::path& xml, const testbed::models::RobotDescription& robot) {
  return FlangeMismatch(xml, robot, mjOBJ_SITE, robot.flange_site);
}

TEST(CalibratedHandoffTest, ALaterScenarioPlansOnTheExportedModel) {
  const fs::path root =
      fs::temp_directory_path() / ("testbed_calibrated_handoff_" + std::to_string(getpid()));
  fs::remove_all(root);
  ASSERT_EQ(RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
                   "/panda_pipeline.yaml --out " + (root / "calibration").string()),
            0);
  const fs::path model = root / "calibration" / "models" / "calibration_panda.yaml";
  ASSERT_TRUE(fs::is_regular_file(model)) << model;
  EXPECT_FALSE(fs::exists(model.string() + ".tmp"));
  // The same model as a URDF: MuJoCo's URDF compiler puts the flange where
  // the exported description does.
  const fs::path urdf = root / "calibration" / "models" / "calibration_panda.urdf";
  ASSERT_TRUE(fs::is_regular_file(urdf)) << urdf;
  EXPECT_LT(UrdfFlangeMismatch(urdf, testbed::models::LoadRobotDescription(model.string())), 1e-9);
  // And as an MJCF: MuJoCo puts its flange site there too.
  const fs::path xml = root / "calibration" / "models" / "calibration_panda.xml";
  ASSERT_TRUE(fs::is_regular_file(xml)) << xml;
  EXPECT_LT(MjcfFlangeMismatch(xml, testbed::models::LoadRobotDescription(model.string())), 1e-9);

  const std::string scenario =
      std::string(TESTBED_TEST_DATA_DIR) + "/handoff/plan_and_execute.yaml";
  ASSERT_EQ(RunCli("run --no-render " + scenario + " --out " + (root / "nominal").string()), 0);
  ASSERT_EQ(RunCli("run --no-render " + scenario + " --out " + (root / "calibrated").string() +
                   " --set robots.panda.description=" + model.string()),
            0);
  const double nominal_mm = ReadReport(root / "nominal")["metrics"]["control.goal_error_mm"];
  const double calibrated_mm = ReadReport(root / "calibrated")["metrics"]["control.goal_error_mm"];
  // The injected errors (2 mm / 2 mrad at the base, 0.5 mm / 0.5 mrad per
  // link, 1 mrad joint offsets) put the nominal model's goal about 2.7 mm
  // off; the calibrated model leaves the identification error (validation
  // rms ≤ 0.013 mm) plus the servo's settling error, about 0.05 mm. A ratio
  // of 10, as panda_pipeline's goal_error_ratio demands of the in-run
  // handoff, holds with a wide margin (about 55 here) yet fails if any part
  // of the loaded model (base, joint transforms, tool) were dropped.
  EXPECT_GT(nominal_mm, 1.0);
  EXPECT_LT(calibrated_mm, 0.2);
  EXPECT_GE(nominal_mm / calibrated_mm, 10.0)
      << "nominal " << nominal_mm << " mm, calibrated " << calibrated_mm << " mm";
  fs::remove_all(root);
}

// The circle point method's export is a DH/Hayati table in the bundled
// KR5's conventions (joint eccentricities left out), and a KR5 scenario runs
// on it.
TEST(CalibratedHandoffTest, CirclePointExportIsATableAKr5ScenarioLoads) {
  const fs::path root =
      fs::temp_directory_path() / ("testbed_circle_point_export_" + std::to_string(getpid()));
  fs::remove_all(root);
  ASSERT_EQ(RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
                   "/kr5_circle_point_test2.yaml --out " + root.string()),
            0);
  const fs::path model = root / "models" / "circle_point_kr5.yaml";
  const testbed::models::RobotDescription exported =
      testbed::models::LoadRobotDescription(model.string());
  const testbed::models::RobotDescription& bundled = testbed::models::Kr5();
  ASSERT_EQ(exported.chain.joints().size(), bundled.chain.joints().size());
  for (size_t i = 0; i < bundled.chain.joints().size(); ++i) {
    EXPECT_EQ(exported.chain.joints()[i].convention, bundled.chain.joints()[i].convention) << i;
  }
  EXPECT_EQ(exported.q_max_rad, bundled.q_max_rad);
  EXPECT_EQ(exported.controller_angles.size(), bundled.controller_angles.size());
  // Identified, not copied: the flange at home moves by the injected errors'
  // order (a few mm at most, more than a micrometre).
  const double moved_m = (exported.chain.ToolPose(bundled.q_home_rad).translation() -
                          bundled.chain.ToolPose(bundled.q_home_rad).translation())
                             .norm();
  EXPECT_GT(moved_m, 1e-6);
  EXPECT_LT(moved_m, 0.01);
  // Its MJCF (Hayati joints included) puts the flange where the table does.
  EXPECT_LT(MjcfFlangeMismatch(root / "models" / "circle_point_kr5.xml", exported), 1e-9);
  EXPECT_EQ(RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
                   "/smoke_kr5.yaml --out " + (root / "smoke").string() +
                   " --set 'robots=[{name: kr5, description: " + model.string() + "}]'"),
            0);
  fs::remove_all(root);
}

}  // namespace
