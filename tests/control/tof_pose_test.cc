// The platform in models/yumi_head.xml against the nominal design
// (models/kinematics/camera_platform.h), and the §2.7 pose formulas against
// the geometry MuJoCo's rangefinders see: the head is displaced by a known
// pose, the noise-free ranges are read, and PoseFromRanges must recover the
// displacement (exactly for translations and for single-axis tilts of the
// flat plates, to first order otherwise).

#include "control/tof_pose.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "models/kinematics/camera_platform.h"
#include "models/description/robot_catalog.h"
#include "sim/neck_drive.h"
#include "sim/world.h"
#include "tests/test_helpers.h"
#include "tests/control/yumi_head_world.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::control {
namespace {

using testbed::testing::MatricesNear;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

class PlatformModelTest : public testbed::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    world_ = testbed::testing::YumiHeadWorldAtStart();
    q_ = testbed::testing::YumiFollowStartQ();
  }
  Eigen::Isometry3d X_WP() const {
    const sim::RobotBinding& r = world_->Robot("yumi_right");
    return world_->FlangePose(r) * models::YumiCameraPlatform().X_FP;
  }
  // Places the head at X_WP · Tz(−0.04) · δ and returns the noise-free pose.
  Pose6 MeasureWithHeadAt(const Eigen::Isometry3d& delta) {
    const sim::NeckDrive head(world_->model(), "head");
    Eigen::Isometry3d X_PH0 = Eigen::Isometry3d::Identity();
    X_PH0.translation() = Eigen::Vector3d(0, 0, -0.04);
    head.Teleport(world_->model(), world_->mutable_data(), X_WP() * X_PH0 * delta);
    world_->Forward();
    std::array<double, 7> r{};
    for (int i = 0; i < 7; ++i) {
      const int id =
          mj_name2id(world_->model(), mjOBJ_SENSOR,
                     models::YumiCameraPlatform().sensors[static_cast<size_t>(i)].site.c_str());
      r[static_cast<size_t>(i)] = world_->data()->sensordata[world_->model()->sensor_adr[id]];
      EXPECT_GT(r[static_cast<size_t>(i)], 0.0) << "sensor " << i << " misses the head";
    }
    return PoseFromRanges(models::YumiCameraPlatform(), r);
  }
  std::unique_ptr<sim::World> world_;
  Eigen::VectorXd q_;
};

// The MJCF platform body sits at flange·X_FP and its sites where the design
// says, rays along their +z; the flange itself is still the chain's
// (kinematics unchanged by the payload). 1e-9: two exact compositions.
TEST_F(PlatformModelTest, SitesAndFrameMatchTheDesign) {
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  const sim::RobotBinding& r = world_->Robot("yumi_right");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const models::RobotDescription& arm = models::YumiRight();
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = arm.q_min_rad[i] + u(rng) * (arm.q_max_rad[i] - arm.q_min_rad[i]);
    world_->SetJointState(r, q, Eigen::VectorXd::Zero(7));
    models::KinematicChain chain = arm.chain;
    chain.set_base(world_->BasePose(r));
    const Eigen::Isometry3d X_WF = chain.ToolPose(q);
    EXPECT_TRUE(MatricesNear(X_WF.matrix(), world_->FlangePose(r).matrix(), 1e-9));
    const Eigen::Isometry3d X_WP = X_WF * models::YumiCameraPlatform().X_FP;
    const int body = mj_name2id(m, mjOBJ_BODY, "yumi_r_platform");
    EXPECT_TRUE(MatricesNear(X_WP.translation(), Eigen::Vector3d(d->xpos + 3 * body), 1e-9));
    for (const models::TofMount& s : models::YumiCameraPlatform().sensors) {
      const int site = mj_name2id(m, mjOBJ_SITE, s.site.c_str());
      ASSERT_GE(site, 0) << s.site;
      EXPECT_EQ(m->site_bodyid[site], body);
      EXPECT_TRUE(MatricesNear(X_WP * s.p_PS, Eigen::Vector3d(d->site_xpos + 3 * site), 1e-9));
      const Eigen::Vector3d z(d->site_xmat[9 * site + 2], d->site_xmat[9 * site + 5],
                              d->site_xmat[9 * site + 8]);
      EXPECT_TRUE(MatricesNear(X_WP.linear() * s.ray_P, z, 1e-9));
    }
  }
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

// Pure translations of the (flat-plated) head: x, y, z change by exactly the
// displacement, the angles not at all. 1 nm: MuJoCo's ray-box arithmetic.
TEST_F(PlatformModelTest, TranslationsAreRecoveredExactly) {
  const Pose6 p0 = MeasureWithHeadAt(Eigen::Isometry3d::Identity());
  for (int axis = 0; axis < 3; ++axis) {
    for (double delta : {-0.012, 0.007}) {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      t[axis] = delta;
      const Pose6 p = MeasureWithHeadAt(Translation(t));
      Pose6 expected = p0;
      expected[axis] += delta;
      EXPECT_TRUE(MatricesNear(expected, p, 1e-9)) << "axis " << axis << " delta " << delta;
    }
  }
}

// A tilt about one platform axis: the pair measuring it sees a plane tilted
// by exactly that angle, so θ = arctan((a − b)/y) is exact (eq. 2.37); the
// other quantities move only by the pivot offset (the skull centre is 0.04 m
// below the plane and the plates ~0.09 m out): second order in the angle for
// the other angles, ≤ 0.1 m·angle for the positions.
TEST_F(PlatformModelTest, SingleAxisTiltsAreRecoveredByThePairs) {
  const Pose6 p0 = MeasureWithHeadAt(Eigen::Isometry3d::Identity());
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ()};
  for (int a = 0; a < 3; ++a) {
    for (double angle : {-4.0 * kDeg, 2.5 * kDeg}) {
      Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
      R.linear() = Eigen::AngleAxisd(angle, axes[a]).toRotationMatrix();
      const Pose6 d = MeasureWithHeadAt(R) - p0;
      EXPECT_NEAR(d[3 + a], angle, 1e-9) << "axis " << a;
      for (int b = 0; b < 3; ++b) {
        if (b != a) {
          EXPECT_LT(std::abs(d[3 + b]), angle * angle) << "axis " << a << " other " << b;
        }
        EXPECT_LT(std::abs(d[b]), 0.1 * std::abs(angle)) << "axis " << a << " position " << b;
      }
    }
  }
}

// Combined small pose: first-order agreement with the summed single-axis
// effects (linearity), error O(δ²).
TEST_F(PlatformModelTest, SmallCombinedPosesAreLinear) {
  const Pose6 p0 = MeasureWithHeadAt(Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X = Translation(Eigen::Vector3d(0.002, -0.001, 0.0015));
  X.linear() = (Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.008, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.012, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  const Pose6 d = MeasureWithHeadAt(X) - p0;
  EXPECT_NEAR(d[3], 0.012, 5e-4);
  EXPECT_NEAR(d[4], -0.008, 5e-4);
  EXPECT_NEAR(d[5], 0.01, 5e-4);
}

// Fails the test on any MuJoCo warning.
class Table41 : public testbed::testing::MujocoTest {};

TEST_F(Table41, SigmaIsTheThesisTable) {
  const Pose6 s = Table41Sigma();
  EXPECT_DOUBLE_EQ(s[0], 7.8675e-4);
  EXPECT_DOUBLE_EQ(s[4], 1.0418e-1);
}

}  // namespace
}  // namespace testbed::control
