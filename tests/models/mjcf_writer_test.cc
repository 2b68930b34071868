// The MJCF a robot's description file alone gives (models/description/mjcf_writer.h),
// compiled by MuJoCo: its flange site is where the chain puts the tool frame
// and its reflector sites where the file places them, to 1e-9 m at 1000
// random joint vectors, for a DH table (the KR5), a chain with a tool offset
// (the Panda) and an identified chain in transforms form; limits, motors and
// masses are the file's.

#include "models/description/mjcf_writer.h"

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

class MjcfWriterTest : public testbed::testing::MujocoTest {
 protected:
  sim::MjModelPtr Compile(const RobotDescription& robot) {
    const fs::path file =
        fs::temp_directory_path() / ("testbed_mjcf_" + std::to_string(getpid()) + ".xml");
    std::ofstream(file) << FormatMjcf(robot);
    sim::MjModelPtr model = sim::LoadModel(file.string());
    fs::remove(file);
    return model;
  }
  // Largest distance (m) of the flange and reflector sites from the chain's.
  double WorstSiteDifference(const RobotDescription& robot) {
    const sim::MjModelPtr model = Compile(robot);
    mjData* data = mj_makeData(model.get());
    std::vector<int> sites = {mj_name2id(model.get(), mjOBJ_SITE, robot.flange_site.c_str())};
    for (const std::string& s : robot.reflector_sites)
      sites.push_back(mj_name2id(model.get(), mjOBJ_SITE, s.c_str()));
    std::mt19937_64 rng(5);
    double worst = 0.0;
    for (int trial = 0; trial < 1000; ++trial) {
      const Eigen::VectorXd q = testbed::testing::SetRandomJoints(robot, model.get(), data, &rng);
      mj_kinematics(model.get(), data);
      const Eigen::Isometry3d X = robot.chain.ToolPose(q);
      for (size_t k = 0; k < sites.size(); ++k) {
        const Eigen::Vector3d expected =
            k == 0 ? X.translation() : Eigen::Vector3d(X * robot.reflector_positions_m[k - 1]);
        const Eigen::Vector3d p(data->site_xpos[3 * sites[k]], data->site_xpos[3 * sites[k] + 1],
                                data->site_xpos[3 * sites[k] + 2]);
        worst = std::max(worst, (p - expected).norm());
      }
    }
    mj_deleteData(data);
    return worst;
  }
};

RobotDescription WithReflectors(RobotDescription robot) {
  robot.reflector_positions_m.clear();
  const double r = 0.06;
  for (size_t k = 0; k < robot.reflector_sites.size(); ++k) {
    const double a = 2.0 * 3.141592653589793 * static_cast<double>(k) / 3.0;
    robot.reflector_positions_m.emplace_back(r * std::cos(a), r * std::sin(a), 0.02);
  }
  return robot;
}

TEST_F(MjcfWriterTest, ADhTableCompilesToTheSameFlangeAndReflectors) {
  const RobotDescription kr5 = WithReflectors(RobotByName("kr5"));
  ASSERT_FALSE(kr5.reflector_sites.empty());
  EXPECT_LT(WorstSiteDifference(kr5), 1e-9);
}

TEST_F(MjcfWriterTest, AToolOffsetAndASeventhJointCompileToTheSameFlange) {
  EXPECT_LT(WorstSiteDifference(WithReflectors(RobotByName("panda"))), 1e-9);
}

TEST_F(MjcfWriterTest, AnIdentifiedChainCompilesToTheSameFlange) {
  RobotDescription ur5e = WithReflectors(RobotByName("ur5e"));
  const KinematicChain& c = ur5e.chain;
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> theta;
  for (int i = 0; i < c.num_joints(); ++i) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.translation() = Eigen::Vector3d(0.001 * i, -0.002, 0.0015);
    d.linear() = Eigen::AngleAxisd(0.003 * (i + 1), Eigen::Vector3d(1, 2, 3).normalized())
                     .toRotationMatrix();
    before.push_back(c.before_joint(i) * d);
    after.push_back(c.after_joint(i) * d.inverse());
    theta.push_back(c.theta_offset(i) + 0.001 * i);
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.003, -0.001, 0.002);
  ur5e.chain = KinematicChain::FromTransforms(before, after, theta, base, c.X_NT());
  EXPECT_LT(WorstSiteDifference(ur5e), 1e-9);
}

TEST_F(MjcfWriterTest, LimitsMotorsAndMassesAreTheFiles) {
  RobotDescription ur5e = WithReflectors(RobotByName("ur5e"));
  ur5e.link_masses_kg = Eigen::VectorXd::LinSpaced(6, 3.7, 0.25);
  const sim::MjModelPtr model = Compile(ur5e);
  for (int i = 0; i < ur5e.num_joints(); ++i) {
    const auto k = static_cast<size_t>(i);
    const int j = mj_name2id(model.get(), mjOBJ_JOINT, ur5e.joint_names[k].c_str());
    const int a = mj_name2id(model.get(), mjOBJ_ACTUATOR, ur5e.actuator_names[k].c_str());
    const int b = mj_name2id(model.get(), mjOBJ_BODY, ur5e.link_bodies[k].c_str());
    ASSERT_GE(j, 0);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    EXPECT_DOUBLE_EQ(model->jnt_range[2 * j + 1], ur5e.q_max_rad[i]);
    EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * a + 1], ur5e.tau_max_Nm[i]);
    EXPECT_NEAR(model->body_mass[b], ur5e.link_masses_kg[i], 1e-12);
  }
  RobotDescription wrong = ur5e;
  wrong.reflector_positions_m.pop_back();
  EXPECT_THROW(FormatMjcf(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::models
