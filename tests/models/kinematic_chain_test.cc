// The project's kinematics: each convention equals its textbook matrix, and
// the geometric Jacobian equals central differences of forward kinematics.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/kinematics/elementary_transforms.h"
#include "models/kinematics/kinematic_chain.h"
#include "models/description/robot_catalog.h"
#include "tests/test_helpers.h"

namespace testbed::models {
namespace {

using testbed::testing::kCentralDifferenceStep;
using testbed::testing::kCentralDifferenceTol;
using testbed::testing::MatricesNear;

// Seed 002 eq. 1 (= seed 004 eq. 2.27), written out entry by entry.
Eigen::Matrix4d DhMatrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -ca * st, sa * st, a * ct,  //
      st, ca * ct, -sa * ct, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return A;
}

// Craig's modified DH, written out entry by entry.
Eigen::Matrix4d MdhMatrix(double alpha, double a, double theta, double d) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,    //
      0, 0, 0, 1;
  return A;
}

TEST(JointTransformTest, DenavitHartenbergMatchesSeedEquation1) {
  const JointGeometry j{JointConvention::kDenavitHartenberg, 0.27, 0.4, 0.335, 0.3, 0.0};
  EXPECT_TRUE(
      MatricesNear(DhMatrix(0.7 + 0.3, 0.335, 0.27, 0.4), JointTransform(j, 0.7).matrix(), 1e-15));
}

TEST(JointTransformTest, ModifiedDenavitHartenbergMatchesCraig) {
  const JointGeometry j{JointConvention::kModifiedDenavitHartenberg, 0.0825, -1.2, 0.316, 0.0, 0.0};
  EXPECT_TRUE(
      MatricesNear(MdhMatrix(-1.2, 0.0825, -0.4, 0.316), JointTransform(j, -0.4).matrix(), 1e-15));
}

TEST(JointTransformTest, HayatiIsDhTimesRotYBeta) {
  // Seed 002 eq. 5: A = Tz(d)·Rz(θ)·Tx(a)·Rx(α)·Ry(β), with Ry as eq. 4.
  const double beta = 0.02;
  const JointGeometry j{JointConvention::kHayati, 0.27, 0.1, 0.0, 0.2, beta};
  Eigen::Matrix4d Ry = Eigen::Matrix4d::Identity();
  Ry(0, 0) = std::cos(beta);
  Ry(0, 2) = std::sin(beta);
  Ry(2, 0) = -std::sin(beta);
  Ry(2, 2) = std::cos(beta);
  EXPECT_TRUE(MatricesNear(DhMatrix(0.5 + 0.2, 0.0, 0.27, 0.1) * Ry,
                           JointTransform(j, 0.5).matrix(), 1e-15));
}

TEST(KinematicChainTest, ChainIsBaseTimesJointsTimesTool) {
  const KinematicChain& nominal = Kr5().chain;
  const Eigen::Isometry3d base = PoseFromXyzRpy({0.1, -1.5, 0.02}, {0.01, -0.02, 0.3});
  const Eigen::Isometry3d tool = PoseFromXyzRpy({0.0, 0.01, 0.05}, {0.0, 0.1, 0.0});
  const KinematicChain chain(nominal.joints(), base, tool);
  Eigen::VectorXd q(6);
  q << 0.1, -1.2, 0.4, 0.9, -0.5, 2.0;
  Eigen::Isometry3d expected = base;
  for (int i = 0; i < 6; ++i) expected = expected * JointTransform(chain.joints()[i], q[i]);
  expected = expected * tool;
  EXPECT_TRUE(MatricesNear(expected.matrix(), chain.ToolPose(q).matrix(), 1e-14));
}

TEST(KinematicChainTest, RejectsWrongJointCount) {
  const KinematicChain& chain = Panda().chain;
  ChainData data = chain.MakeData();
  EXPECT_THROW(chain.ForwardKinematics(Eigen::VectorXd::Zero(6), &data), std::invalid_argument);
}

// Central differences of FK: linear rows from the position, angular rows
// from the rotation increment R(q+h)·R(q−h)ᵀ ≈ I + 2h·[ω]×.
Eigen::MatrixXd NumericJacobian(const KinematicChain& chain, const Eigen::VectorXd& q) {
  const double h = kCentralDifferenceStep;
  Eigen::MatrixXd J(6, chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Xp = chain.ToolPose(qp);
    const Eigen::Isometry3d Xm = chain.ToolPose(qm);
    J.block<3, 1>(0, i) = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd delta(Eigen::Matrix3d(Xp.linear() * Xm.linear().transpose()));
    J.block<3, 1>(3, i) = delta.angle() * delta.axis() / (2 * h);
  }
  return J;
}

class JacobianTest : public ::testing::TestWithParam<const RobotDescription*> {};

TEST_P(JacobianTest, EqualsCentralDifferences) {
  const RobotDescription& robot = *GetParam();
  KinematicChain chain = robot.chain;
  chain.set_base(PoseFromXyzRpy({0.3, -0.2, 0.1}, {0.2, 0.1, -0.4}));
  chain.set_tool(PoseFromXyzRpy({0.01, 0.02, 0.1}, {0.0, 0.0, 0.3}));
  std::mt19937_64 rng(7);
  ChainData data = chain.MakeData();
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(robot.num_joints());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(rng);
    }
    chain.Jacobian(q, &data);
    ASSERT_TRUE(MatricesNear(NumericJacobian(chain, q), data.J_WT, kCentralDifferenceTol))
        << robot.name << " trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, JacobianTest, ::testing::ValuesIn(AllRobots()),
                         [](const auto& param_info) { return param_info.param->name; });

TEST(RobotCatalogTest, SeedTablesAreEncoded) {
  // Seed 001's nominal lengths.
  const auto& p = Panda().chain.joints();
  EXPECT_EQ(p[0].d_m, 0.333);
  EXPECT_EQ(p[2].d_m, 0.316);
  EXPECT_EQ(p[3].a_m, 0.0825);
  EXPECT_EQ(p[4].a_m, -0.0825);
  EXPECT_EQ(p[4].d_m, 0.384);
  EXPECT_EQ(p[6].a_m, 0.088);
  // Seed 002 Table 1.
  const auto& k = Kr5().chain.joints();
  EXPECT_EQ(k[0].d_m, 0.335);
  EXPECT_EQ(k[0].a_m, 0.075);
  EXPECT_EQ(k[1].a_m, 0.270);
  EXPECT_EQ(k[1].convention, JointConvention::kHayati);
  EXPECT_NEAR(k[2].theta_offset_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(k[2].a_m, 0.090);
  EXPECT_EQ(k[3].d_m, 0.295);
  EXPECT_NEAR(k[4].theta_offset_rad, M_PI, 1e-15);
  EXPECT_EQ(k[5].d_m, 0.080);
  // Seed 004 Table 3.1 and 3.2 (ABB joint 7 is the third hinge).
  const RobotDescription& y = YumiRight();
  EXPECT_EQ(y.chain.joints()[2].d_m, 0.2465);
  EXPECT_EQ(y.chain.joints()[4].d_m, 0.265);
  EXPECT_EQ(y.chain.joints()[5].a_m, -0.027);
  EXPECT_EQ(y.joint_names[2], "yumi_r_joint7");
  EXPECT_NEAR(y.q_min_rad[3], -123.5 * M_PI / 180, 1e-15);
  EXPECT_NEAR(y.q_max_rad[5], 138.0 * M_PI / 180, 1e-15);
  for (const RobotDescription* r : AllRobots()) {
    for (int i = 0; i < r->num_joints(); ++i) {
      EXPECT_LE(r->q_min_rad[i], r->q_home_rad[i]) << r->name << " joint " << i;
      EXPECT_GE(r->q_max_rad[i], r->q_home_rad[i]) << r->name << " joint " << i;
    }
  }
}

TEST(RobotCatalogTest, UnknownRobotNamesTheChoices) {
  try {
    RobotByName("ur5");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kr5, panda, ur5e, yumi_left, yumi_right"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace testbed::models
