// NeckDrive (sim/neck_drive.h) on the free head of models/yumi_head.xml:
// with nothing touching it the head follows a scripted move closely (the
// feedforward and gravity compensation leave the spring unloaded); a steady
// external wrench W displaces it by W/stiffness; Teleport places it; invalid
// options and bodies throw.

#include "sim/neck_drive.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mujoco_adapter/mujoco_handles.h"
#include "mujoco_adapter/mujoco_pose.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/test_helpers.h"

namespace testbed::sim {
namespace {

using Vector6d = NeckDrive::Vector6d;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string HeadModelPath() { return std::string(TESTBED_MODELS_DIR) + "/yumi_head.xml"; }

// Far to the robot's right, out of the arm's reach with the platform (< 0.8
// m from its shoulder), so that the unactuated arm, which sags under gravity,
// cannot touch the head; 0.26 m up as in the model, the skull 0.14 m above
// the floor.
Eigen::Isometry3d FreeStartPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.4, -1.4, 0.26);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

bool HeadTouchesAnything(const mjModel* m, const mjData* d, int head) {
  for (int i = 0; i < d->ncon; ++i) {
    if (m->geom_bodyid[d->contact[i].geom1] == head || m->geom_bodyid[d->contact[i].geom2] == head)
      return true;
  }
  return false;
}

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A * B.transpose()).angle();
}

class NeckDriveTest : public testbed::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    model_ = LoadModel(HeadModelPath());
    data_.reset(mj_makeData(model_.get()));
  }
  MjModelPtr model_;
  MjDataPtr data_;
};

// A quintic blend of 40 mm along a diagonal with a simultaneous 10° turn about
// a fixed oblique axis, in 0.5 s, with its analytic velocity and acceleration.
struct QuinticMove {
  Eigen::Isometry3d start;
  Eigen::Vector3d distance = Eigen::Vector3d(0.02, -0.03, 0.02).normalized() * 0.040;
  Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.5, 0.8).normalized();
  double angle_rad = 10.0 * kDeg;
  double duration_s = 0.5;

  void At(double t, Eigen::Isometry3d* X, Vector6d* twist, Vector6d* accel) const {
    const double T = duration_s;
    const double tau = std::clamp(t / T, 0.0, 1.0);
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    const bool moving = t > 0.0 && t < T;
    const double ds = moving ? 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / T : 0.0;
    const double dds = moving ? 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T) : 0.0;
    *X = start;
    X->translation() += s * distance;
    X->linear() = Eigen::AngleAxisd(s * angle_rad, axis) * start.linear();
    *twist << ds * distance, ds * angle_rad * axis;
    *accel << dds * distance, dds * angle_rad * axis;
  }
};

TEST_F(NeckDriveTest, FollowsAScriptedMoveWithoutContact) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  NeckDrive neck(m, "head");
  QuinticMove move;
  move.start = FreeStartPose();
  neck.Teleport(m, d, move.start);
  mj_forward(m, d);

  double max_position_error_m = 0.0, max_angle_error_rad = 0.0, max_neck_force_N = 0.0;
  const double t_begin = -0.2, t_end = move.duration_s + 0.5;  // at rest before and after
  Eigen::Isometry3d X_target;
  Vector6d twist, accel;
  for (double t = t_begin; t < t_end; t += m->opt.timestep) {
    move.At(t, &X_target, &twist, &accel);
    neck.Apply(m, d, X_target, twist, accel);
    mj_step(m, d);
    ASSERT_FALSE(HeadTouchesAnything(m, d, neck.body_id())) << "at t = " << t;
    move.At(t + m->opt.timestep, &X_target, &twist, &accel);
    const Eigen::Isometry3d X = neck.Pose(d);
    max_position_error_m =
        std::max(max_position_error_m, (X.translation() - X_target.translation()).norm());
    max_angle_error_rad =
        std::max(max_angle_error_rad, AngleBetween(X.linear(), X_target.linear()));
    max_neck_force_N = std::max(max_neck_force_N, neck.NeckForce().norm());
  }
  // Feedforward and gravity compensation are exact in continuous time; what
  // is left is the 1 ms step: the wrench is held over a step while the target
  // moves on, and semi-implicit Euler shifts the discrete trajectory by
  // O(h·a). With a ≤ 5.77·0.04/0.5² = 0.92 m/s² and jerk ≤ 60·0.04/0.5³ =
  // 19 m/s³ that is about (c·h·a/2 + m·h·jerk/2)/k ≈ 0.09 mm at the peak.
  // 0.1 mm is 0.25 % of the move and a tenth of the ToF sensors' 1 mm
  // resolution; without the feedforward the lag would be m·a/k ≈ 4 mm, and
  // without the gravity compensation the head would sag m·g/k = 43 mm.
  EXPECT_LT(max_position_error_m, 1e-4);
  // The same for the turn: α ≤ 5.77·0.175/0.25 = 4 rad/s² on I ≈ 0.02 kg·m²
  // and κ = 20 N·m/rad: (c_r·h·α/2 + I·h·jerk_r/2)/κ ≈ 0.005°, bounded by 0.02°.
  EXPECT_LT(max_angle_error_rad, 0.02 * kDeg);
  // The spring carries only that residual: k·0.1 mm = 0.1 N.
  EXPECT_LT(max_neck_force_N, 0.1);
}

TEST_F(NeckDriveTest, SteadyWrenchDisplacesByWrenchOverStiffness) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const NeckOptions options;
  NeckDrive neck(m, "head", options);
  const Eigen::Isometry3d X_target = FreeStartPose();
  neck.Teleport(m, d, X_target);
  const int dof = m->jnt_dofadr[m->body_jntadr[neck.body_id()]];
  const Eigen::Vector3d F_W(15.0, -20.0, 10.0);  // N, at the centre of mass (H's origin)
  const Eigen::Vector3d tau_W(0.3, -0.2, 0.4);   // N·m
  const Vector6d zero = Vector6d::Zero();
  // 3 s ≫ the settling time 4/(ζ·ω_n) ≈ 0.4 s (translation) and ≈ 0.15 s (rotation).
  for (int k = 0; k < 3000; ++k) {
    neck.Apply(m, d, X_target, zero, zero);
    // The extra wrench as generalised forces of the free joint: world force
    // on the translational dofs, torque in body axes on the rotational ones.
    const Eigen::Matrix3d R_WH = neck.Pose(d).linear();
    const Eigen::Vector3d tau_H = R_WH.transpose() * tau_W;
    for (int i = 0; i < 3; ++i) {
      d->qfrc_applied[dof + i] = F_W[i];
      d->qfrc_applied[dof + 3 + i] = tau_H[i];
    }
    mj_step(m, d);
    ASSERT_FALSE(HeadTouchesAnything(m, d, neck.body_id()));
  }
  const Eigen::Isometry3d X = neck.Pose(d);
  const Eigen::Vector3d expected_shift = F_W / options.translational_stiffness_N_m;  // 27 mm
  const Eigen::Vector3d shift = X.translation() - X_target.translation();
  const Eigen::AngleAxisd turn(X.linear() * X_target.linear().transpose());
  const Eigen::Vector3d expected_turn = tau_W / options.rotational_stiffness_N_m_rad;  // 1.5°
  // Both springs are linear (the torque in the rotation vector), so the
  // equilibrium is exactly W/stiffness, and after 3 s the transient has
  // decayed by e^(−ζ·ω_n·t) ≈ e^(−31): 1e-6 relative is far above what is
  // left and far below any error in the drive's law (a wrong frame or sign
  // is an O(1) miss).
  constexpr double kSteadyTol = 1e-6;
  EXPECT_LT((shift - expected_shift).norm(), kSteadyTol * expected_shift.norm())
      << "shift " << shift.transpose() << " expected " << expected_shift.transpose();
  EXPECT_LT((turn.angle() * turn.axis() - expected_turn).norm(), kSteadyTol * expected_turn.norm());
  // What the neck reports is the reaction to the push.
  EXPECT_LT((neck.NeckForce() + F_W).norm(), kSteadyTol * F_W.norm());
  EXPECT_LT((neck.NeckTorque() + tau_W).norm(), kSteadyTol * tau_W.norm());
  neck.Release(d);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(d->xfrc_applied[6 * neck.body_id() + k], 0.0);
}

TEST_F(NeckDriveTest, TeleportPlacesTheHeadAtRest) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const NeckDrive neck(m, "head");
  const int dof = m->jnt_dofadr[m->body_jntadr[neck.body_id()]];
  for (int i = 0; i < 6; ++i) d->qvel[dof + i] = 0.1 * (i + 1);  // moving before
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.42, -0.33, 0.28);
  X.linear() =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  neck.Teleport(m, d, X);
  mj_forward(m, d);
  // MuJoCo's own kinematics of the body agree with the pose asked for.
  const Eigen::Isometry3d X_mujoco =
      PoseFromPosMat(d->xpos + 3 * neck.body_id(), d->xmat + 9 * neck.body_id());
  EXPECT_TRUE(testbed::testing::MatricesNear(X.matrix(), X_mujoco.matrix(), 1e-12));
  EXPECT_TRUE(testbed::testing::MatricesNear(X.matrix(), neck.Pose(d).matrix(), 1e-12));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d->qvel[dof + i], 0.0);
}

TEST_F(NeckDriveTest, InvalidOptionsAndBodiesThrow) {
  const mjModel* m = model_.get();
  std::string why;
  EXPECT_TRUE(NeckOptions{}.IsValid(&why)) << why;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double NeckOptions::*field :
       {&NeckOptions::translational_stiffness_N_m, &NeckOptions::rotational_stiffness_N_m_rad}) {
    for (double bad : {0.0, -1.0, nan}) {
      NeckOptions o;
      o.*field = bad;
      why.clear();
      EXPECT_FALSE(o.IsValid(&why));
      EXPECT_FALSE(why.empty());
      EXPECT_THROW(NeckDrive(m, "head", o), std::invalid_argument);
    }
  }
  for (double NeckOptions::*field :
       {&NeckOptions::translational_damping_N_s_m, &NeckOptions::rotational_damping_N_m_s_rad}) {
    NeckOptions o;
    o.*field = 0.0;  // undamped is allowed
    EXPECT_TRUE(o.IsValid(&why));
    for (double bad : {-1.0, nan}) {
      o.*field = bad;
      EXPECT_FALSE(o.IsValid(&why));
      EXPECT_THROW(NeckDrive(m, "head", o), std::invalid_argument);
    }
  }
  // Valid but too stiff for the 1 ms explicit step.
  NeckOptions stiff;
  stiff.translational_stiffness_N_m = 4e6;  // ω = √(k/m) = 953 rad/s: h·ω = 0.95 > 0.5
  EXPECT_THROW(NeckDrive(m, "head", stiff), std::invalid_argument);
  EXPECT_THROW(NeckDrive(m, "nobody", NeckOptions{}), std::invalid_argument);
  // The robot's base is a body without a free joint.
  EXPECT_THROW(NeckDrive(m, "yumi_body", NeckOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sim
