#pragma once
// Safety supervisor of the head-following controller (seed 004 §5.1: a lost
// sensor once made the platform "slam into the table"; the control must shut
// down if the sensors lose connection). Watches every control tick for a lost
// or stale sensor, a reading without target, an invalid or implausible pose
// estimate, contact (the arm's collision detection: an external force above
// a limit) and a head predicted to come closer than a configured distance to
// a sensor, and an implausible platform acceleration. A fault latches until
// the controller re-arms the supervisor (Rearm(), after the hysteretic
// resume conditions of control/safety_guard.h held), and the controller
// reacts by its kind (Reaction()):
//  - stop, for a fault that leaves the head's position unknown (lost, stale
//    or empty sensors, a bad or inconsistent estimate, an implausible
//    motion): from the
//    measured joint state at the fault, the joint-velocity reference falls
//    to zero along a raised cosine within `stop_ramp_s`, keeping its
//    direction, so the platform only decelerates; then it guards;
//  - retreat, for contact or a predicted approach, where the head is known
//    to be coming at the platform: the platform guards at once.
// Guarding (control/safety_guard.h) keeps the platform out of the head's
// way for as long as the fault lasts: it backs away from every sensor whose
// (predicted) range is inside the keep-out distance and yields to the
// external force the collision detection estimates, so a head that keeps
// moving never meets a standing platform.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>

#include "control/tof_pose.h"

namespace testbed::control {

/// A ToF sample as the controller's driver reports it.
struct TofSample {
  enum class Status { kOk, kNoTarget, kDisconnected };
  double range_m = 0.0;
  Status status = Status::kDisconnected;
  double stamp_s = -1.0;  ///< time the sample was taken (s); < 0 never
};

class SafetySupervisor {
 public:
  enum class Fault {
    kNone,
    kSensorLost,           ///< a sensor stopped answering (I²C error)
    kNoTarget,             ///< a sensor saw nothing in range for too long
    kStaleSample,          ///< a sensor's newest sample is too old
    kInvalidEstimate,      ///< the estimate is not finite
    kImplausibleEstimate,  ///< the estimate left the plausible region around the reference
    kSingularJacobian,     ///< J·Jᵀ singular: J⁺ unusable
    kContact,              ///< the external force exceeded contact_force_limit_N
    kApproach,             ///< a sensor's range is predicted below min_distance_m
    kImplausibleMotion,    ///< the platform accelerated faster than max_accel_m_s2
    kInconsistentEstimate,  ///< no head pose explains the ranges (control/head_shape_fit.h)
  };
  enum class Reaction { kNone, kStop, kRetreat };

  struct Options {
    /// A sample older than this is stale; set it from the sensor timing
    /// (StaleSampleLimit), not by hand.
    double max_sample_age_s = 0.06;
    int max_no_target_ticks = 3;  ///< consecutive ticks a sensor may report no target
    /// Largest |estimate − reference| per axis (m, m, m, rad, rad, rad).
    Pose6 max_deviation = (Pose6() << 0.04, 0.04, 0.04, 0.35, 0.35, 0.35).finished();
    double stop_ramp_s = 0.04;  ///< joint velocity reference to zero within this time
    /// Trip on an external force above this (N); ≤ 0 disables the check.
    double contact_force_limit_N = 5.0;
    /// Trip when a sensor's range, extrapolated `approach_horizon_s` ahead at
    /// its closing speed, falls below this (m); ≤ 0 disables. The closing
    /// speed is taken over at least `approach_baseline_s` of its samples:
    /// differenced over one 20 ms sample period, 1.4 mm of range noise is
    /// ±100 mm/s of speed, i.e. ±15 mm predicted over 0.15 s, and the check
    /// would trip at rest. Two of a sensor's last three samples must agree,
    /// and so must its partner's (the other sensor looking at the same
    /// surface, `partner`; a sensor without one needs three of three), so
    /// that outliers — which also enter as the older end of a later speed —
    /// cannot trip.
    double min_distance_m = 0.020;
    double approach_horizon_s = 0.15;  ///< look-ahead of the approach check (s), ≥ 0
    double approach_baseline_s = 0.1;  ///< shortest span of the closing speed (s), ≥ 0
    /// The sensor looking at the same surface as each sensor (−1: none); the
    /// default is the platform's pairs 0-1, 2-3, 4-5 and the lone sensor 6
    /// (models::CameraPlatformDesign).
    std::array<int, 7> partner = {1, 0, 3, 2, 5, 4, -1};
    /// Trip when the platform's measured acceleration (m/s², over
    /// `accel_window_s`) exceeds this; ≤ 0 disables. Tracking a head at its
    /// published peaks needs well under 1 m/s² (86 mm/s reached in ~0.2 s).
    double max_accel_m_s2 = 8.0;
    double accel_window_s = 0.02;  ///< span of the velocity difference (s), > 0

    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument if the options are invalid.
  explicit SafetySupervisor(Options options);

  /// Checks the sensors (call every tick, also before tracking starts):
  /// loss, staleness, no target, and the approach prediction on every new
  /// sample.
  Fault CheckSensors(const std::array<TofSample, 7>& samples, double now_s);
  /// Checks the external force the arm's collision detection measures (N).
  Fault CheckContact(double external_force_N) const;
  /// Checks a pose estimate against the reference (within max_deviation,
  /// or within `allowance` per axis).
  Fault CheckEstimate(const Pose6& estimate, const Pose6& reference) const;
  Fault CheckEstimate(const Pose6& estimate, const Pose6& reference,
                      const Pose6& allowance) const;
  /// Checks the platform's linear velocity (m/s, any fixed frame) measured
  /// at `now_s`: its change over accel_window_s against max_accel_m_s2.
  /// Call every tick while tracking; ResetMotion() forgets the history.
  Fault CheckMotion(const Eigen::Vector3d& velocity_m_s, double now_s);
  void ResetMotion() { motion_count_ = 0; }

  /// Latches a fault at time `now_s` (nothing if one is latched already).
  void Trip(Fault fault, double now_s);
  /// Clears the latched fault (the controller resumes); the trip count and
  /// the first trip's time and fault stay.
  void Rearm();
  bool tripped() const { return fault_ != Fault::kNone; }
  Fault fault() const { return fault_; }
  double trip_time_s() const { return trip_time_s_; }
  int trips() const { return trips_; }
  Fault first_fault() const { return first_fault_; }
  double first_trip_time_s() const { return first_trip_time_s_; }

  /// Per sensor: whether the newest sample was valid (connected, fresh, a
  /// target) at the last CheckSensors, and the median of its last three new
  /// samples (m; robust to one outlier).
  bool sensor_valid(int i) const { return valid_[static_cast<size_t>(i)]; }
  double median_range_m(int i) const;
  /// Factor (1 → 0, raised cosine over stop_ramp_s) applied to the joint
  /// velocity measured at the trip.
  double StopScale(double now_s) const;
  /// How the controller must react to the latched fault.
  Reaction reaction() const;
  /// The sensor with the smallest newest range at the last check (the side
  /// the head is closest to), for diagnostics.
  int closest_sensor() const { return closest_sensor_; }
  const Options& options() const { return options_; }

 private:
  // Per sensor: its last kHistory new samples (range, stamp), newest at
  // `next − 1`, and whether each of the last three predicted an approach.
  static constexpr int kHistory = 16;
  struct History {
    double last_stamp_s = -1.0;
    double range_m = 0.0;
    std::array<double, kHistory> ranges{};
    std::array<double, kHistory> stamps{};
    int count = 0;
    int next = 0;
    std::array<bool, 3> close{};
    int next_vote = 0;
  };
  void UpdateApproach(size_t i, const TofSample& s);
  int Votes(size_t i) const;

  Options options_;
  std::array<int, 7> no_target_ticks_{};
  std::array<History, 7> history_{};
  int closest_sensor_ = 0;
  std::array<bool, 7> valid_{};
  Fault fault_ = Fault::kNone;
  double trip_time_s_ = 0.0;
  int trips_ = 0;
  Fault first_fault_ = Fault::kNone;
  double first_trip_time_s_ = 0.0;
  // CheckMotion's velocity history, newest at motion_next_ − 1.
  static constexpr int kMotionHistory = 64;
  std::array<Eigen::Vector3d, kMotionHistory> motion_v_{};
  std::array<double, kMotionHistory> motion_t_{};
  int motion_count_ = 0;
  int motion_next_ = 0;
};

/// The stale-sample limit from the sensor timing: a sensor publishes a
/// sample `latency_s` after taking it and takes one every `sample_period_s`,
/// so its newest sample is at most latency + period old; the limit allows
/// `missed_samples` more periods before the data count as stale.
double StaleSampleLimit(double sample_period_s, double latency_s, int missed_samples);

/// "sensor_lost", "no_target", … for reports.
const char* FaultName(SafetySupervisor::Fault fault);

}  // namespace testbed::control
