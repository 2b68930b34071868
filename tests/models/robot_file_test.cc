// The robot description files: the strict reader (models/description/)
// rejects malformed files with file:line:column and the key, reads a valid
// one exactly, and the bundled files give the seed tables and a UR5e whose
// forward kinematics matches a hand computation from Universal Robots' table.

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "models/description/robot_file.h"
#include "models/kinematics/elementary_transforms.h"
#include "tests/test_helpers.h"

namespace testbed::models {
namespace {

using testbed::testing::MatricesNear;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string DataFile(const std::string& name) {
  return std::string(TESTBED_TEST_DATA_DIR) + "/" + name;
}

TEST(RobotFileTest, ReadsAValidFileExactly) {
  const RobotDescription r = LoadRobotDescription(DataFile("two_link.yaml"));
  EXPECT_EQ(r.name, "two_link");
  EXPECT_EQ(r.source_file, DataFile("two_link.yaml"));
  ASSERT_EQ(r.num_joints(), 2);
  const auto& j = r.chain.joints();
  EXPECT_EQ(j[0].convention, JointConvention::kDenavitHartenberg);
  EXPECT_EQ(j[0].d_m, 0.1);
  EXPECT_EQ(j[0].a_m, 0.3);
  EXPECT_EQ(j[1].convention, JointConvention::kHayati);
  EXPECT_EQ(j[1].beta_rad, 0.5 * kDeg);
  EXPECT_TRUE(MatricesNear(PoseFromXyzRpy({0.05, 0, 0}, {0, 90 * kDeg, 0}).matrix(),
                           r.chain.X_NT().matrix(), 0.0));
  EXPECT_EQ(r.q_min_rad[1], -120 * kDeg);
  EXPECT_EQ(r.dq_max_rad_s[1], 3.0);
  EXPECT_EQ(r.ddq_max_rad_s2[0], 10.0);
  EXPECT_EQ(r.tau_max_Nm[0], 20.0);
  EXPECT_EQ(r.q_home_rad[1], -20 * kDeg);
  EXPECT_EQ(r.kp_Nm_per_rad[1], 50.0);
  EXPECT_EQ(r.kd_Nms_per_rad[0], 10.0);
  EXPECT_EQ(r.link_bodies[1], "link2");
  EXPECT_EQ(r.actuator_names[0], "motor1");
  EXPECT_TRUE(r.reflector_sites.empty());
  ASSERT_EQ(r.controller_angles.count("mirrored"), 1u);
  const Eigen::VectorXd theta =
      r.controller_angles.at("mirrored").ToTable(Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(theta[0], 0.1);
  EXPECT_EQ(theta[1], -0.2 + 90 * kDeg);
}

struct BadFile {
  const char* file;
  const char* where;    // ":line:" (or ":line:column:") after the path
  const char* message;  // key path and what was expected
};

class BadRobotFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadRobotFileTest, NamesFileLineAndKey) {
  const BadFile& bad = GetParam();
  const std::string path = DataFile(bad.file);
  try {
    LoadRobotDescription(path);
    FAIL() << "expected a RobotFileError";
  } catch (const RobotFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + bad.where, 0), 0u) << what;
    EXPECT_NE(what.find(bad.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadRobotFileTest,
    ::testing::Values(
        BadFile{"bad_unknown_key.yaml", ":15:3: ", "limits.speed_deg_s: unknown key"},
        BadFile{"bad_wrong_type.yaml",
                ":14:20: ", "limits.tau_max_Nm[1]: expected a finite number, got 'strong'"},
        BadFile{"bad_wrong_length.yaml", ":10:14: ",
                "limits.q_min_deg: expected a sequence of 2 numbers, got a sequence of 1"},
        BadFile{"bad_convention.yaml", ":7:20: ",
                "kinematics.joints[1].convention: expected dh, mdh, hayati or transforms, got "
                "'hayatti'"},
        BadFile{"bad_mixed_transforms.yaml", ":7:20: ",
                "kinematics.joints[1].convention: expected every row to be 'transforms' or none"},
        BadFile{"bad_both_units.yaml", ":16:11: ", "home_rad: give either home_deg or home_rad"},
        BadFile{"bad_missing_key.yaml", ":17:3: ", "servo.kd_Nms_per_rad: missing required key"},
        BadFile{"bad_sign.yaml",
                ":28:11: ", "controller_angles.mirrored.sign: expected +1 or -1 per joint"},
        BadFile{"bad_home_outside_limits.yaml", ":15:11: ", "home_deg: joint 2 is outside"},
        BadFile{"bad_duplicate_name.yaml",
                ":23:16: ", "mjcf.link_bodies: expected names other than the base_body 'base'"},
        BadFile{"bad_model_file_name.yaml",
                ":21:17: ", "mjcf.model_files[0]: expected a file name without control characters"},
        BadFile{"no_such_file.yaml", ": ", "cannot open"}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(RobotCatalogTest, ServesEveryFileInTheRobotsFolder) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RobotsDirectory())) {
    if (entry.path().extension() == ".yaml") ++files;
  }
  ASSERT_EQ(static_cast<int>(AllRobots().size()), files);
  for (const RobotDescription* r : AllRobots()) {
    EXPECT_EQ(std::filesystem::path(r->source_file).stem(), r->name);
    EXPECT_EQ(&RobotByName(r->name), r);
  }
}

TEST(RobotCatalogTest, AnExplicitPathGivesTheSameDescription) {
  const RobotDescription& bundled = Kr5();
  const RobotDescription copy = LoadRobotDescription(RobotsDirectory() + "/kr5.yaml");
  const Eigen::VectorXd q = bundled.q_home_rad;
  EXPECT_TRUE(MatricesNear(bundled.chain.ToolPose(q).matrix(), copy.chain.ToolPose(q).matrix(), 0));
  EXPECT_EQ(copy.tau_max_Nm, bundled.tau_max_Nm);
}

TEST(RobotCatalogTest, OnlyTheKr5DeclaresKukaControllerAngles) {
  const ControllerAngles& kuka = Kr5().controller_angles.at("kuka_controller");
  Eigen::VectorXd A(6);
  A << 10, -90, 90, 20, 30, 40;
  const Eigen::VectorXd theta = kuka.ToTable(A * kDeg) / kDeg;
  EXPECT_NEAR(theta[1], 90, 1e-12);   // θ2 = −A2
  EXPECT_NEAR(theta[2], -90, 1e-12);  // θ3 = −A3
  EXPECT_NEAR(theta[5], 40, 1e-12);
  EXPECT_TRUE(Panda().controller_angles.empty());
}

// Universal Robots' published UR5e table, limits and masses' companions.
TEST(RobotCatalogTest, Ur5eFollowsUniversalRobotsTable) {
  const RobotDescription& ur = RobotByName("ur5e");
  ASSERT_EQ(ur.num_joints(), 6);
  const auto& j = ur.chain.joints();
  EXPECT_EQ(j[0].d_m, 0.1625);
  EXPECT_EQ(j[1].a_m, -0.425);
  EXPECT_EQ(j[2].a_m, -0.3922);
  EXPECT_EQ(j[3].d_m, 0.1333);
  EXPECT_EQ(j[4].d_m, 0.0997);
  EXPECT_EQ(j[5].d_m, 0.0996);
  const double alpha[6] = {std::numbers::pi / 2,  0, 0, std::numbers::pi / 2,
                           -std::numbers::pi / 2, 0};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(j[i].convention, JointConvention::kDenavitHartenberg);
    EXPECT_EQ(j[i].alpha_rad, alpha[i]) << i;
    EXPECT_EQ(j[i].theta_offset_rad, 0.0);
    EXPECT_NEAR(ur.q_max_rad[i], 2 * std::numbers::pi, 1e-15);
    EXPECT_NEAR(ur.dq_max_rad_s[i], std::numbers::pi, 1e-15);
    EXPECT_EQ(ur.tau_max_Nm[i], i < 3 ? 150.0 : 28.0);
  }
}

// Flange poses worked out by hand from the DH table (not with
// KinematicChain): at q = 0 the arm lies stretched along −x, so
// p = (a2 + a3, −(d4 + d6), d1 − d5) = (−0.8172, −0.2329, 0.0628) m with the
// flange z along −y (UR's well-known zero pose); at home (0, −90°, −90°,
// −90°, 90°, 0) the upper arm stands up (elbow at z = d1 − a2 = 0.5875), the
// forearm points along +x (wrist 1 at x = −a3 = 0.3922), d4 goes to −y, d5
// along +x and d6 down: p = (0.4919, −0.1333, 0.4879) m, flange z = −z.
TEST(RobotCatalogTest, Ur5eForwardKinematicsMatchesHandComputation) {
  const RobotDescription& ur = RobotByName("ur5e");
  const Eigen::Isometry3d X0 = ur.chain.ToolPose(Eigen::VectorXd::Zero(6));
  EXPECT_TRUE(MatricesNear(Eigen::Vector3d(-0.8172, -0.2329, 0.0628), X0.translation(), 1e-12));
  Eigen::Matrix3d R0;
  R0 << 1, 0, 0,  //
      0, 0, -1,   //
      0, 1, 0;
  EXPECT_TRUE(MatricesNear(R0, X0.linear(), 1e-12));

  const Eigen::Isometry3d Xh = ur.chain.ToolPose(ur.q_home_rad);
  EXPECT_TRUE(MatricesNear(Eigen::Vector3d(0.4919, -0.1333, 0.4879), Xh.translation(), 1e-12));
  EXPECT_TRUE(MatricesNear(Eigen::Vector3d(0, 0, -1), Xh.linear().col(2), 1e-12));
}

}  // namespace
}  // namespace testbed::models
