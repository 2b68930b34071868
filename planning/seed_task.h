#pragma once
// Seed 001's planning task on the Panda, as a ready collision world: sphere
// obstacle at (0.5, 0, 0.5) m with radius 0.05 m, end-effector start
// (0.45, 0.25, 0.5) and goal (0.45, −0.25, 0.5), flange pointing down as in
// the Panda's home pose, plus a table in front of the robot. Shared by the
// planning tests and the planner benchmark; scenarios/panda_planning.yaml
// states the same task for the runner.

#include <memory>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planning/collision_world.h"

namespace testbed::planning {

struct SeedTask {
  std::unique_ptr<CollisionWorld> world;
  Eigen::Isometry3d X_WT_start;
  Eigen::Isometry3d X_WT_goal;
  Eigen::VectorXd q_start;  ///< IK solutions (seeded from the home pose)
  Eigen::VectorXd q_goal;
  Eigen::VectorXd q_min, q_max;
};

/// The seed's sphere and the table used by the scenario.
std::vector<Obstacle> SeedTaskObstacles();

/// Loads models/panda.xml (nominal), builds the collision world with
/// `padding_m` and solves IK for start and goal (deterministic: IK restarts
/// draw from a fixed-seed stream). Throws if IK fails.
SeedTask MakeSeedTask(double padding_m = 0.01);

}  // namespace testbed::planning
