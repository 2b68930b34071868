// The URDF a calibrated model is handed back in (models/description/urdf_writer.h),
// compiled by MuJoCo 2.2's own URDF compiler: at 1000 random joint vectors
// inside the limits the flange body MuJoCo builds from the file is where the
// chain puts the flange, to 1e-9 m and 1e-9 rad. Checked for a table chain
// with a rotated base (the YuMi's right arm), and for an identified chain in
// transforms form with a base and tool offset (a perturbed Panda), the form
// every calibration exports.

#include "models/description/urdf_writer.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "models/description/robot_catalog.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/random_joints.h"

namespace testbed::models {
namespace {

namespace fs = std::filesystem;

class UrdfWriterTest : public testbed::testing::MujocoTest {};

// A chain with every constant part perturbed by up to a few mm / mrad, in
// the transforms form an identification returns.
KinematicChain Perturbed(const KinematicChain& chain, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto jiggle = [&](const Eigen::Isometry3d& X) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.translation() = 0.003 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    d.linear() = Eigen::AngleAxisd(0.004, Eigen::Vector3d(u(*rng), u(*rng), u(*rng)).normalized())
                     .toRotationMatrix();
    return X * d;
  };
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> theta;
  for (int i = 0; i < chain.num_joints(); ++i) {
    before.push_back(jiggle(chain.before_joint(i)));
    after.push_back(jiggle(chain.after_joint(i)));
    theta.push_back(chain.theta_offset(i) + 0.002 * u(*rng));
  }
  return KinematicChain::FromTransforms(before, after, theta, jiggle(chain.X_WB()),
                                        jiggle(chain.X_NT()));
}

// The largest flange position (m) and rotation (rad) difference between
// MuJoCo's compile of FormatUrdf(robot) and robot.chain.
std::pair<double, double> WorstFlangeDifference(const RobotDescription& robot) {
  const fs::path file =
      fs::temp_directory_path() / ("testbed_urdf_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(file) << FormatUrdf(robot);
  const sim::MjModelPtr model = sim::LoadModel(file.string());
  fs::remove(file);
  mjData* data = mj_makeData(model.get());
  const int flange = mj_name2id(model.get(), mjOBJ_BODY, UrdfFlangeLink(robot).c_str());
  EXPECT_GE(flange, 0);
  std::mt19937_64 rng(17);
  double worst_p = 0.0, worst_r = 0.0;
  for (int trial = 0; trial < 1000 && flange >= 0; ++trial) {
    const Eigen::VectorXd q = testbed::testing::SetRandomJoints(robot, model.get(), data, &rng);
    mj_kinematics(model.get(), data);
    const Eigen::Isometry3d X = robot.chain.ToolPose(q);
    const Eigen::Vector3d p(data->xpos[3 * flange], data->xpos[3 * flange + 1],
                            data->xpos[3 * flange + 2]);
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = data->xmat[9 * flange + 3 * r + c];
    }
    worst_p = std::max(worst_p, (p - X.translation()).norm());
    worst_r = std::max(worst_r, Eigen::AngleAxisd(R.transpose() * X.linear()).angle());
  }
  mj_deleteData(data);
  return {worst_p, worst_r};
}

TEST_F(UrdfWriterTest, MujocoCompilesATableChainToTheSameFlange) {
  // The YuMi's right arm on its mounting on the torso (ABB's yumi_joint_1_r
  // origin) as the chain's base: a base rotated about all three axes.
  RobotDescription yumi = RobotByName("yumi_right");
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.05355, -0.0725, 0.41492);
  base.linear() = (Eigen::AngleAxisd(2.318, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-0.5716, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(-0.9781, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  yumi.chain.set_base(base);
  const auto [p, r] = WorstFlangeDifference(yumi);
  EXPECT_LT(p, 1e-9);
  EXPECT_LT(r, 1e-9);
}

TEST_F(UrdfWriterTest, MujocoCompilesAnIdentifiedChainToTheSameFlange) {
  RobotDescription panda = RobotByName("panda");
  std::mt19937_64 rng(4);
  panda.chain = Perturbed(panda.chain, &rng);
  const auto [p, r] = WorstFlangeDifference(panda);
  EXPECT_LT(p, 1e-9);
  EXPECT_LT(r, 1e-9);
}

TEST_F(UrdfWriterTest, LimitsAndNamesAreTheDescriptions) {
  const RobotDescription& kr5 = RobotByName("kr5");
  const std::string urdf = FormatUrdf(kr5, {{"a -- comment"}});
  EXPECT_NE(urdf.find("a - - comment"), std::string::npos);  // no "--" inside a comment
  EXPECT_NE(urdf.find("<link name=\"" + kr5.base_body + "\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<joint name=\"" + kr5.joint_names[0] + "\" type=\"revolute\">"),
            std::string::npos);
  const fs::path file =
      fs::temp_directory_path() / ("testbed_urdf_limits_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(file) << urdf;
  const sim::MjModelPtr model = sim::LoadModel(file.string());
  fs::remove(file);
  for (int i = 0; i < kr5.num_joints(); ++i) {
    const int j =
        mj_name2id(model.get(), mjOBJ_JOINT, kr5.joint_names[static_cast<size_t>(i)].c_str());
    ASSERT_GE(j, 0);
    EXPECT_DOUBLE_EQ(model->jnt_range[2 * j], kr5.q_min_rad[i]);
    EXPECT_DOUBLE_EQ(model->jnt_range[2 * j + 1], kr5.q_max_rad[i]);
  }
  RobotDescription unnamed = kr5;
  unnamed.joint_names.pop_back();
  EXPECT_THROW(FormatUrdf(unnamed), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::models
