#pragma once
// What the simulated world really is: the injected geometry and joint errors
// of each robot, where each laser tracker really stands, and where the points
// a step measured really were. World features write it while they apply, a
// measuring step records the noise-free positions of what it measured; only
// scoring reads it. It is its own type,
// not an artifact keyed by a string, so that no step finds it by accident and
// every read is a visible `TruthForScoring()`.

#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/actual_geometry.h"
#include "sim/joint_eccentricity.h"
#include "sim/robot_dynamics.h"

namespace testbed::runner {

class Truth {
 public:
  // ---- written by world features ----
  void SetGeometry(const std::string& robot, sim::ActualGeometry geometry);
  void SetEccentricity(const std::string& robot, std::vector<sim::JointMotionErrors> errors);
  void SetDynamics(const std::string& robot, sim::ActualDynamics dynamics);
  void SetTrackerStation(const std::string& tracker, const Eigen::Isometry3d& X_WS);
  /// The robot's links drift thermally (a later joint_eccentricity entry
  /// would undo it: its hook rewrites the links each step).
  void SetThermalDrift(const std::string& robot) { thermal_drift_.insert(robot); }
  bool HasThermalDrift(const std::string& robot) const { return thermal_drift_.count(robot) > 0; }
  /// The true positions of a set of measured points (e.g. a step's workspace
  /// readings, in that tracker's frame), under a key the step documents.
  void SetMeasuredPoints(const std::string& key, std::vector<Eigen::Vector3d> points);

  // ---- read by scoring ----
  /// The robot's actual geometry, or nullptr if none was injected (the
  /// simulated robot is then the nominal one).
  const sim::ActualGeometry* Geometry(const std::string& robot) const;
  /// The injected joint motion errors, or nullptr if none were.
  const std::vector<sim::JointMotionErrors>* Eccentricity(const std::string& robot) const;
  /// The robot's actual dynamics (link inertias, friction, armature, payload,
  /// stiffness), or nullptr if none were injected.
  const sim::ActualDynamics* Dynamics(const std::string& robot) const;
  /// Where the tracker really stands; throws std::out_of_range for an
  /// unknown tracker (a sensor always records its station).
  const Eigen::Isometry3d& TrackerStation(const std::string& tracker) const;
  /// The points recorded under `key`; throws std::out_of_range if none were.
  const std::vector<Eigen::Vector3d>& MeasuredPoints(const std::string& key) const;

 private:
  std::map<std::string, sim::ActualGeometry> geometry_;
  std::map<std::string, std::vector<sim::JointMotionErrors>> eccentricity_;
  std::map<std::string, sim::ActualDynamics> dynamics_;
  std::map<std::string, Eigen::Isometry3d> tracker_stations_;
  std::set<std::string> thermal_drift_;
  std::map<std::string, std::vector<Eigen::Vector3d>> measured_points_;
};

}  // namespace testbed::runner
