#pragma once
// Safety supervisor of the head-following controller (seed 004 §5.1: a lost
// sensor once made the platform "slam into the table"; the control must shut
// down if the sensors lose connection). Watches every control tick for a lost
// or stale sensor, a reading without target, and an invalid or implausible
// pose estimate; the first fault latches and the controller brings the arm to
// a controlled stop: from the measured joint state at the fault, the joint-
// velocity reference falls to zero along a raised cosine within
// `stop_ramp_s`, keeping its direction, so the platform only decelerates (it
// never starts a move, towards the head or anywhere else) and travels
// |v|·stop_ramp_s/2 after the fault.

#include <Eigen/Core>
#include <array>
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
  };

  struct Options {
    double max_sample_age_s = 0.06;  ///< a sample older than this is stale
    int max_no_target_ticks = 3;     ///< consecutive ticks a sensor may report no target
    /// Largest |estimate − reference| per axis (m, m, m, rad, rad, rad).
    Pose6 max_deviation = (Pose6() << 0.04, 0.04, 0.04, 0.35, 0.35, 0.35).finished();
    double stop_ramp_s = 0.04;  ///< joint velocity reference to zero within this time

    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument if the options are invalid.
  explicit SafetySupervisor(Options options);

  /// Checks the sensors (call every tick, also before tracking starts).
  Fault CheckSensors(const std::array<TofSample, 7>& samples, double now_s);
  /// Checks a pose estimate against the reference.
  Fault CheckEstimate(const Pose6& estimate, const Pose6& reference) const;

  /// Latches the first fault at time `now_s`.
  void Trip(Fault fault, double now_s);
  bool tripped() const { return fault_ != Fault::kNone; }
  Fault fault() const { return fault_; }
  double trip_time_s() const { return trip_time_s_; }
  /// Factor (1 → 0, raised cosine over stop_ramp_s) applied to the joint
  /// velocity measured at the trip.
  double StopScale(double now_s) const;
  const Options& options() const { return options_; }

 private:
  Options options_;
  std::array<int, 7> no_target_ticks_{};
  Fault fault_ = Fault::kNone;
  double trip_time_s_ = 0.0;
};

/// "sensor_lost", "no_target", … for reports.
const char* FaultName(SafetySupervisor::Fault fault);

}  // namespace testbed::control
