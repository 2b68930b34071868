// Thermal drift: every link offset and site of the robot scales by 1 + g,
// g = α·ΔT·(1 − exp(−t/τ)), and the joint rotations do not change, so a
// point on the robot, seen from its base, scales by exactly 1 + g — alone
// and on top of joint eccentricities (whose hook rewrites the links every
// step); the same time twice does not compound.

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "sim/joint_eccentricity.h"
#include "sim/thermal_drift.h"
#include "sim/world.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

class ThermalDriftTest : public testbed::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    World::Options o;
    o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/kr5.xml";
    world_ = std::make_unique<World>(o);
    site_ = mj_name2id(world_->model(), mjOBJ_SITE, "kr5_target");
    ASSERT_GE(site_, 0);
  }
  // The target in the robot's base frame.
  Eigen::Vector3d Target() const {
    const Eigen::Vector3d p_W(world_->data()->site_xpos + 3 * site_);
    return world_->BasePose(world_->Robot("kr5")).inverse() * p_W;
  }
  void WarmTo(double t_s) {
    world_->mutable_data()->time = t_s;
    world_->Forward();
  }
  std::unique_ptr<World> world_;
  int site_ = -1;
};

TEST_F(ThermalDriftTest, APointOnTheRobotScalesByTheGrowth) {
  const RobotBinding& robot = world_->Robot("kr5");
  Eigen::VectorXd q(6);
  q << 0.3, 1.2, -1.4, 0.5, 1.1, -0.7;
  world_->SetJointState(robot, q, Eigen::VectorXd::Zero(6));
  const Eigen::Vector3d cold = Target();
  auto drift =
      std::make_shared<ThermalDrift>(*world_, robot, ThermalDriftOptions{23e-6, 10.0, 100.0});
  ThermalDrift::Install(*world_, drift);
  WarmTo(0.0);
  EXPECT_LT((Target() - cold).norm(), 1e-15);
  const double g = 23e-6 * 10.0 * (1.0 - std::exp(-1.0));
  EXPECT_DOUBLE_EQ(drift->Growth(100.0), g);
  WarmTo(100.0);
  EXPECT_LT((Target() - (1.0 + g) * cold).norm(), 1e-14);
  WarmTo(100.0);  // again: scaled from the kept poses, not compounded
  EXPECT_LT((Target() - (1.0 + g) * cold).norm(), 1e-14);
}

TEST_F(ThermalDriftTest, ItScalesTheEccentricLinksToo) {
  const RobotBinding& robot = world_->Robot("kr5");
  std::vector<JointMotionErrors> errors(6);
  for (int j = 0; j < 6; ++j) {
    errors[static_cast<size_t>(j)].errors[kDeltaX].offset = 1e-4 * (j + 1);
    errors[static_cast<size_t>(j)].errors[kEpsilonY].terms = {{2e-4, kTwoPi, 0.3 * j}};
  }
  JointEccentricity::Install(*world_, std::make_shared<JointEccentricity>(
                                          *world_, robot, robot.description->chain, errors));
  ThermalDrift::Install(*world_, std::make_shared<ThermalDrift>(
                                     *world_, robot, ThermalDriftOptions{23e-6, 10.0, 0.0}));
  Eigen::VectorXd q(6);
  q << -0.4, 1.5, -1.2, 0.2, 0.9, 0.4;
  world_->SetJointState(robot, q, Eigen::VectorXd::Zero(6));
  const Eigen::Vector3d warm = Target();  // τ = 0: the whole rise at once
  // The same pose without the drift: a world with the eccentricities alone.
  World::Options o;
  o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/kr5.xml";
  World plain(o);
  JointEccentricity::Install(plain,
                             std::make_shared<JointEccentricity>(plain, plain.Robot("kr5"),
                                                                 robot.description->chain, errors));
  plain.SetJointState(plain.Robot("kr5"), q, Eigen::VectorXd::Zero(6));
  const Eigen::Vector3d p_W(plain.data()->site_xpos + 3 * site_);
  const Eigen::Vector3d eccentric = plain.BasePose(plain.Robot("kr5")).inverse() * p_W;
  EXPECT_LT((warm - (1.0 + 23e-5) * eccentric).norm(), 1e-14);
}

}  // namespace
}  // namespace testbed::sim
