#pragma once
// `world.sensors: - type: laser_tracker`: a virtual laser tracker standing in
// the world. The scenario gives where the user placed it (what an operator
// would write down, and all the estimator may use for planning); the true
// station differs from that by a seeded placement error nobody is told.

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "runner/world/world_feature.h"
#include "sim/laser_tracker.h"

namespace testbed::runner {

/// What steps get from "sensor:<name>".
struct TrackerSensor {
  std::string name;
  /// The pose the operator wrote down (world frame); the true one is in the
  /// run's Truth, for scoring only.
  Eigen::Isometry3d X_WS_declared = Eigen::Isometry3d::Identity();
  std::shared_ptr<sim::LaserTracker> tracker;
};

WorldFeatureType LaserTrackerSensorType();

/// The tracker sensor a step names; throws std::runtime_error if absent.
const TrackerSensor& FindTrackerSensor(const RunContext& context, const std::string& name);

}  // namespace testbed::runner
