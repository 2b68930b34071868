#pragma once
// Seed 001's planning part as one call: inverse kinematics for the start and
// goal tool poses (the goal from the start's solution, so the arm keeps its
// posture), a collision-free joint path, shortcutting, Bézier smoothing and
// time parameterisation within the joint speed and acceleration limits. The
// validity function is the caller's collision world: the nominal cell, never
// the simulated one.

#include <random>
#include <string>

#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"
#include "planning/inverse_kinematics.h"
#include "planning/joint_space_planner.h"
#include "planning/path_postprocessing.h"
#include "planning/time_parameterization.h"

namespace testbed::planning {

struct MotionRequest {
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();  ///< tool pose, chain's world
  Eigen::Isometry3d X_goal = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_seed;  ///< where the start's IK begins (e.g. home)
  Eigen::VectorXd q_min, q_max;
  Eigen::VectorXd dq_max, ddq_max;  ///< the trajectory's limits (rad/s, rad/s²)
  PlannerOptions planner;
  ShortcutOptions shortcut;
  BezierOptions bezier;
  TimeParameterizationOptions timing;
};

struct MotionSummary {
  enum class Status { kSolved, kStartUnreachable, kGoalUnreachable, kNoPath, kTimeout };
  Status status = Status::kNoPath;
  std::string message;  ///< why it is not solved: IK's or the planner's message
  IkResult ik_start, ik_goal;
  PlanResult plan;  ///< filled once both IK solutions exist, solved or not
  JointPath shortcut, smooth;
  BezierStats bezier;
  TimeParameterizationResult timed;
  bool solved() const { return status == Status::kSolved; }
  /// True when the planner ran (its time and checks are data, solved or not).
  bool planned() const {
    return status != Status::kStartUnreachable && status != Status::kGoalUnreachable;
  }
};

/// Plans `request` for `chain`. IK draws from `ik_rng`, shortcutting from
/// `shortcut_rng`, the planner from request.planner.seed: one stream per
/// random task, so each stays put when another changes how much it draws.
MotionSummary PlanMotion(const models::KinematicChain& chain, const MotionRequest& request,
                         const StateValidityFn& is_valid, std::mt19937_64& ik_rng,
                         std::mt19937_64& shortcut_rng);

}  // namespace testbed::planning
