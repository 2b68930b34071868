#pragma once
// The camera-platform controller of seed 004 §3.3 (figure 3.2), one call per
// 250 Hz tick: seven ToF ranges → pose (§2.7) → moving median with k-sigma
// rejection → per-axis Kalman (eq. 2.22) with the platform velocity measured
// from the joint velocities through the Jacobian and rotated into the
// platform frame → PD on Cartesian acceleration (eq. 2.13, 2.16) and on the
// quaternion-log orientation error (eq. 2.18), gains by pole placement →
// integrated to a Cartesian velocity → J⁺ by LU plus a null-space mid-ranging
// P controller on ABB joint 7 (eq. 2.34–2.35) → integrated to joint
// references → braked before Table 3.2's limits and rate-limited (a
// reference clamped at a limit would jerk the platform). A SafetySupervisor
// turns a lost sensor, an invalid estimate or an implausible acceleration
// into a controlled stop, and contact or a head coming too close into a
// retreat (see safety_supervisor.h); after either, a SafetyGuard keeps the
// platform out of the head's way until tracking may resume
// (safety_guard.h): modes stopping → retreating ⇄ stopped → tracking.
//
// Inputs are only the ToF samples, the joint encoders, the external force
// the arm's collision detection estimates from its joint torques
// (control/momentum_observer.h) and the nominal chain (with the platform
// design as its tool); never the simulated truth.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "control/axis_kalman.h"
#include "control/discrete_pd.h"
#include "control/head_shape_fit.h"
#include "control/head_approach.h"
#include "control/median_filter.h"
#include "control/pseudo_inverse.h"
#include "control/safety_guard.h"
#include "control/saturated_resolver.h"
#include "control/safety_supervisor.h"
#include "control/tof_pose.h"
#include "control/tolerance_band.h"
#include "models/kinematics/camera_platform.h"
#include "models/kinematics/head_shape.h"
#include "models/kinematics/robot_description.h"

namespace testbed::control {

class HeadFollowController {
 public:
  struct Options {
    double h_s = 0.004;  ///< control period (s): 250 Hz as in §3.1
    bool median_enabled = true;
    double median_k_sigma = 10.0;  ///< §4.3: 2 delays, 10 rejects outliers only
    int median_window = 25;        ///< samples (0.1 s at 250 Hz)
    Pose6 sigma = Table41Sigma();  ///< σ per axis for the rejection
    /// §4.1–4.2: kp = 16, kv = 2 for position; kp = 1, kv = 1 for orientation.
    AxisKalman::Options kalman_position{16.0, 2.0, 0.004};
    AxisKalman::Options kalman_orientation{1.0, 1.0, 0.004};
    double position_pole_rad_s = 2.0;     ///< double pole at −c (§4.3: 2)
    double orientation_pole_rad_s = 0.5;  ///< double pole at −c (§4.3: 0.5)
    double derivative_filter_N = 10.0;    ///< N of eq. 2.14
    int midrange_joint = 2;               ///< chain index of ABB joint 7
    double midrange_reference_rad = 0.0;
    double midrange_gain_per_s = 0.5;  ///< P gain of the mid-ranging loop
    int init_samples = 25;             ///< pose samples whose median is the reference
    /// Bound on the change of the joint velocity reference while tracking
    /// (rad/s² per joint) and the braking before a joint limit: a reference
    /// that approaches a limit slows down along √(2·a·distance) instead of
    /// being clamped at it. Tracking a head needs ~1 rad/s².
    double max_joint_accel_rad_s2 = 10.0;
    /// Tolerance bands with hysteresis (tolerance_band.h) on the position
    /// error (m) and the orientation error (rad) of the estimate: while an
    /// error is inside its band the loop holds; disabled (exit 0) by default.
    ToleranceBand::Options position_band;
    ToleranceBand::Options orientation_band;
    SafetySupervisor::Options safety;
    SafetyGuard::Options guard;
    /// The head's pose from its surface model (control/head_shape_fit.h)
    /// instead of the §2.7 flat-surface formulas: a sample no pose explains
    /// is rejected, and inconsistent samples for longer than
    /// `max_inconsistent_s` trip the supervisor (kInconsistentEstimate);
    /// resuming needs a consistent fit. The sensors are polled one after
    /// the other (each at ~13 Hz), so one outlier is held for a whole cycle
    /// (77 ms) while the others update: the limit must outlast it.
    /// The point the platform turns about, in the platform frame (m). The
    /// thesis turns it about its own origin P (the default); a head turns
    /// about a point inside it, and a platform turning about P must then
    /// also translate (at 140°/s and 40 mm, 100 mm/s), which the position
    /// loop only learns with its lag. Turning about the skull's centre
    /// (0, 0, −0.04) removed that drift in 45° turns but made nods touch
    /// the head in 2 of 20 seeds (up to 48 N): measured, not adopted.
    Eigen::Vector3d rotation_center_P = Eigen::Vector3d::Zero();
    bool fit_head_shape = false;
    /// With fit_head_shape: take the pose from the fit (true) or keep the
    /// formulas' pose and use the fit only to judge the sample (false).
    bool use_fitted_pose = true;
    models::HeadShape head_shape = models::YumiHeadShape();
    HeadFitOptions head_fit;
    double max_inconsistent_s = 0.12;

    bool IsValid(std::string* why) const;
  };

  /// kStopping: the stop ramp after a trip; kRetreating: the guard moves the
  /// platform away from the head; kStopped: the guard holds it still.
  enum class Mode { kIdle, kInitialising, kTracking, kStopping, kStopped, kRetreating };

  /// `arm`: the nominal description (chain, limits); the platform design
  /// becomes the chain's tool, so J and FK refer to the platform frame.
  HeadFollowController(const models::RobotDescription& arm,
                       const models::CameraPlatformDesign& design, Options options);

  /// Holds the arm at q (at rest) and starts collecting reference samples.
  void Start(const Eigen::VectorXd& q);
  /// One control tick at time `now_s` with the latest ToF samples, the
  /// encoder readings and the external force and moment (about the
  /// platform's origin) the arm's collision detection estimates (N, N·m,
  /// base frame); updates q_ref() and
  /// dq_ref(). Allocation-free while tracking; after a trip the guard's
  /// retreat (SaturatedResolver) solves small least-squares problems that
  /// allocate.
  void Step(const std::array<TofSample, 7>& tof, double now_s, const Eigen::VectorXd& q,
            const Eigen::VectorXd& dq,
            const Eigen::Vector3d& external_force_N = Eigen::Vector3d::Zero(),
            const Eigen::Vector3d& external_moment_Nm = Eigen::Vector3d::Zero());

  const Eigen::VectorXd& q_ref() const { return q_ref_; }
  const Eigen::VectorXd& dq_ref() const { return dq_ref_; }
  Mode mode() const { return mode_; }
  const SafetySupervisor& supervisor() const { return supervisor_; }
  const SafetyGuard& guard() const { return guard_; }
  /// Times tracking resumed after a trip.
  int resumes() const { return resumes_; }

  /// Diagnostics of the last tick.
  const Pose6& measured_pose() const { return measured_; }
  /// The last head-shape fit (fit_head_shape), and the new samples no pose
  /// explained, total.
  const HeadFit& head_fit() const { return fit_; }
  long inconsistent_samples() const { return inconsistent_total_; }
  /// New samples explained once one sensor's outlier was replaced by its
  /// preceding range, total.
  long held_outliers() const { return held_samples_; }
  const Pose6& estimated_pose() const { return estimate_; }
  const Pose6& reference_pose() const { return reference_; }
  const std::array<bool, 6>& accepted() const { return accepted_; }
  /// Cartesian velocity command ξ (base frame: linear at the rotation
  /// centre; angular).
  const Eigen::Matrix<double, 6, 1>& xi() const { return xi_; }
  /// Ticks on which a joint reference was clipped to its limit, total.
  long joint_limit_hits() const { return joint_limit_hits_; }
  long rejected_samples() const { return rejected_samples_; }
  /// Pose coordinates tested by the median filter, total: six per new pose
  /// (a tick on which some sensor delivered a new sample).
  long tested_samples() const { return tested_samples_; }
  const models::KinematicChain& chain() const { return chain_; }

 private:
  void Initialise(const std::array<TofSample, 7>& tof);
  void Track(double now_s, const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  void Stop(double now_s, const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  /// The guard's inputs from the supervisor's sensor history, the head's
  /// approach (from the samples and the chain at the measured q)
  /// and the estimated external force.
  void FillGuardInputs();
  /// Back to tracking after the guard's resume conditions held.
  void Resume(const Eigen::VectorXd& q);
  void IntegrateAndSaturate();
  /// measured_ from the ranges of a new sample; false if the head-shape fit
  /// found no pose that explains them (measured_ then keeps its value).
  bool MeasurePose(const std::array<TofSample, 7>& tof, double now_s);
  /// After an inconsistent fit: whether one sensor's new sample is an
  /// outlier (see the .cc); if so, its preceding range is put back into
  /// ranges_ and fit_ is the consistent fit.
  void HoldOneOutlier(const std::array<bool, 7>& valid, std::array<bool, 7>* held);

  const models::RobotDescription& arm_;
  models::CameraPlatformDesign design_;
  Options options_;
  models::KinematicChain chain_;
  models::ChainData chain_data_;
  RedundancyResolver resolver_;
  SaturatedResolver saturated_;  // the guard's retreat, joints at their limits left out
  SafetySupervisor supervisor_;
  SafetyGuard guard_;
  SafetyGuard::Inputs guard_inputs_;
  HeadApproach approach_;
  Eigen::Vector3d external_force_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_moment_Nm_ = Eigen::Vector3d::Zero();
  SafetySupervisor::Fault sensor_fault_ = SafetySupervisor::Fault::kNone;
  int resumes_ = 0;
  bool have_reference_ = false;
  Pose6 allowance_ = Pose6::Zero();  ///< plausible |estimate − reference| per axis
  std::vector<MovingMedianRejector> medians_;
  std::vector<AxisKalman> kalman_;
  DiscretePd3 pd_position_;
  DiscretePd3 pd_orientation_;
  ToleranceBand position_band_;
  ToleranceBand orientation_band_;
  Mode mode_ = Mode::kIdle;

  std::array<double, 7> ranges_{};
  std::vector<Pose6> init_buffer_;
  std::vector<double> scratch_;
  Pose6 measured_ = Pose6::Zero();
  Pose6 estimate_ = Pose6::Zero();
  Pose6 reference_ = Pose6::Zero();
  Eigen::Quaterniond q_reference_ = Eigen::Quaterniond::Identity();
  std::array<bool, 6> accepted_{};
  Eigen::Matrix<double, 6, 1> u_ = Eigen::Matrix<double, 6, 1>::Zero();   // P frame
  Eigen::Matrix<double, 6, 1> xi_ = Eigen::Matrix<double, 6, 1>::Zero();  // base frame
  Eigen::Matrix<double, 6, 1> xi_measured_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> xi_achieved_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd q_ref_, dq_ref_, dq_ref_last_, dq_stop_from_, b_, dq_guard_;
  Eigen::VectorXd guard_lower_, guard_upper_;  // the guard's joint-velocity bounds
  long joint_limit_hits_ = 0;
  long rejected_samples_ = 0;
  long tested_samples_ = 0;
  std::array<double, 7> last_stamp_s_{};
  bool fresh_ = false;
  bool sample_consistent_ = true;  // the newest sample's fit explained it
  HeadPoseEstimator estimator_;
  HeadFit fit_;
  std::array<double, 7> fit_stamp_s_{};       // each sensor's newest stamp
  std::array<double, 7> previous_stamp_s_{};  // and the one before it
  // Each sensor's range and stamp as the last consistent fit used them.
  std::array<double, 7> good_range_m_{};
  std::array<double, 7> good_stamp_s_ = NotYet();
  static std::array<double, 7> NotYet() {
    std::array<double, 7> a;
    a.fill(std::numeric_limits<double>::quiet_NaN());
    return a;
  }
  long held_samples_ = 0;
  double inconsistent_since_s_ = -1.0;  // start of the current inconsistent run; < 0 none
  long inconsistent_total_ = 0;
};

/// The fastest joint-reference speed (rad/s) from which a reference `room_rad`
/// before its limit still stops there, decelerating by at most
/// accel·h per tick of h_s: the discrete braking envelope (0 for no room).
double BrakingSpeed(double room_rad, double accel_rad_s2, double h_s);

const char* ModeName(HeadFollowController::Mode mode);

}  // namespace testbed::control
