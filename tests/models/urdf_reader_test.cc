// URDF in (models/description/urdf_reader.h): the chain read from a URDF
// puts the flange where the URDF's own joint-by-joint composition does, for
// every kind of axis and with fixed joints anywhere; a URDF the testbed wrote
// reads back to the same chain (the round trip, 1000 poses to 1e-9 m); a
// description file names a URDF and takes its limits, masses and names; bad
// URDF content is refused with one located message.

#include "models/description/urdf_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "models/description/robot_file.h"
#include "models/description/urdf_writer.h"
#include "tests/test_helpers.h"

namespace testbed::models {
namespace {

namespace fs = std::filesystem;

std::string DataFile(const std::string& name) {
  return std::string(TESTBED_TEST_DATA_DIR) + "/urdf/" + name;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with the first `from` replaced by `to` (empty if `from` is absent).
std::string Edit(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// A scratch folder per test process.
class UrdfReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("testbed_urdf_reader_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // The message ReadUrdfChain throws for `text` (empty if it reads).
  std::string Refusal(const std::string& text, const UrdfChainOptions& options) {
    try {
      ReadUrdfChain(Write("bad.urdf", text), options);
    } catch (const RobotFileError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

Eigen::Isometry3d Origin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  return testbed::testing::UrdfPose(xyz, rpy);
}

Eigen::Isometry3d Turn(const Eigen::Vector3d& axis, double q) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(q, axis.normalized()));
}

// axes.urdf composed by hand, as URDF defines it: parent → joint frame =
// origin, then the rotation about the axis; tool0 at q.
Eigen::Isometry3d AxesUrdfTool(const Eigen::VectorXd& q) {
  using V = Eigen::Vector3d;
  return Origin(V(0.1, 0, 0.05), V(0, 0, 0.3)) * Origin(V(0, 0, 0.2), V::Zero()) *
         Turn(V::UnitZ(), q[0]) * Origin(V(0, 0.05, 0.1), V(0.2, 0, 0)) * Turn(V::UnitY(), q[1]) *
         Origin(V(0.3, 0, 0), V::Zero()) * Turn(-V::UnitX(), q[2]) *
         Origin(V(0, 0, 0.05), V::Zero()) * Origin(V(0.1, 0.02, 0), V(0, 0.4, 0)) *
         Turn(V(0.6, 0, 0.8), q[3]) * Origin(V(0, 0, 0.12), V(0.1, -0.2, 0.3)) *
         Turn(-V::UnitZ(), q[4]) * Origin(V(0, 0, 0.08), V(3.14159265358979, 0, 0));
}

TEST_F(UrdfReaderTest, TheChainPutsTheFlangeWhereTheUrdfDoes) {
  const UrdfChain u = ReadUrdfChain(DataFile("axes.urdf"), {"base", "tool0"});
  ASSERT_EQ(u.chain.num_joints(), 5);
  EXPECT_EQ(u.joint_names, (std::vector<std::string>{"j1", "j2", "j3", "j4", "j5"}));
  EXPECT_EQ(u.link_names, (std::vector<std::string>{"l1", "l2", "l3", "l4", "l5"}));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  double worst_p = 0.0, worst_r = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q(5);
    for (int i = 0; i < 5; ++i) q[i] = angle(rng);
    const Eigen::Isometry3d want = AxesUrdfTool(q), got = u.chain.ToolPose(q);
    worst_p = std::max(worst_p, (want.translation() - got.translation()).norm());
    worst_r =
        std::max(worst_r, Eigen::AngleAxisd(want.linear().transpose() * got.linear()).angle());
  }
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_r, 1e-12);
  // The chain's joint frames are the URDF's child link frames.
  Eigen::VectorXd q = Eigen::VectorXd::Constant(5, 0.4);
  ChainData data = u.chain.MakeData();
  u.chain.Jacobian(q, &data);
  const Eigen::Vector3d axis_j4 = data.J_WT.block<3, 1>(3, 3);
  const Eigen::Isometry3d to_l3b =
      Origin({0.1, 0, 0.05}, {0, 0, 0.3}) * Origin({0, 0, 0.2}, Eigen::Vector3d::Zero()) *
      Turn(Eigen::Vector3d::UnitZ(), 0.4) * Origin({0, 0.05, 0.1}, {0.2, 0, 0}) *
      Turn(Eigen::Vector3d::UnitY(), 0.4) * Origin({0.3, 0, 0}, Eigen::Vector3d::Zero()) *
      Turn(-Eigen::Vector3d::UnitX(), 0.4) * Origin({0, 0, 0.05}, Eigen::Vector3d::Zero()) *
      Origin({0.1, 0.02, 0}, {0, 0.4, 0});
  EXPECT_LT((axis_j4 - to_l3b.linear() * Eigen::Vector3d(0.6, 0, 0.8)).norm(), 1e-12);
}

TEST_F(UrdfReaderTest, LimitsAndMovingMassesAreTheUrdfs) {
  const UrdfChain u = ReadUrdfChain(DataFile("axes.urdf"), {"base", "tool0"});
  EXPECT_DOUBLE_EQ(u.q_min_rad[0], -2.9);
  EXPECT_DOUBLE_EQ(u.q_max_rad[4], 3.0);
  EXPECT_TRUE(std::isnan(u.q_min_rad[2]) && std::isnan(u.q_max_rad[2]));  // continuous
  EXPECT_DOUBLE_EQ(u.dq_max_rad_s[2], 2.0);
  EXPECT_DOUBLE_EQ(u.tau_max_Nm[3], 30.0);
  // l2 carries the camera; l3 the spacer's l3b.
  EXPECT_DOUBLE_EQ(u.link_masses_kg[1], 1.75);
  EXPECT_DOUBLE_EQ(u.link_masses_kg[2], 1.75);
  EXPECT_DOUBLE_EQ(u.link_masses_kg[4], 0.5);
}

// FormatUrdf → ReadUrdfChain gives back the chain of every bundled robot
// (table chains, a rotated base on the YuMi's arms).
TEST_F(UrdfReaderTest, AWrittenUrdfReadsBackToTheSameChain) {
  for (const RobotDescription* robot : AllRobots()) {
    const std::string file = Write(robot->name + ".urdf", FormatUrdf(*robot));
    const UrdfChain u = ReadUrdfChain(file, {robot->base_body, UrdfFlangeLink(*robot)});
    ASSERT_EQ(u.chain.num_joints(), robot->num_joints()) << robot->name;
    EXPECT_EQ(u.joint_names, robot->joint_names);
    EXPECT_TRUE(u.q_min_rad.isApprox(robot->q_min_rad));
    EXPECT_TRUE(u.tau_max_Nm.isApprox(robot->tau_max_Nm));
    std::mt19937_64 rng(11);
    double worst = 0.0;
    for (int trial = 0; trial < 1000; ++trial) {
      Eigen::VectorXd q(robot->num_joints());
      for (int i = 0; i < q.size(); ++i) {
        q[i] =
            std::uniform_real_distribution<double>(robot->q_min_rad[i], robot->q_max_rad[i])(rng);
      }
      const Eigen::Isometry3d a = robot->chain.ToolPose(q), b = u.chain.ToolPose(q);
      worst = std::max({worst, (a.translation() - b.translation()).norm(),
                        Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle()});
    }
    EXPECT_LT(worst, 1e-9) << robot->name;
  }
}

TEST_F(UrdfReaderTest, ATipMustBeNamedWhenThereAreSeveral) {
  const std::string text = Read(DataFile("axes.urdf"));
  const std::string why = Refusal(text, {"base", ""});
  EXPECT_NE(why.find("several tips below 'base' (camera, tool0)"), std::string::npos) << why;
  EXPECT_NE(why.find("urdf.tip_link"), std::string::npos) << why;
  EXPECT_NE(Refusal(text, {"base", "gripper"}).find("no link 'gripper' (urdf.tip_link)"),
            std::string::npos);
  EXPECT_NE(Refusal(text, {"l4", "camera"}).find("link 'camera' is not below link 'l4'"),
            std::string::npos);
}

// Each refusal names the file and the <joint>'s line.
TEST_F(UrdfReaderTest, UnsupportedJointsAreRefusedAtTheirLine) {
  std::string text = Read(DataFile("axes.urdf"));
  const size_t j3 = text.find("<joint name=\"j3\"");
  ASSERT_NE(j3, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + j3, '\n'));
  const std::string at = "bad.urdf:" + std::to_string(line) + ": joint 'j3'";

  const std::string mimic = Edit(text, "<axis xyz=\"-1 0 0\"/>",
                                 "<axis xyz=\"-1 0 0\"/><mimic joint=\"j2\" multiplier=\"1\"/>");
  std::string why = Refusal(mimic, {"base", "tool0"});
  EXPECT_NE(why.find(at + " mimics 'j2'"), std::string::npos) << why;

  const std::string prismatic =
      Edit(Edit(text, "type=\"continuous\"", "type=\"prismatic\""),
           "<limit velocity=\"2\" effort=\"60\"/>",
           "<limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/>");
  why = Refusal(prismatic, {"base", "tool0"});
  EXPECT_NE(why.find(at + " is prismatic"), std::string::npos) << why;

  why = Refusal(
      "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\">"
      "</robot>",
      {});
  EXPECT_NE(why.find("bad.urdf:1: not well-formed XML"), std::string::npos) << why;
  why = Refusal(
      "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"/>"
      "</robot>",
      {});
  EXPECT_NE(why.find("bad.urdf: not a URDF urdfdom reads"), std::string::npos) << why;
  why = Refusal("<robot name=\"x\"><link name=\"a\"/></robot>", {});
  EXPECT_NE(why.find("no revolute or continuous joint between 'a' and 'a'"), std::string::npos)
      << why;
}

// What urdfdom would link into pointers that own each other (and leak), or
// what would make a chain of numbers no controller can use, is refused at
// the joint's line before it gets there.
TEST_F(UrdfReaderTest, ABrokenTreeOrNumbersAreRefusedAtTheJointsLine) {
  const std::string text = Read(DataFile("axes.urdf"));
  const auto refused = [&](const std::string& edited, const std::string& expected) {
    const std::string why = Refusal(edited, {"base", "tool0"});
    EXPECT_NE(why.find(expected), std::string::npos) << why;
  };
  const std::string j2_child = "<parent link=\"l1\"/><child link=\"l2\"/>";
  refused(Edit(text, j2_child, "<parent link=\"l1\"/><child link=\"l1\"/>"),
          "bad.urdf:27: joint 'j2': its child link is its parent link 'l1'");
  refused(Edit(text, j2_child, "<parent link=\"l1\"/><child link=\"l3\"/>"),
          "bad.urdf:37: joint 'j3': link 'l3' is already the child of the joint at line 27");
  refused(Edit(text, j2_child, "<parent link=\"l5\"/><child link=\"l2\"/>"),
          "the joints form a cycle through link");
  refused(Edit(text, "<origin xyz=\"0 0.05 0.1\"", "<origin xyz=\"0 1e308 0.1\""),
          "bad.urdf:27: joint 'j2': expected an <origin> of finite numbers, within 10 km");
  refused(Edit(text, "lower=\"-2\" upper=\"2\"", "lower=\"2\" upper=\"-2\""),
          "bad.urdf:27: joint 'j2': expected <limit> lower <= upper, both finite");
  refused(Edit(text, "<joint name=\"j2\"", "<joint name=\"j 2\""),
          "bad.urdf:27: joint 'j 2': expected names of printable ASCII without spaces");
}

// A description file with a `urdf:` block: the URDF's chain, limits,
// masses and names; what the URDF lacks (accelerations, gains, the
// continuous joint's range) from the file.
TEST_F(UrdfReaderTest, ADescriptionFileTakesItsChainFromTheUrdf) {
  const RobotDescription r = LoadRobotDescription(DataFile("axes_arm.yaml"));
  EXPECT_EQ(r.name, "axes_arm");
  ASSERT_EQ(r.num_joints(), 5);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(5, 0.3);
  EXPECT_LT((r.chain.ToolPose(q).translation() - AxesUrdfTool(q).translation()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(r.q_min_rad[0], -2.9);
  EXPECT_DOUBLE_EQ(r.q_min_rad[2], -2.9670597283903604);  // from the file
  EXPECT_DOUBLE_EQ(r.dq_max_rad_s[3], 2.5);
  EXPECT_DOUBLE_EQ(r.tau_max_Nm[0], 150.0);
  EXPECT_EQ(r.base_body, "base");
  EXPECT_EQ(r.link_bodies.back(), "l5");
  EXPECT_EQ(r.joint_names.front(), "j1");
  EXPECT_EQ(r.actuator_names.front(), "j1_motor");
  EXPECT_EQ(r.flange_site, "axes_arm_flange");
  ASSERT_EQ(r.reflector_sites.size(), 3u);
  EXPECT_EQ(r.reflector_sites[2], "axes_arm_reflector3");
  EXPECT_DOUBLE_EQ(r.link_masses_kg[1], 1.75);
  EXPECT_TRUE(r.q_home_rad.isZero());
}

TEST_F(UrdfReaderTest, WhatTheUrdfLacksMustBeInTheFile) {
  const std::string yaml = Read(DataFile("axes_arm.yaml"));
  const std::string urdf = fs::absolute(DataFile("axes.urdf")).string();
  const auto refusal = [&](const std::string& text) {
    try {
      LoadRobotDescription(Write("arm.yaml", Edit(text, "file: axes.urdf", "file: " + urdf)));
    } catch (const RobotFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string why = refusal(Edit(yaml, "  q_min_rad:", "#  q_min_rad:"));
  EXPECT_NE(why.find("the URDF gives joint 3 no lower limit: give q_min_deg or q_min_rad"),
            std::string::npos)
      << why;
  why = refusal(Edit(yaml, "  ddq_max_rad_s2:", "#  ddq_max_rad_s2:"));
  EXPECT_NE(why.find("missing required key ddq_max_deg_s2 or ddq_max_rad_s2"), std::string::npos)
      << why;
  EXPECT_NE(refusal(Edit(yaml, "urdf:", "kinematics: {joints: []}\nurdf:"))
                .find("give either kinematics or urdf"),
            std::string::npos);
  EXPECT_NE(refusal(Edit(yaml, "tip_link: tool0", "tip_link: nowhere"))
                .find("no link 'nowhere' (urdf.tip_link)"),
            std::string::npos);
}

}  // namespace
}  // namespace testbed::models
