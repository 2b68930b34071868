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
  if (!(max_deviation.array() > 0.0).all()) {
    *why = "max_deviation must be positive";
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
    if (s.status == TofSample::Status::kDisconnected) {
      f = Fault::kSensorLost;
    } else if (s.stamp_s < 0.0 || now_s - s.stamp_s > options_.max_sample_age_s) {
      f = Fault::kStaleSample;
    } else if (s.status == TofSample::Status::kNoTarget) {
      if (++no_target_ticks_[i] > options_.max_no_target_ticks) f = Fault::kNoTarget;
    } else {
      no_target_ticks_[i] = 0;
    }
    if (result == Fault::kNone) result = f;
  }
  return result;
}

SafetySupervisor::Fault SafetySupervisor::CheckEstimate(const Pose6& estimate,
                                                        const Pose6& reference) const {
  if (!estimate.allFinite()) return Fault::kInvalidEstimate;
  if (((estimate - reference).cwiseAbs().array() > options_.max_deviation.array()).any()) {
    return Fault::kImplausibleEstimate;
  }
  return Fault::kNone;
}

void SafetySupervisor::Trip(Fault fault, double now_s) {
  if (tripped() || fault == Fault::kNone) return;
  fault_ = fault;
  trip_time_s_ = now_s;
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
    case SafetySupervisor::Fault::kSingularJacobian:
      return "singular_jacobian";
  }
  return "unknown";
}

}  // namespace testbed::control
