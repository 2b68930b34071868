#pragma once
// Error injection: makes the simulated robot's geometry differ from the
// nominal one, by rewriting body and site poses of the loaded MuJoCo model.
// Only sim/ and scoring know what was injected.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"
#include "sim/world.h"

namespace testbed::sim {

/// The geometry the simulated robot really has.
struct ActualGeometry {
  /// The robot's actual chain in its base body frame: X_WB is the base error
  /// (actual base body pose relative to its nominal pose), each joint's
  /// before/after/θ0 (θ0 includes the joint zero offset), X_NT the actual
  /// flange in the last link frame.
  models::KinematicChain chain;
  /// Optional extra displacement of individual sites on the last link (a
  /// reflector seated off its nominal nest), in the flange frame (m).
  std::vector<std::pair<int, Eigen::Vector3d>> site_offsets_F;
};

/// Rewrites the model so that the simulated robot has `actual` geometry:
/// the base body pose, every link body pose relative to its parent
/// (P_i = after_{i−1} · before_i · Rz(θ0_i)), and the sites of the last link
/// (they keep their pose relative to the flange, which moves to after_{n−1} ·
/// X_NT). Must be applied once, to a model with nominal geometry.
/// Throws std::invalid_argument if the chain does not match the robot.
void ApplyActualGeometry(World& world, const RobotBinding& robot, const ActualGeometry& actual);

}  // namespace testbed::sim
