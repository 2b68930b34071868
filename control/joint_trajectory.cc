#include "control/joint_trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace testbed::control {

QuinticWaypointTrajectory::QuinticWaypointTrajectory(std::vector<Eigen::VectorXd> waypoints,
                                                     std::vector<double> segment_durations_s)
    : waypoints_(std::move(waypoints)), durations_(std::move(segment_durations_s)) {
  if (waypoints_.size() < 2) {
    throw std::invalid_argument("trajectory needs at least 2 waypoints, got " +
                                std::to_string(waypoints_.size()));
  }
  if (durations_.size() != waypoints_.size() - 1) {
    throw std::invalid_argument("trajectory needs one duration per segment (" +
                                std::to_string(waypoints_.size() - 1) + "), got " +
                                std::to_string(durations_.size()));
  }
  double t = 0.0;
  for (size_t i = 0; i < durations_.size(); ++i) {
    if (waypoints_[i + 1].size() != waypoints_[0].size()) {
      throw std::invalid_argument(
          "waypoint " + std::to_string(i + 1) + " has " + std::to_string(waypoints_[i + 1].size()) +
          " joints, waypoint 0 has " + std::to_string(waypoints_[0].size()));
    }
    if (!(durations_[i] > 0.0)) {
      throw std::invalid_argument("segment " + std::to_string(i) + " duration must be > 0");
    }
    t += durations_[i];
    end_times_.push_back(t);
  }
}

JointReference QuinticWaypointTrajectory::MakeReference() const {
  const int n = num_joints();
  return {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
}

void QuinticWaypointTrajectory::Sample(double t_s, JointReference* out) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  const size_t seg = static_cast<size_t>(std::min<std::ptrdiff_t>(
      std::upper_bound(end_times_.begin(), end_times_.end(), t) - end_times_.begin(),
      static_cast<std::ptrdiff_t>(end_times_.size()) - 1));
  const double T = durations_[seg];
  const double s = (t - (end_times_[seg] - T)) / T;
  // Minimum-jerk blend 10s³ − 15s⁴ + 6s⁵ and its derivatives in s.
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double blend = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  const double dblend = 30.0 * s2 * (1.0 - 2.0 * s + s2) / T;
  const double ddblend = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) / (T * T);
  const Eigen::VectorXd& a = waypoints_[seg];
  const Eigen::VectorXd& b = waypoints_[seg + 1];
  out->q = a + blend * (b - a);
  out->dq = dblend * (b - a);
  out->ddq = ddblend * (b - a);
}

}  // namespace testbed::control
