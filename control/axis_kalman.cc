#include "control/axis_kalman.h"

#include <cmath>
#include <stdexcept>

namespace testbed::control {

bool AxisKalman::Options::IsValid(std::string* why) const {
  if (!(h_s > 0.0)) {
    *why = "h_s must be positive";
    return false;
  }
  if (!(kp_per_s >= 0.0) || !(kv_per_s >= 0.0)) {
    *why = "gains must be non-negative";
    return false;
  }
  if (h_s * kp_per_s > 1.0 || h_s * kv_per_s > 1.0) {
    *why = "h·k must be <= 1 for the forward-Euler filter (h = " + std::to_string(h_s) +
           " s, kp = " + std::to_string(kp_per_s) + ", kv = " + std::to_string(kv_per_s) + ")";
    return false;
  }
  return true;
}

AxisKalman::AxisKalman(Options options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("AxisKalman: " + why);
}

void AxisKalman::Update(double pose_measured, bool pose_valid, double velocity_measured, double u) {
  const double h = options_.h_s;
  const double pose_innovation = pose_valid ? options_.kp_per_s * (pose_measured - pose_) : 0.0;
  const double next_pose = pose_ + h * (-velocity_ + pose_innovation);
  const double next_velocity =
      velocity_ + h * (u + options_.kv_per_s * (velocity_measured - velocity_));
  pose_ = next_pose;
  velocity_ = next_velocity;
}

}  // namespace testbed::control
