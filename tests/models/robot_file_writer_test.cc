// The description writer: a written file reads back as the same robot, both
// for a convention table and for the general `transforms` rows that a
// calibration's identified chain (KinematicChain::FromTransforms) needs.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "models/description/robot_file.h"
#include "models/description/robot_file_writer.h"
#include "models/kinematics/elementary_transforms.h"
#include "tests/test_helpers.h"

namespace testbed::models {
namespace {

using testbed::testing::MatricesNear;

RobotDescription WriteAndRead(const RobotDescription& robot, const std::string& file_name) {
  // The process id keeps concurrent test runs apart.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + file_name);
  {
    std::ofstream out(path);
    out << FormatRobotDescription(robot, {{"written by robot_file_writer_test"}});
  }
  RobotDescription read = LoadRobotDescription(path.string());
  std::filesystem::remove(path);
  return read;
}

Eigen::Isometry3d RandomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-3.1, 3.1), length(-0.4, 0.4);
  return PoseFromXyzRpy({length(rng), length(rng), length(rng)},
                        {angle(rng), angle(rng), angle(rng)});
}

void ExpectSameForwardKinematics(const KinematicChain& a, const KinematicChain& b,
                                 const RobotDescription& robot, std::mt19937_64& rng) {
  ASSERT_EQ(a.num_joints(), b.num_joints());
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(a.num_joints());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(rng);
    }
    EXPECT_TRUE(MatricesNear(a.ToolPose(q).matrix(), b.ToolPose(q).matrix(), 1e-12));
  }
}

TEST(RobotFileWriterTest, TransformsRowsReadBackAsTheSameChain) {
  std::mt19937_64 rng(7);
  RobotDescription robot = Panda();
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> theta;
  for (int i = 0; i < robot.num_joints(); ++i) {
    before.push_back(RandomPose(rng));
    after.push_back(RandomPose(rng));
    theta.push_back(std::uniform_real_distribution<double>(-0.1, 0.1)(rng));
  }
  // One exact pure translation, which must stay one.
  after[2] = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.316));
  robot.chain =
      KinematicChain::FromTransforms(before, after, theta, RandomPose(rng), RandomPose(rng));
  const RobotDescription read = WriteAndRead(robot, "robot_file_writer_transforms.yaml");
  EXPECT_TRUE(read.chain.joints().empty());
  ExpectSameForwardKinematics(robot.chain, read.chain, robot, rng);
  EXPECT_EQ(read.chain.after_joint(2).matrix(), after[2].matrix());
  for (int i = 0; i < robot.num_joints(); ++i) EXPECT_EQ(read.chain.theta_offset(i), theta[i]);
}

TEST(RobotFileWriterTest, EveryBundledRobotReadsBackExactly) {
  std::mt19937_64 rng(11);
  for (const RobotDescription* bundled : AllRobots()) {
    SCOPED_TRACE(bundled->name);
    const RobotDescription read =
        WriteAndRead(*bundled, "robot_file_writer_" + bundled->name + ".yaml");
    EXPECT_EQ(read.name, bundled->name);
    ASSERT_EQ(read.chain.joints().size(), bundled->chain.joints().size());
    for (size_t i = 0; i < read.chain.joints().size(); ++i) {
      const JointGeometry& a = read.chain.joints()[i];
      const JointGeometry& b = bundled->chain.joints()[i];
      EXPECT_EQ(a.convention, b.convention);
      EXPECT_EQ(a.a_m, b.a_m);
      EXPECT_EQ(a.alpha_rad, b.alpha_rad);
      EXPECT_EQ(a.d_m, b.d_m);
      EXPECT_EQ(a.theta_offset_rad, b.theta_offset_rad);
      EXPECT_EQ(a.beta_rad, b.beta_rad);
    }
    ExpectSameForwardKinematics(read.chain, bundled->chain, *bundled, rng);
    EXPECT_EQ(read.q_min_rad, bundled->q_min_rad);
    EXPECT_EQ(read.q_max_rad, bundled->q_max_rad);
    EXPECT_EQ(read.dq_max_rad_s, bundled->dq_max_rad_s);
    EXPECT_EQ(read.ddq_max_rad_s2, bundled->ddq_max_rad_s2);
    EXPECT_EQ(read.tau_max_Nm, bundled->tau_max_Nm);
    EXPECT_EQ(read.q_home_rad, bundled->q_home_rad);
    EXPECT_EQ(read.kp_Nm_per_rad, bundled->kp_Nm_per_rad);
    EXPECT_EQ(read.kd_Nms_per_rad, bundled->kd_Nms_per_rad);
    EXPECT_EQ(read.model_files, bundled->model_files);
    EXPECT_EQ(read.base_body, bundled->base_body);
    EXPECT_EQ(read.flange_site, bundled->flange_site);
    EXPECT_EQ(read.link_bodies, bundled->link_bodies);
    EXPECT_EQ(read.joint_names, bundled->joint_names);
    EXPECT_EQ(read.actuator_names, bundled->actuator_names);
    EXPECT_EQ(read.reflector_sites, bundled->reflector_sites);
    EXPECT_TRUE(read.reflector_positions_m.empty());
    EXPECT_EQ(read.link_masses_kg.size(), 0);
    ASSERT_EQ(read.controller_angles.size(), bundled->controller_angles.size());
    for (const auto& [name, c] : bundled->controller_angles) {
      EXPECT_EQ(read.controller_angles.at(name).sign, c.sign);
      EXPECT_EQ(read.controller_angles.at(name).offset_rad, c.offset_rad);
    }
  }
}

// What `testbed mjcf` reads beyond the names reads back too.
TEST(RobotFileWriterTest, TheGenerationKeysReadBackExactly) {
  RobotDescription robot = RobotByName("ur5e");
  robot.reflector_positions_m = {
      {0.07, 0.0, 0.03}, {-0.035, 0.0606218, 0.03}, {-0.035, -0.0606218, 0.03}};
  robot.link_radius_m = 0.05;
  robot.link_masses_kg = Eigen::VectorXd::LinSpaced(6, 3.7, 0.25);
  const RobotDescription read = WriteAndRead(robot, "robot_file_writer_generation.yaml");
  EXPECT_EQ(read.reflector_positions_m, robot.reflector_positions_m);
  EXPECT_EQ(read.link_radius_m, robot.link_radius_m);
  EXPECT_EQ(read.link_masses_kg, robot.link_masses_kg);
}

// Names with YAML's flow and comment characters (element names allow them)
// are quoted, so the file reads back to the same names (found by the
// description fuzzer: `name: a/xes_ar}` made `[a/xes_ar}_reflector1, …]`
// unreadable); YAML's words stay strings.
TEST(RobotFileWriterTest, NamesWithYamlSyntaxReadBackExactly) {
  RobotDescription robot = RobotByName("ur5e");
  robot.name = "a/xes_ar}";
  robot.flange_site = "a/x}_flange";
  robot.base_body = "null";
  robot.joint_names[0] = "j[1],#x:y";
  robot.reflector_sites = {"r\\1", "-r2", "{r3}"};
  const RobotDescription read = WriteAndRead(robot, "robot_file_writer_names.yaml");
  EXPECT_EQ(read.name, robot.name);
  EXPECT_EQ(read.flange_site, robot.flange_site);
  EXPECT_EQ(read.base_body, robot.base_body);
  EXPECT_EQ(read.joint_names, robot.joint_names);
  EXPECT_EQ(read.reflector_sites, robot.reflector_sites);
}

}  // namespace
}  // namespace testbed::models
