#pragma once
// `type: plan_joint_path`: seed 001's planning part on the whole arm. IK for
// the end-effector start and goal, OMPL planning in joint space against an
// FCL collision world (the robot's MJCF capsules, the scenario's objects,
// self-collision), random shortcutting, Bézier smoothing with collision
// re-check, and time parameterization within the joint velocity and
// acceleration limits sampled at dt = 0.01 s. Publishes a PlannedMotion for
// an `execute_trajectory` step.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/kinematic_chain.h"
#include "planning/collision_world.h"
#include "planning/joint_space_planner.h"
#include "planning/time_parameterization.h"
#include "runner/scenario/scenario.h"
#include "runner/steps/step.h"

namespace testbed::runner {

/// What a plan step hands to the control step (artifact "a planned motion").
struct PlannedMotion {
  std::string robot;
  /// The kinematic model the plan was made with (nominal or calibrated).
  models::KinematicChain chain;
  planning::SampledTrajectory trajectory;  ///< q every dt_s, rest to rest
  std::vector<Eigen::Vector3d> ee_path_m;  ///< model flange position per sample
  Eigen::Vector3d start_target_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_target_m = Eigen::Vector3d::Zero();
  planning::RobotCollisionModel collision_model;  ///< from the nominal MJCF
  std::vector<planning::Obstacle> obstacles;
  Eigen::VectorXd reference_q;  ///< self-collision reference (see CollisionWorld::Options)
};

struct PlanJointPathConfig {
  std::string robot;
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_m = Eigen::Vector3d::Zero();
  /// Flange orientation (roll, pitch, yaw about fixed axes); unset: the
  /// orientation the model gives at the robot's home pose.
  std::optional<Eigen::Vector3d> ee_rpy_rad;
  /// Name of an earlier step that published a models::KinematicChain to plan
  /// with; empty: the nominal chain placed at the nominal MJCF's base.
  std::string model_step;
  planning::PlannerOptions planner;
  double padding_m = 0.01;
  int shortcut_iterations = 200;
  double bezier_blend_fraction = 0.45;
  double velocity_scale = 1.0;      ///< fraction of the catalog's dq_max
  double acceleration_scale = 1.0;  ///< fraction of Franka's ddq_max
  double dt_s = 0.01;
};

class PlanJointPathStep : public Step {
 public:
  explicit PlanJointPathStep(PlanJointPathConfig config) : config_(std::move(config)) {}
  const PlanJointPathConfig& config() const { return config_; }

  /// Plans, post-processes and publishes the motion; records path lengths
  /// (raw, shortcut, final), the clearance of the final trajectory and the
  /// limit ratios. Throws (exit 2) on an unreachable target or no path.
  void Run(const std::string& name, RunContext& context) const override;

 private:
  PlanJointPathConfig config_;
};

StepTypeInfo PlanJointPathStepType();

/// The scenario's static objects as planning obstacles.
std::vector<planning::Obstacle> ObstaclesFromWorld(const std::vector<sim::WorldObject>& objects);

}  // namespace testbed::runner
