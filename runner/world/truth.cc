#include "runner/world/truth.h"

#include <stdexcept>

namespace testbed::runner {

void Truth::SetGeometry(const std::string& robot, sim::ActualGeometry geometry) {
  geometry_.insert_or_assign(robot, std::move(geometry));
}

void Truth::SetEccentricity(const std::string& robot, std::vector<sim::JointMotionErrors> errors) {
  eccentricity_.insert_or_assign(robot, std::move(errors));
}

void Truth::SetDynamics(const std::string& robot, sim::ActualDynamics dynamics) {
  dynamics_.insert_or_assign(robot, std::move(dynamics));
}

const sim::ActualDynamics* Truth::Dynamics(const std::string& robot) const {
  const auto it = dynamics_.find(robot);
  return it == dynamics_.end() ? nullptr : &it->second;
}

void Truth::SetTrackerStation(const std::string& tracker, const Eigen::Isometry3d& X_WS) {
  tracker_stations_.insert_or_assign(tracker, X_WS);
}

void Truth::SetMeasuredPoints(const std::string& key, std::vector<Eigen::Vector3d> points) {
  measured_points_.insert_or_assign(key, std::move(points));
}

const std::vector<Eigen::Vector3d>& Truth::MeasuredPoints(const std::string& key) const {
  const auto it = measured_points_.find(key);
  if (it == measured_points_.end()) {
    throw std::out_of_range("no true positions recorded for '" + key + "'");
  }
  return it->second;
}

const sim::ActualGeometry* Truth::Geometry(const std::string& robot) const {
  const auto it = geometry_.find(robot);
  return it == geometry_.end() ? nullptr : &it->second;
}

const std::vector<sim::JointMotionErrors>* Truth::Eccentricity(const std::string& robot) const {
  const auto it = eccentricity_.find(robot);
  return it == eccentricity_.end() ? nullptr : &it->second;
}

const Eigen::Isometry3d& Truth::TrackerStation(const std::string& tracker) const {
  const auto it = tracker_stations_.find(tracker);
  if (it == tracker_stations_.end()) {
    throw std::out_of_range("no true station recorded for tracker '" + tracker + "'");
  }
  return it->second;
}

}  // namespace testbed::runner
