#include "control/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::control {

bool SafetySupervisor::Options::IsValid(std::string* why) const {
  if (!(max_sample_age_s > 0.0) || !(stop_ramp_s > 0.0) || max_no_target_ticks < 0) {
    *why = "need max_sample_age_s > 0, stop_ramp_s > 0, max_no_target_ticks >= 0";
    return false;
  }
  for (size_t i = 0; i < partner.size(); ++i) {
    if (partner[i] < -1 || partner[i] > 6 || partner[i] == static_cast<int>(i)) {
      *why = "partner must name another sensor (0-6) or be -1";
      return false;
    }
  }
  if (!(max_deviation.array() > 0.0).all()) {
    *why = "max_deviation must be positive";
    return false;
  }
  if (!std::isfinite(contact_force_limit_N) || !std::isfinite(min_distance_m) ||
      !(approach_horizon_s >= 0.0) || !(approach_baseline_s >= 0.0) ||
      !std::isfinite(max_accel_m_s2) || !(accel_window_s > 0.0)) {
    *why =
        "need finite contact_force_limit_N, min_distance_m and max_accel_m_s2, "
        "approach_horizon_s >= 0, approach_baseline_s >= 0, accel_window_s > 0";
    return false;
  }
  return true;
}

SafetySupervisor::SafetySupervisor(Options options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("SafetySupervisor: " + why);
}

SafetySupervisor::Fault SafetySupervisor::CheckSensors(const std::array<TofSample, 7>& samples,
                                                       double now_s) {
  Fault result = Fault::kNone;
  for (size_t i = 0; i < samples.size(); ++i) {
    const TofSample& s = samples[i];
    Fault f = Fault::kNone;
    valid_[i] = false;
    if (s.status == TofSample::Status::kDisconnected) {
      f = Fault::kSensorLost;
    } else if (s.stamp_s < 0.0 || now_s - s.stamp_s > options_.max_sample_age_s) {
      f = Fault::kStaleSample;
    } else if (s.status == TofSample::Status::kNoTarget) {
      if (++no_target_ticks_[i] > options_.max_no_target_ticks) f = Fault::kNoTarget;
    } else {
      no_target_ticks_[i] = 0;
      UpdateApproach(i, s);
      valid_[i] = true;
    }
    if (result == Fault::kNone) result = f;
  }
  for (size_t i = 0; i < samples.size() && result == Fault::kNone; ++i) {
    const int p = options_.partner[i];
    const bool approach =
        p < 0 ? Votes(i) == 3 : Votes(i) >= 2 && Votes(static_cast<size_t>(p)) >= 2;
    if (approach) result = Fault::kApproach;
  }
  // The closest side: the smallest newest range.
  for (size_t i = 0; i < history_.size(); ++i) {
    const History& h = history_[i];
    const History& c = history_[static_cast<size_t>(closest_sensor_)];
    if (h.count > 0 && (c.count == 0 || h.range_m < c.range_m))
      closest_sensor_ = static_cast<int>(i);
  }
  return result;
}

int SafetySupervisor::Votes(size_t i) const {
  const History& h = history_[i];
  return static_cast<int>(std::count(h.close.begin(), h.close.end(), true));
}

void SafetySupervisor::UpdateApproach(size_t i, const TofSample& s) {
  History& h = history_[i];
  if (s.stamp_s <= h.last_stamp_s) return;  // not a new sample
  h.ranges[static_cast<size_t>(h.next)] = s.range_m;
  h.stamps[static_cast<size_t>(h.next)] = s.stamp_s;
  h.next = (h.next + 1) % kHistory;
  h.count = std::min(h.count + 1, kHistory);
  h.range_m = s.range_m;
  h.last_stamp_s = s.stamp_s;
  // The closing speed (m/s, > 0 approaching) from the newest sample and the
  // newest one at least approach_baseline_s older (else the oldest kept).
  double closing = 0.0;
  for (int back = 1; back < h.count; ++back) {
    const size_t j = static_cast<size_t>((h.next - 1 - back + 2 * kHistory) % kHistory);
    const double span = s.stamp_s - h.stamps[j];
    if (span >= options_.approach_baseline_s || back == h.count - 1) {
      if (span > 0.0) closing = std::max(0.0, (h.ranges[j] - s.range_m) / span);
      break;
    }
  }
  const double predicted = s.range_m - closing * options_.approach_horizon_s;
  const bool enabled = options_.min_distance_m > 0.0;
  h.close[static_cast<size_t>(h.next_vote)] = enabled && predicted < options_.min_distance_m;
  h.next_vote = (h.next_vote + 1) % 3;
}

namespace {
// Median of the `count` (1-3) newest of three values in a ring.
double MedianOfThree(const std::array<double, 3>& v, int count) {
  if (count >= 3) return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
  return count == 2 ? std::min(v[0], v[1]) : v[0];  // fewer: the smaller, to err on the safe side
}
}  // namespace

double SafetySupervisor::median_range_m(int i) const {
  const History& h = history_[static_cast<size_t>(i)];
  if (h.count == 0) return 0.0;
  std::array<double, 3> last{};
  const int n = std::min(h.count, 3);
  for (int back = 0; back < n; ++back) {
    last[static_cast<size_t>(back)] =
        h.ranges[static_cast<size_t>((h.next - 1 - back + kHistory) % kHistory)];
  }
  return MedianOfThree(last, n);
}

SafetySupervisor::Fault SafetySupervisor::CheckMotion(const Eigen::Vector3d& velocity_m_s,
                                                      double now_s) {
  motion_v_[static_cast<size_t>(motion_next_)] = velocity_m_s;
  motion_t_[static_cast<size_t>(motion_next_)] = now_s;
  motion_next_ = (motion_next_ + 1) % kMotionHistory;
  motion_count_ = std::min(motion_count_ + 1, kMotionHistory);
  if (!(options_.max_accel_m_s2 > 0.0)) return Fault::kNone;
  // The newest velocity against the newest one at least accel_window_s older.
  for (int back = 1; back < motion_count_; ++back) {
    const size_t j = static_cast<size_t>((motion_next_ - 1 - back + 2 * kMotionHistory) %
                                         kMotionHistory);
    const double span = now_s - motion_t_[j];
    if (span >= options_.accel_window_s - 1e-12) {
      const double a = (velocity_m_s - motion_v_[j]).norm() / span;
      return a > options_.max_accel_m_s2 ? Fault::kImplausibleMotion : Fault::kNone;
    }
  }
  return Fault::kNone;
}

SafetySupervisor::Fault SafetySupervisor::CheckContact(double external_force_N) const {
  if (options_.contact_force_limit_N > 0.0 && external_force_N > options_.contact_force_limit_N) {
    return Fault::kContact;
  }
  return Fault::kNone;
}

SafetySupervisor::Reaction SafetySupervisor::reaction() const {
  switch (fault_) {
    case Fault::kNone:
      return Reaction::kNone;
    case Fault::kContact:
    case Fault::kApproach:
      return Reaction::kRetreat;
    default:
      return Reaction::kStop;
  }
}

double StaleSampleLimit(double sample_period_s, double latency_s, int missed_samples) {
  return latency_s + (1.0 + std::max(0, missed_samples)) * sample_period_s;
}

SafetySupervisor::Fault SafetySupervisor::CheckEstimate(const Pose6& estimate,
                                                        const Pose6& reference) const {
  return CheckEstimate(estimate, reference, options_.max_deviation);
}

SafetySupervisor::Fault SafetySupervisor::CheckEstimate(const Pose6& estimate,
                                                        const Pose6& reference,
                                                        const Pose6& allowance) const {
  if (!estimate.allFinite()) return Fault::kInvalidEstimate;
  if (((estimate - reference).cwiseAbs().array() > allowance.array()).any()) {
    return Fault::kImplausibleEstimate;
  }
  return Fault::kNone;
}

void SafetySupervisor::Trip(Fault fault, double now_s) {
  if (tripped() || fault == Fault::kNone) return;
  fault_ = fault;
  trip_time_s_ = now_s;
  if (trips_++ == 0) {
    first_fault_ = fault;
    first_trip_time_s_ = now_s;
  }
}

void SafetySupervisor::Rearm() {
  fault_ = Fault::kNone;
  no_target_ticks_.fill(0);
  // The approach votes that tripped must not trip again at once: the
  // resume conditions saw the head clear of the platform.
  for (History& h : history_) h.close.fill(false);
  ResetMotion();
}

double SafetySupervisor::StopScale(double now_s) const {
  if (!tripped()) return 1.0;
  // Raised cosine: velocity and acceleration are continuous at both ends, so
  // the internal controller is not jerked (a linear ramp makes the arm
  // overshoot its decelerating reference and creep back).
  constexpr double kPi = 3.14159265358979323846;
  const double tau = std::clamp((now_s - trip_time_s_) / options_.stop_ramp_s, 0.0, 1.0);
  return tau >= 1.0 ? 0.0 : 0.5 * (1.0 + std::cos(kPi * tau));
}

const char* FaultName(SafetySupervisor::Fault fault) {
  switch (fault) {
    case SafetySupervisor::Fault::kNone:
      return "none";
    case SafetySupervisor::Fault::kSensorLost:
      return "sensor_lost";
    case SafetySupervisor::Fault::kNoTarget:
      return "no_target";
    case SafetySupervisor::Fault::kStaleSample:
      return "stale_sample";
    case SafetySupervisor::Fault::kInvalidEstimate:
      return "invalid_estimate";
    case SafetySupervisor::Fault::kImplausibleEstimate:
      return "implausible_estimate";
    case SafetySupervisor::Fault::kInconsistentEstimate:
      return "inconsistent_estimate";
    case SafetySupervisor::Fault::kSingularJacobian:
      return "singular_jacobian";
    case SafetySupervisor::Fault::kContact:
      return "contact";
    case SafetySupervisor::Fault::kApproach:
      return "approach";
    case SafetySupervisor::Fault::kImplausibleMotion:
      return "implausible_motion";
  }
  return "unknown";
}

}  // namespace testbed::control
