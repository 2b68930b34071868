// The safety supervisor and the whole head-following controller without
// physics: ranges come from flat plates around a head (ray–plane
// intersections written here, independent of MuJoCo), the arm follows the
// joint references exactly (a perfect internal controller), so the loop must
// bring the head back to its reference pose, the mid-ranging must move ABB
// joint 7 towards its reference through the null space, and a lost sensor
// must stop the arm along a monotone deceleration.

#include "control/head_follow_controller.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>

#include "control/safety_supervisor.h"
#include "models/kinematics/camera_platform.h"
#include "models/description/robot_catalog.h"

namespace testbed::control {
namespace {

using Status = TofSample::Status;

std::array<TofSample, 7> Samples(double range_m, double stamp_s, Status status = Status::kOk) {
  std::array<TofSample, 7> s;
  for (TofSample& x : s) x = {range_m, status, stamp_s};
  return s;
}

TEST(SafetySupervisor, DetectsLostStaleAndMissingSamples) {
  SafetySupervisor::Options o;
  SafetySupervisor s(o);
  EXPECT_EQ(s.CheckSensors(Samples(0.05, 1.0), 1.01), SafetySupervisor::Fault::kNone);
  auto lost = Samples(0.05, 1.0);
  lost[3].status = Status::kDisconnected;
  EXPECT_EQ(s.CheckSensors(lost, 1.01), SafetySupervisor::Fault::kSensorLost);
  EXPECT_EQ(s.CheckSensors(Samples(0.05, 1.0), 1.0 + o.max_sample_age_s + 0.001),
            SafetySupervisor::Fault::kStaleSample);
  auto none = Samples(0.05, 1.0);
  none[6].status = Status::kNoTarget;
  for (int k = 0; k < o.max_no_target_ticks; ++k) {
    EXPECT_EQ(s.CheckSensors(none, 1.0), SafetySupervisor::Fault::kNone) << k;
  }
  EXPECT_EQ(s.CheckSensors(none, 1.0), SafetySupervisor::Fault::kNoTarget);
  Pose6 ref = Pose6::Zero(), est = Pose6::Zero();
  est[4] = 0.5;
  EXPECT_EQ(s.CheckEstimate(est, ref), SafetySupervisor::Fault::kImplausibleEstimate);
  est[4] = std::nan("");
  EXPECT_EQ(s.CheckEstimate(est, ref), SafetySupervisor::Fault::kInvalidEstimate);
}

TEST(SafetySupervisor, StopScaleFallsMonotonicallyToZeroWithinTheRamp) {
  SafetySupervisor::Options o;
  o.stop_ramp_s = 0.04;
  SafetySupervisor s(o);
  EXPECT_EQ(s.StopScale(5.0), 1.0);  // not tripped
  s.Trip(SafetySupervisor::Fault::kSensorLost, 2.0);
  s.Trip(SafetySupervisor::Fault::kStaleSample, 2.01);  // the first fault latches
  EXPECT_EQ(s.fault(), SafetySupervisor::Fault::kSensorLost);
  double previous = 1.0;
  for (int k = 0; k <= 12; ++k) {
    const double v = s.StopScale(2.0 + 0.004 * k);
    EXPECT_LE(v, previous);
    previous = v;
  }
  EXPECT_DOUBLE_EQ(s.StopScale(2.0), 1.0);
  EXPECT_NEAR(s.StopScale(2.02), 0.5, 1e-12);
  EXPECT_EQ(s.StopScale(2.04), 0.0);
}

// Head model: planes (outward normal n, offset c: n·p = c) in the head frame
// H of models/yumi_head.xml (plate faces towards the sensors).
struct Plane {
  Eigen::Vector3d n;
  double c;
};
const std::array<Plane, 4>& HeadPlanes() {
  static const std::array<Plane, 4> planes = {{{Eigen::Vector3d::UnitX(), 0.097},
                                               {Eigen::Vector3d::UnitY(), 0.083},
                                               {-Eigen::Vector3d::UnitY(), 0.083},
                                               {Eigen::Vector3d::UnitZ(), 0.127}}};
  return planes;
}

// Ranges from the platform at X_BP to the head at X_BH (base frame).
std::array<double, 7> Ranges(const Eigen::Isometry3d& X_BP, const Eigen::Isometry3d& X_BH) {
  const models::CameraPlatformDesign& d = models::YumiCameraPlatform();
  std::array<double, 7> r{};
  const Eigen::Isometry3d X_HP = X_BH.inverse() * X_BP;
  for (size_t i = 0; i < 7; ++i) {
    const Eigen::Vector3d o = X_HP * d.sensors[i].p_PS;
    const Eigen::Vector3d dir = X_HP.linear() * d.sensors[i].ray_P;
    double best = 1e9;
    for (const Plane& p : HeadPlanes()) {
      const double den = p.n.dot(dir);
      if (den >= -1e-9) continue;
      const double t = (p.c - p.n.dot(o)) / den;
      if (t > 0) best = std::min(best, t);
    }
    r[i] = best;
  }
  return r;
}

class ControllerLoopTest : public ::testing::Test {
 protected:
  ControllerLoopTest() : arm_(models::YumiRight()), design_(models::YumiCameraPlatform()) {
    q_ = Eigen::VectorXd(7);
    q_ << 0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913;
    chain_ = arm_.chain;
    chain_.set_tool(design_.X_FP);
    Rebuild();
  }
  // A new controller on arm_ (after a test changed its limits), the arm at
  // q_ at rest and the head 40 mm in front of the platform.
  void Rebuild() {
    controller_.emplace(arm_, design_, Options());
    dq_.setZero();
    X_BH_ = chain_.ToolPose(q_);
    X_BH_.translation() += X_BH_.linear() * Eigen::Vector3d(0, 0, -0.04);
  }
  static HeadFollowController::Options Options() {
    HeadFollowController::Options o;
    o.init_samples = 10;
    o.midrange_gain_per_s = 1.0;
    return o;
  }
  // One 250 Hz tick: the arm is where its reference was (perfect servo).
  void Tick(double t, Status status = Status::kOk,
            const Eigen::Vector3d& external_force_N = Eigen::Vector3d::Zero()) {
    const std::array<double, 7> r = Ranges(chain_.ToolPose(q_), X_BH_);
    std::array<TofSample, 7> s;
    for (size_t i = 0; i < 7; ++i) s[i] = {r[i], Status::kOk, t};
    s[0].status = status;
    controller_->Step(s, t, q_, dq_, external_force_N);
    dq_ = controller_->dq_ref();
    q_ = controller_->q_ref();
  }
  models::RobotDescription arm_;
  models::CameraPlatformDesign design_;
  std::optional<HeadFollowController> controller_;
  models::KinematicChain chain_ = models::YumiRight().chain;
  Eigen::VectorXd q_, dq_ = Eigen::VectorXd::Zero(7);
  Eigen::Isometry3d X_BH_;
};

// After the reference is taken the head steps 5 mm along x and turns 2°
// about z (base frame); the loop (double poles at −2 and −0.5) must bring the
// head back to its reference in the platform frame: 30 s ≫ the slowest time
// constant (2 s), so the residual must be < 2 % of the step.
TEST_F(ControllerLoopTest, BringsTheHeadBackToItsReferencePose) {
  controller_->Start(q_);
  const Eigen::Isometry3d X_PH_ref = chain_.ToolPose(q_).inverse() * X_BH_;
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  X_BH_.translation() += Eigen::Vector3d(0.005, 0, 0);
  X_BH_.linear() =
      Eigen::AngleAxisd(2.0 * 3.14159265358979 / 180, Eigen::Vector3d::UnitZ()) * X_BH_.linear();
  const double q7_start = q_[2];
  for (int k = 0; k < 7500; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  const Eigen::Isometry3d X_PH = chain_.ToolPose(q_).inverse() * X_BH_;
  EXPECT_LT((X_PH.translation() - X_PH_ref.translation()).norm(), 1e-4);
  EXPECT_LT(Eigen::AngleAxisd(X_PH.linear() * X_PH_ref.linear().transpose()).angle(),
            0.02 * 2.0 * 3.14159265358979 / 180);
  // Mid-ranging through the null space: ABB joint 7 moved towards 0.
  EXPECT_LT(std::abs(q_[2]), 0.5 * std::abs(q7_start));
  EXPECT_EQ(controller_->joint_limit_hits(), 0);
}

// A lost sensor while the arm moves: the joint velocity reference keeps the
// direction of the measured velocity, never grows, reaches zero within
// stop_ramp_s, and the reference travels at most |q̇|·T/2 (+ one tick).
TEST_F(ControllerLoopTest, LostSensorStopsTheArmAlongItsOwnDirection) {
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
  X_BH_.translation() += Eigen::Vector3d(0.01, 0.0, 0.0);
  for (int k = 0; k < 100; ++k, t += 0.004) Tick(t);
  const Eigen::VectorXd dq0 = dq_, q0 = q_;
  ASSERT_GT(dq0.norm(), 1e-3);
  const double ramp = controller_->supervisor().options().stop_ramp_s;
  double previous = dq0.norm();
  int ticks = 0;
  for (; ticks < 100; ++ticks, t += 0.004) {
    Tick(t, Status::kDisconnected);
    const Eigen::VectorXd& v = controller_->dq_ref();
    EXPECT_LE(v.norm(), previous + 1e-12);
    if (v.norm() > 0) {
      EXPECT_NEAR(v.normalized().dot(dq0.normalized()), 1.0, 1e-9);
    }
    previous = v.norm();
    if (controller_->mode() == HeadFollowController::Mode::kStopped) break;
  }
  EXPECT_EQ(controller_->supervisor().fault(), SafetySupervisor::Fault::kSensorLost);
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kStopped);
  EXPECT_LE(ticks * 0.004, ramp + 1e-9);
  EXPECT_LE((q_ - q0).norm(), dq0.norm() * (ramp / 2 + 0.004) + 1e-12);
  const Eigen::VectorXd q_stopped = q_;
  for (int k = 0; k < 10; ++k, t += 0.004) Tick(t);  // stays stopped, even if the sensor returns
  EXPECT_EQ((q_ - q_stopped).norm(), 0.0);
}

// A 10 N push on the platform's front (the collision detection's estimate,
// along +x_P: away from the head, whose front sensors' rays are −x_P) for
// 0.1 s with the head at rest: the supervisor trips on contact, the guard
// yields along the push while it lasts (admittance 0.02 m/s per N above the
// 3 N deadband: 0.14 m/s, reached within 0.04 s at 4 m/s²) and nowhere
// else (5 % for J⁺'s linearisation), then stands; tracking resumes only
// after the resume conditions held for resume_after_s (1 s), and then
// brings the platform back to its reference.
TEST_F(ControllerLoopTest, APushIsYieldedToThenTrackingResumesAfterTheHysteresis) {
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  const Eigen::Isometry3d X_BP0 = chain_.ToolPose(q_);
  const Eigen::Vector3d push = X_BP0.linear() * Eigen::Vector3d(10.0, 0, 0);
  for (int k = 0; k < 25; ++k, t += 0.004) Tick(t, Status::kOk, push);
  EXPECT_EQ(controller_->supervisor().fault(), SafetySupervisor::Fault::kContact);
  EXPECT_EQ(controller_->supervisor().reaction(), SafetySupervisor::Reaction::kRetreat);
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kRetreating);
  const Eigen::Vector3d moved_P =
      X_BP0.linear().transpose() * (chain_.ToolPose(q_).translation() - X_BP0.translation());
  EXPECT_GT(moved_P.x(), 0.010);  // 0.1 s, 0.14 m/s after 0.035 s at 4 m/s²
  EXPECT_LT(moved_P.tail<2>().norm(), 0.05 * moved_P.x());
  int stopped_ticks = 0;
  for (int k = 0; k < 240; ++k, t += 0.004) {
    Tick(t);
    if (controller_->mode() == HeadFollowController::Mode::kStopped) ++stopped_ticks;
    ASSERT_NE(controller_->mode(), HeadFollowController::Mode::kTracking) << "resumed too early";
  }
  EXPECT_GT(stopped_ticks, 150);
  for (int k = 0; k < 100 && controller_->mode() != HeadFollowController::Mode::kTracking;
       ++k, t += 0.004) {
    Tick(t);
  }
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  EXPECT_EQ(controller_->resumes(), 1);
  EXPECT_EQ(controller_->supervisor().trips(), 1);
  const Eigen::Isometry3d X_PH_ref = X_BP0.inverse() * X_BH_;
  for (int k = 0; k < 5000; ++k, t += 0.004) Tick(t);
  const Eigen::Isometry3d X_PH = chain_.ToolPose(q_).inverse() * X_BH_;
  EXPECT_LT((X_PH.translation() - X_PH_ref.translation()).norm(), 1e-3);
}

// A head that keeps coming after the approach trip (150 mm/s along the
// front sensors' rays for 0.4 s, 60 mm, faster than the tracking loop can
// follow): the guard keeps backing away, so the true range stays above
// 10 mm all along (keep-out 28 mm, the prediction 0.15 s ahead, the
// sensors here sampled every tick) — 38 mm + 45 mm of travel limit − 60 mm
// leaves 23 mm; once the head stops, the platform stands within 0.5 s.
TEST_F(ControllerLoopTest, AHeadThatKeepsComingIsKeptAwayFrom) {
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  const Eigen::Vector3d toward = chain_.ToolPose(q_).linear() * Eigen::Vector3d(0.15, 0, 0);
  double closest = 1.0;
  for (int k = 0; k < 100; ++k, t += 0.004) {
    X_BH_.translation() += 0.004 * toward;
    Tick(t);
    for (double r : Ranges(chain_.ToolPose(q_), X_BH_)) closest = std::min(closest, r);
  }
  EXPECT_EQ(controller_->supervisor().trips(), 1);
  EXPECT_EQ(controller_->supervisor().first_fault(), SafetySupervisor::Fault::kApproach);
  EXPECT_GT(closest, 0.010);
  int ticks = 0;
  for (; ticks < 200 && controller_->mode() != HeadFollowController::Mode::kStopped; ++ticks) {
    Tick(t);
    t += 0.004;
  }
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kStopped);
  EXPECT_LT(ticks * 0.004, 0.5);
}

// Sensors slower than the 250 Hz loop hold each sample for many ticks. A
// 30 mm outlier of a front sensor held for 14 ticks (18 Hz; 13 Hz holds 19)
// must stay rejected for all of them: judged again on every tick it would
// fill more than half of the 25-sample window after 13 ticks and be
// accepted (a jab of the platform).
TEST_F(ControllerLoopTest, AHeldOutlierIsJudgedOnceAndStaysRejected) {
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 40; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  const std::array<double, 7> r = Ranges(chain_.ToolPose(q_), X_BH_);
  std::array<TofSample, 7> s;
  // Each sensor delivers every 14 ticks (56 ms, within the 60 ms stale
  // limit), staggered by 2; sensor 0's sample at tick 0 carries the outlier.
  std::array<double, 7> stamp{};
  const long tested_before = controller_->tested_samples();
  int accepted_x = 0;
  for (int k = 0; k < 14; ++k, t += 0.004) {
    for (size_t i = 0; i < 7; ++i) {
      if (k == 2 * static_cast<int>(i)) stamp[i] = t;
      if (k == 0 && i > 0) stamp[i] = t - 0.004 * static_cast<double>(14 - 2 * i);
      s[i] = {r[i] + (i == 0 ? 0.030 : 0.0), Status::kOk, stamp[i]};
    }
    controller_->Step(s, t, q_, dq_);
    dq_ = controller_->dq_ref();
    q_ = controller_->q_ref();
    if (controller_->accepted()[0]) ++accepted_x;
  }
  EXPECT_EQ(accepted_x, 0);
  // New poses: tick 0 (sensor 0) and the ticks on which sensors 1-6 came in.
  EXPECT_EQ(controller_->tested_samples() - tested_before, 6 * 7);
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
}

// With the head-shape fit: a side range 20 mm off (sensor 2; the side pairs
// then disagree about y) is inconsistent. As one outlier sample, held while
// the other sensors deliver, it is found and replaced by the
// sensor's preceding range: no sample goes unexplained and tracking goes
// on. As a sensor that keeps reading 20 mm off, sample after sample, it is
// unexplained, and after max_inconsistent_s (0.12 s) it trips a stop.
TEST_F(ControllerLoopTest, ASustainedInconsistencyTripsAHeldOutlierDoesNot) {
  HeadFollowController::Options o = Options();
  o.fit_head_shape = true;
  controller_.emplace(arm_, design_, o);
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 40; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  ASSERT_TRUE(controller_->head_fit().consistent);
  // sensor2_stamp < 0: sensor 2 delivers a new sample on every tick.
  const auto run = [&](int ticks, double sensor2_stamp) {
    for (int k = 0; k < ticks; ++k, t += 0.004) {
      std::array<double, 7> r = Ranges(chain_.ToolPose(q_), X_BH_);
      r[2] += 0.020;
      std::array<TofSample, 7> samples;
      for (size_t i = 0; i < 7; ++i) samples[i] = {r[i], Status::kOk, t};
      if (sensor2_stamp >= 0.0) samples[2].stamp_s = sensor2_stamp;
      controller_->Step(samples, t, q_, dq_);
      dq_ = controller_->dq_ref();
      q_ = controller_->q_ref();
    }
  };
  run(14, t);  // one outlier, held for 56 ms (within the 60 ms stale limit)
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  EXPECT_EQ(controller_->inconsistent_samples(), 0);
  EXPECT_EQ(controller_->held_outliers(), 14);
  for (int k = 0; k < 5; ++k, t += 0.004) Tick(t);
  run(25, -1.0);  // 0.1 s of a sensor 20 mm off
  EXPECT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  EXPECT_EQ(controller_->inconsistent_samples(), 24);  // the first one is held
  EXPECT_FALSE(controller_->accepted()[1]);
  run(15, -1.0);  // 0.16 s in all
  EXPECT_TRUE(controller_->supervisor().tripped());
  EXPECT_EQ(controller_->supervisor().fault(), SafetySupervisor::Fault::kInconsistentEstimate);
}

// A joint limit 10 mrad beyond the start of ABB joint 2 (chain index 1) and
// head steps that drive the arm every way: the reference brakes before the
// limit instead of being clamped at it (Table 3.2: the internal controller
// shuts down on a reference outside the range), so at every tick it stays
// inside the range and under the braking envelope √(2·a·room), and its
// speed changes by at most a·h per tick.
TEST_F(ControllerLoopTest, TheReferenceBrakesBeforeAJointLimit) {
  const Eigen::VectorXd start = q_;
  const double a = Options().max_joint_accel_rad_s2, h = Options().h_s;
  bool braked = false;
  for (const Eigen::Vector3d& step : {Eigen::Vector3d(0.01, 0, 0), Eigen::Vector3d(-0.01, 0, 0),
                                      Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d(0, 0, -0.01)}) {
    arm_ = models::YumiRight();
    arm_.q_max_rad[1] = start[1] + 0.01;
    arm_.q_min_rad[1] = start[1] - 0.01;
    q_ = start;
    Rebuild();
    controller_->Start(q_);
    double t = 0.0;
    for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
    ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
    X_BH_.translation() += step;
    Eigen::VectorXd dq_last = controller_->dq_ref();
    for (int k = 0; k < 1500 && controller_->mode() == HeadFollowController::Mode::kTracking;
         ++k, t += 0.004) {
      const double q_before = controller_->q_ref()[1];
      Tick(t);
      const double q1 = controller_->q_ref()[1], dq1 = controller_->dq_ref()[1];
      ASSERT_LE(q1, arm_.q_max_rad[1] + 1e-12);
      ASSERT_GE(q1, arm_.q_min_rad[1] - 1e-12);
      // The envelope at the room the tick started with.
      const double up = std::sqrt(2.0 * a * std::max(0.0, arm_.q_max_rad[1] - q_before));
      const double down = std::sqrt(2.0 * a * std::max(0.0, q_before - arm_.q_min_rad[1]));
      EXPECT_LE(dq1, up + 1e-9);
      EXPECT_GE(dq1, -down - 1e-9);
      if (std::abs(q1 - start[1]) > 0.005) braked = true;
      EXPECT_LE((controller_->dq_ref() - dq_last).cwiseAbs().maxCoeff(), a * h * (1 + 1e-9));
      dq_last = controller_->dq_ref();
    }
  }
  EXPECT_TRUE(braked) << "no head step took joint 2 near its limit";
  EXPECT_EQ(controller_->joint_limit_hits(), 0) << "clamped at the limit instead of braking";
}

// A braked joint must not steer the platform: when the reference brakes
// before a limit, the arm does less of the command, and what the velocity
// integrator keeps is that share of it, never a velocity in another
// direction (taken whole, J·q̇_ref with one joint braked becomes such a
// velocity, and the integrator holds it after the joint is free again).
TEST_F(ControllerLoopTest, ABrakedJointDoesNotSteerTheCommand) {
  const Eigen::VectorXd start = q_;
  arm_.q_max_rad[1] = start[1] + 0.01;
  arm_.q_min_rad[1] = start[1] - 0.01;
  Rebuild();
  controller_->Start(q_);
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
  ASSERT_EQ(controller_->mode(), HeadFollowController::Mode::kTracking);
  // A 10 mm step along x that takes joint 2 to its limit in ~40 ticks.
  const Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  X_BH_.translation() += 0.01 * along;
  double across_max = 0.0, along_max = 0.0;
  for (int k = 0; k < 1500 && controller_->mode() == HeadFollowController::Mode::kTracking;
       ++k, t += 0.004) {
    Tick(t);
    const Eigen::Vector3d v = controller_->xi().head<3>();
    along_max = std::max(along_max, std::abs(v.dot(along)));
    if (arm_.q_max_rad[1] - q_[1] > 1e-3) continue;  // not yet braked
    across_max = std::max(across_max, (v - v.dot(along) * along).norm());
  }
  ASSERT_GT(along_max, 0.02);
  EXPECT_LT(across_max, 0.3 * along_max);  // 0.18 here; 1.1 taking J·q̇_ref whole
}

// The discrete envelope: from BrakingSpeed(room) the reference, slowing by
// a·h per tick and never above BrakingSpeed of what is left, stops inside
// the room; and it is the continuous √(2·a·room) less about a·h.
TEST(BrakingSpeedTest, StopsInsideTheRoomAtTheBoundedDeceleration) {
  const double a = 10.0, h = 0.004;
  for (double room : {1e-5, 1.6e-4, 1e-3, 0.01, 0.3}) {
    double q = 0.0, v = BrakingSpeed(room, a, h);
    for (int k = 0; k < 100000 && v > 0.0; ++k) {
      q += h * v;
      ASSERT_LE(q, room + 1e-15) << room;
      const double next = std::min(v, BrakingSpeed(room - q, a, h));
      ASSERT_LE(v - next, a * h * (1 + 1e-9)) << room;
      v = next;
      if (v < 1e-12) break;
    }
  }
  EXPECT_NEAR(BrakingSpeed(0.3, a, h), std::sqrt(2 * a * 0.3) - a * h, 1e-3);
  EXPECT_EQ(BrakingSpeed(0.0, a, h), 0.0);
  EXPECT_EQ(BrakingSpeed(-1.0, a, h), 0.0);
}

// The guard's retreat with the joint that helps it most at its limit (it
// cannot move the helpful way): the other six joints carry the retreat, so
// the platform yields to a 10 N push almost as far as with that joint free,
// straight along the push, and the joint stays in its range. (A J⁺ solution
// clamped at the limit loses that joint's share, in a direction nobody
// asked for.)
TEST_F(ControllerLoopTest, ARetreatCarriesOnWithAJointAtItsLimit) {
  const Eigen::VectorXd start = q_;
  const auto yield = [&](int limited, double* lateral) {
    arm_ = models::YumiRight();
    q_ = start;
    Rebuild();
    models::ChainData data = chain_.MakeData();
    chain_.Jacobian(q_, &data);
    const Eigen::Vector3d push_dir = data.X_WT.linear() * Eigen::Vector3d::UnitX();
    if (limited >= 0) {
      // The joint may not move the way that helps.
      const double helps = data.J_WT.block<3, 1>(0, limited).dot(push_dir);
      if (helps > 0) arm_.q_max_rad[limited] = start[limited];
      if (helps < 0) arm_.q_min_rad[limited] = start[limited];
      Rebuild();
    }
    controller_->Start(q_);
    double t = 0.0;
    for (int k = 0; k < 20; ++k, t += 0.004) Tick(t);
    const Eigen::Isometry3d X_BP0 = chain_.ToolPose(q_);
    for (int k = 0; k < 25; ++k, t += 0.004) {
      Tick(t, Status::kOk, 10.0 * push_dir);
      if (limited >= 0) {
        EXPECT_LE(q_[limited], arm_.q_max_rad[limited] + 1e-12);
        EXPECT_GE(q_[limited], arm_.q_min_rad[limited] - 1e-12);
      }
    }
    const Eigen::Vector3d moved_P =
        X_BP0.linear().transpose() * (chain_.ToolPose(q_).translation() - X_BP0.translation());
    *lateral = moved_P.tail<2>().norm();
    return moved_P.x();
  };
  double lateral = 0.0;
  const double free = yield(-1, &lateral);
  ASSERT_GT(free, 0.010);
  // The joint whose motion helps the retreat most.
  models::ChainData data = chain_.MakeData();
  chain_.Jacobian(start, &data);
  const Eigen::Vector3d push_dir = data.X_WT.linear() * Eigen::Vector3d::UnitX();
  int best = 0;
  for (int j = 1; j < 7; ++j) {
    if (std::abs(data.J_WT.block<3, 1>(0, j).dot(push_dir)) >
        std::abs(data.J_WT.block<3, 1>(0, best).dot(push_dir))) {
      best = j;
    }
  }
  const double limited = yield(best, &lateral);
  EXPECT_GT(limited, 0.9 * free) << "joint " << best << " at its limit: " << limited << " m vs "
                                 << free << " m free";
  EXPECT_LT(lateral, 0.05 * limited);
}

}  // namespace
}  // namespace testbed::control
