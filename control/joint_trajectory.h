#pragma once
// Joint-space reference trajectories: rest-to-rest quintic (minimum-jerk)
// segments through waypoints, sampled for (q, dq, ddq).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace testbed::control {

/// One sample of a joint reference: position (rad), velocity (rad/s),
/// acceleration (rad/s²).
struct JointReference {
  Eigen::VectorXd q;
  Eigen::VectorXd dq;
  Eigen::VectorXd ddq;
};

/// Piecewise quintic through waypoints, at rest at each waypoint, so that
/// velocity and acceleration are continuous and bounded.
class QuinticWaypointTrajectory {
 public:
  /// `waypoints` (≥ 2, equal sizes) and `segment_durations_s` (one per
  /// segment, each > 0). Throws std::invalid_argument otherwise.
  QuinticWaypointTrajectory(std::vector<Eigen::VectorXd> waypoints,
                            std::vector<double> segment_durations_s);

  int num_joints() const { return static_cast<int>(waypoints_.front().size()); }
  double duration_s() const { return end_times_.back(); }

  /// Reference at time t (clamped to [0, duration]); `out` must be sized.
  void Sample(double t_s, JointReference* out) const;
  JointReference MakeReference() const;

 private:
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> durations_;
  std::vector<double> end_times_;
};

}  // namespace testbed::control
