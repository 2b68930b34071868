#include "planning/seed_task.h"
#include "models/description/data_directory.h"

#include <stdexcept>

#include "models/description/robot_catalog.h"
#include "planning/inverse_kinematics.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::planning {

std::vector<Obstacle> SeedTaskObstacles() {
  Obstacle sphere{"ball",
                  {ShapeType::kSphere, Eigen::Vector3d(0.05, 0, 0), Eigen::Isometry3d::Identity()}};
  sphere.shape.X_FS.translation() = Eigen::Vector3d(0.5, 0.0, 0.5);
  Obstacle table{
      "table", {ShapeType::kBox, Eigen::Vector3d(0.25, 0.6, 0.125), Eigen::Isometry3d::Identity()}};
  table.shape.X_FS.translation() = Eigen::Vector3d(0.6, 0.0, 0.125);
  return {sphere, table};
}

SeedTask MakeSeedTask(double padding_m) {
  sim::InstallMujocoErrorHandlers();
  const models::RobotDescription& panda = models::Panda();
  const sim::MjModelPtr model = sim::LoadModel(models::ModelsDirectory() + "/panda.xml");
  RobotCollisionModel robot = RobotCollisionModelFromMjcf(model.get(), panda);
  models::KinematicChain chain = panda.chain;
  chain.set_base(robot.X_WB_nominal);
  CollisionWorld::Options options;
  options.padding_m = padding_m;
  options.reference_q = panda.q_home_rad;
  SeedTask task;
  task.world =
      std::make_unique<CollisionWorld>(std::move(robot), chain, SeedTaskObstacles(), options);
  task.q_min = panda.q_min_rad;
  task.q_max = panda.q_max_rad;
  const Eigen::Isometry3d X_home = chain.ToolPose(panda.q_home_rad);
  task.X_WT_start = X_home;
  task.X_WT_start.translation() = Eigen::Vector3d(0.45, 0.25, 0.5);
  task.X_WT_goal = X_home;
  task.X_WT_goal.translation() = Eigen::Vector3d(0.45, -0.25, 0.5);
  std::mt19937_64 rng(1);
  CollisionWorld* world = task.world.get();
  const IkAcceptFn free = [world](const Eigen::VectorXd& q) { return world->IsCollisionFree(q); };
  const IkResult start =
      SolveIk(chain, task.q_min, task.q_max, task.X_WT_start, panda.q_home_rad, rng, {}, free);
  if (!start.success) throw std::runtime_error("seed task start: " + start.message);
  const IkResult goal =
      SolveIk(chain, task.q_min, task.q_max, task.X_WT_goal, start.q, rng, {}, free);
  if (!goal.success) throw std::runtime_error("seed task goal: " + goal.message);
  task.q_start = start.q;
  task.q_goal = goal.q;
  return task;
}

}  // namespace testbed::planning
