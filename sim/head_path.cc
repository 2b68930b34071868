#include "sim/head_path.h"

#include <algorithm>
#include <stdexcept>

namespace testbed::sim {

double QuinticBlend(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

HeadPath::HeadPath(std::vector<Offset6> waypoints, std::vector<double> durations_s)
    : waypoints_(std::move(waypoints)), durations_s_(std::move(durations_s)) {
  if (waypoints_.size() < 2 || durations_s_.size() != waypoints_.size() - 1) {
    throw std::invalid_argument("HeadPath: need >= 2 waypoints and one duration per segment");
  }
  for (double d : durations_s_) {
    if (!(d > 0.0)) throw std::invalid_argument("HeadPath: durations must be positive");
    total_s_ += d;
  }
}

HeadPath::Offset6 HeadPath::OffsetAt(double t_s) const {
  double t = std::clamp(t_s, 0.0, total_s_);
  for (size_t i = 0; i < durations_s_.size(); ++i) {
    if (t <= durations_s_[i] || i + 1 == durations_s_.size()) {
      const double s = QuinticBlend(t / durations_s_[i]);
      return waypoints_[i] + s * (waypoints_[i + 1] - waypoints_[i]);
    }
    t -= durations_s_[i];
  }
  return waypoints_.back();
}

Eigen::Isometry3d HeadTrajectory::PoseAt(double t_s) const {
  const Offset6 o = OffsetAt(t_s);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = o.head<3>();
  const Eigen::Vector3d w = o.tail<3>();
  const double angle = w.norm();
  if (angle > 0.0) X.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  return X;
}

}  // namespace testbed::sim
