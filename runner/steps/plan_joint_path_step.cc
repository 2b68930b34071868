#include "runner/scenario/scenario_fields.h"
#include "runner/steps/plan_joint_path_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"
#include "planning/inverse_kinematics.h"
#include "planning/path_postprocessing.h"
#include "runner/run/run_context.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::runner {
namespace {

std::unique_ptr<Step> ParsePlanJointPath(MapReader& r, const Scenario& scenario) {
  PlanJointPathConfig step;
  step.robot = ReadScenarioRobot(r, scenario);
  step.start_m = r.Required("start_m").AsVector(3, Range::Between(-5, 5));
  const YamlValue goal = r.Required("goal_m");
  step.goal_m = goal.AsVector(3, Range::Between(-5, 5));
  // A planner asked to go nowhere returns a loop from q back to q, whose
  // scores (path ratios, feedforward gains) are then meaningless.
  if ((step.goal_m - step.start_m).norm() < 1e-3) {
    goal.Fail("the goal is within 1 mm of start_m: there is nothing to plan");
  }
  if (auto rpy = r.Optional("ee_rpy_rad"))
    step.ee_rpy_rad = rpy->AsVector(3, Range::Between(-7, 7));
  step.model_step = r.String("model", "");

  if (auto planner = r.Optional("planner")) {
    if (!planning::ParsePlannerType(planner->AsString(), &step.planner.type)) {
      planner->Fail("expected one of: " + planning::PlannerTypeNames() + "; got '" +
                    planner->AsString() + "'");
    }
  }
  step.planner.range_rad = r.Number("range_rad", step.planner.range_rad, Range::AtLeast(0));
  step.planner.goal_bias = r.Number("goal_bias", step.planner.goal_bias, Range::Between(0, 1));
  step.planner.motion_resolution_rad = r.Number(
      "motion_resolution_rad", step.planner.motion_resolution_rad, Range::Between(1e-4, 0.5));
  step.planner.rrt_star_iterations = static_cast<int>(
      r.Integer("rrt_star_iterations", step.planner.rrt_star_iterations, Range::Between(1, 1e7)));
  step.planner.optimization_checks =
      r.Integer("optimization_checks", step.planner.optimization_checks, Range::Between(1, 1e10));
  step.planner.max_validity_checks =
      r.Integer("max_validity_checks", step.planner.max_validity_checks, Range::Between(1, 1e10));
  step.planner.failsafe_time_s =
      r.Number("failsafe_time_s", step.planner.failsafe_time_s, Range::Between(0.1, 3600));
  step.padding_m = r.Number("padding_m", step.padding_m, Range::Between(0, 0.2));
  step.shortcut_iterations = static_cast<int>(
      r.Integer("shortcut_iterations", step.shortcut_iterations, Range::Between(0, 1e6)));
  step.bezier_blend_fraction =
      r.Number("bezier_blend_fraction", step.bezier_blend_fraction, {0.0, 0.5, true});
  step.velocity_scale = r.Number("velocity_scale", step.velocity_scale, {0.0, 1.0, true});
  step.acceleration_scale =
      r.Number("acceleration_scale", step.acceleration_scale, {0.0, 1.0, true});
  step.dt_s = r.Number("dt_s", step.dt_s, Range::Between(0.001, 0.1));
  return std::make_unique<PlanJointPathStep>(std::move(step));
}

std::string Vec3(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return buf;
}

// Series `<step>_<what>`: one row per waypoint of `path` (waypoint, q<j>_rad).
void RecordWaypoints(RunContext& context, const std::string& step, const std::string& what,
                     const planning::JointPath& path, int n) {
  std::vector<std::string> columns = {"waypoint"};
  for (const std::string& q : NumberedColumns("q", n, "rad")) columns.push_back(q);
  Series& series = context.AddSeries(step, what, columns);
  if (!series.enabled()) return;
  std::vector<double> row;
  for (size_t k = 0; k < path.size(); ++k) {
    row = {static_cast<double>(k)};
    row.insert(row.end(), path[k].data(), path[k].data() + path[k].size());
    series.Append(row);
  }
}

}  // namespace

std::vector<planning::Obstacle> ObstaclesFromWorld(const std::vector<sim::WorldObject>& objects) {
  std::vector<planning::Obstacle> out;
  for (const sim::WorldObject& o : objects) {
    planning::Obstacle obstacle;
    obstacle.name = o.name;
    switch (o.shape) {
      case sim::ObjectShape::kSphere:
        obstacle.shape.type = planning::ShapeType::kSphere;
        break;
      case sim::ObjectShape::kBox:
        obstacle.shape.type = planning::ShapeType::kBox;
        break;
      case sim::ObjectShape::kCapsule:
        obstacle.shape.type = planning::ShapeType::kCapsule;
        break;
      case sim::ObjectShape::kCylinder:
        obstacle.shape.type = planning::ShapeType::kCylinder;
        break;
    }
    obstacle.shape.size_m = o.size_m;
    obstacle.shape.X_FS = Eigen::Isometry3d::Identity();
    obstacle.shape.X_FS.translation() = o.position_m;
    // R = Rz·Ry·Rx, as sim/world_object.h composes it.
    obstacle.shape.X_FS.linear() = (Eigen::AngleAxisd(o.rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(o.rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(o.rpy_rad.x(), Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
    out.push_back(obstacle);
  }
  return out;
}

StepTypeInfo PlanJointPathStepType() {
  return {"plan_joint_path",
          "IK + OMPL joint-space planning with FCL, shortcutting, Bézier smoothing, time "
          "parameterization",
          PlanJointPathMetrics(),
          &ParsePlanJointPath,
          {"", PlanJointPathKeys()}};
}

void PlanJointPathStep::Run(const std::string& step_name, RunContext& context) const {
  const PlanJointPathConfig& step = config_;
  const models::RobotDescription& robot = context.scenario().Robot(step.robot);
  const int n = robot.num_joints();

  // The planner's world: the nominal MJCF's collision geometry (never the
  // simulated one) and the scenario's objects, which a real cell would know.
  const sim::MjModelPtr nominal = sim::LoadModel(context.scenario().world.model_path);
  // Its link shapes are placed in the link frames by the description the
  // MJCF is built from (the user's own for their own arm and MJCF, the
  // bundled one for a bundled model), whatever description the scenario
  // loaded for planning (e.g. a calibration).
  planning::RobotCollisionModel collision_model = planning::RobotCollisionModelFromMjcf(
      nominal.get(), *context.world().Robot(step.robot).description);
  // The description's chain starts in the base body's frame.
  models::KinematicChain chain = robot.chain;
  chain.mount_on(collision_model.X_WB_nominal);
  if (!step.model_step.empty()) {
    chain = context.Artifact<models::KinematicChain>(step.model_step,
                                                     "a kinematic model (models::KinematicChain)");
    if (chain.num_joints() != n) {
      throw std::runtime_error("step '" + step_name + "': the model from '" + step.model_step +
                               "' has " + std::to_string(chain.num_joints()) + " joints, the " +
                               step.robot + " " + std::to_string(n));
    }
  }
  const std::vector<planning::Obstacle> obstacles =
      ObstaclesFromWorld(context.scenario().world.objects);
  planning::CollisionWorld::Options world_options;
  world_options.padding_m = step.padding_m;
  world_options.reference_q = robot.q_home_rad;
  planning::CollisionWorld world(collision_model, chain, obstacles, world_options);
  const planning::StateValidityFn is_valid = [&world](const Eigen::VectorXd& q) {
    return world.IsCollisionFree(q);
  };

  // One named stream per random task, so that each stays put when another
  // changes how much it draws.
  std::mt19937_64& ik_rng = context.Rng("steps." + step_name + ".ik");
  std::mt19937_64& shortcut_rng = context.Rng("steps." + step_name + ".shortcut");
  planning::PlannerOptions planner_options = step.planner;
  planner_options.seed =
      static_cast<std::uint32_t>(context.Rng("steps." + step_name + ".planner")() >> 32);

  // IK: start from home, goal from the start solution (same arm posture).
  Eigen::Isometry3d X_target = chain.ToolPose(robot.q_home_rad);
  if (step.ee_rpy_rad) X_target = models::PoseFromXyzRpy(Eigen::Vector3d::Zero(), *step.ee_rpy_rad);
  Eigen::Isometry3d X_start = X_target, X_goal = X_target;
  X_start.translation() = step.start_m;
  X_goal.translation() = step.goal_m;
  const planning::IkResult ik_start = planning::SolveIk(
      chain, robot.q_min_rad, robot.q_max_rad, X_start, robot.q_home_rad, ik_rng, {}, is_valid);
  if (!ik_start.success) {
    throw StepFailure("step '" + step_name + "': start " + Vec3(step.start_m) + ": " +
                      ik_start.message);
  }
  const planning::IkResult ik_goal = planning::SolveIk(chain, robot.q_min_rad, robot.q_max_rad,
                                                       X_goal, ik_start.q, ik_rng, {}, is_valid);
  if (!ik_goal.success) {
    throw StepFailure("step '" + step_name + "': goal " + Vec3(step.goal_m) + ": " +
                      ik_goal.message);
  }

  const planning::PlanResult plan = planning::PlanJointPath(
      ik_start.q, ik_goal.q, robot.q_min_rad, robot.q_max_rad, is_valid, planner_options);
  // For the benchmark log, solved or not (a time is never a metric).
  context.RecordTiming(step_name, "planning_s", plan.planning_time_s);
  context.RecordTiming(step_name, "validity_checks", static_cast<double>(plan.validity_checks));
  // The wall-clock failsafe depends on the machine: an error, never data.
  if (plan.status == planning::PlanResult::Status::kTimeout)
    throw std::runtime_error("step '" + step_name + "': " + plan.message);
  if (!plan.solved()) throw StepFailure("step '" + step_name + "': no path found: " + plan.message);
  if (context.verbose())
    std::printf("%s: %s in %.1f ms\n", step_name.c_str(), plan.message.c_str(),
                1e3 * plan.planning_time_s);
  context.report_progress(0.5);

  planning::ShortcutOptions shortcut_options;
  shortcut_options.iterations = step.shortcut_iterations;
  shortcut_options.resolution_rad = step.planner.motion_resolution_rad;
  const planning::JointPath shortcut =
      planning::ShortcutPath(plan.path, is_valid, shortcut_rng, shortcut_options);
  planning::BezierOptions bezier_options;
  bezier_options.blend_fraction = step.bezier_blend_fraction;
  bezier_options.resolution_rad = step.planner.motion_resolution_rad;
  planning::BezierStats bezier_stats;
  const planning::JointPath smooth =
      planning::BezierSmooth(shortcut, is_valid, bezier_options, &bezier_stats);

  planning::TimeParameterizationOptions timing_options;
  timing_options.dt_s = step.dt_s;
  const planning::TimeParameterizationResult timed =
      planning::TimeParameterize(smooth, step.velocity_scale * robot.dq_max_rad_s,
                                 step.acceleration_scale * robot.ddq_max_rad_s2, timing_options);

  PlannedMotion motion{step.robot,      chain,     timed.trajectory, {}, step.start_m, step.goal_m,
                       collision_model, obstacles, robot.q_home_rad};
  RecordWaypoints(context, step_name, "raw_path", plan.path, n);
  RecordWaypoints(context, step_name, "shortcut_path", shortcut, n);
  std::vector<std::string> columns = {"time_s"};
  for (const std::string& q : NumberedColumns("q", n, "rad")) columns.push_back(q);
  columns.push_back("clearance_mm");
  Series& series = context.AddSeries(step_name, "trajectory", columns);
  series.Plot({"Planned joint trajectory (rad)", "time_s", NumberedColumns("q", n, "rad")});
  // Without obstacles the column is empty: a plot of it would hold no data.
  if (!obstacles.empty())
    series.Plot(
        {"Obstacle clearance along the planned trajectory (mm)", "time_s", {"clearance_mm"}});
  double clearance = std::numeric_limits<double>::infinity();
  double self_distance = std::numeric_limits<double>::infinity();
  models::ChainData data = chain.MakeData();
  std::vector<double> row;
  for (size_t k = 0; k < timed.trajectory.q.size(); ++k) {
    const Eigen::VectorXd& q = timed.trajectory.q[k];
    const double distance = world.ObstacleDistance(q);
    clearance = std::min(clearance, distance);
    self_distance = std::min(self_distance, world.SelfDistanceAtCurrent());
    chain.ForwardKinematics(q, &data);
    motion.ee_path_m.push_back(data.X_WT.translation());
    if (series.enabled()) {
      row = {timed.trajectory.dt_s * static_cast<double>(k)};
      row.insert(row.end(), q.data(), q.data() + q.size());
      row.push_back(obstacles.empty() ? std::numeric_limits<double>::quiet_NaN() : 1e3 * distance);
      series.Append(row);
    }
  }
  if (obstacles.empty()) clearance = 0.0;  // nothing to clear: report 0, never ∞

  const double raw = planning::PathLength(plan.path);
  const double final_length = planning::PathLength(smooth);
  context.SetMetric(step_name, "path_length_raw_rad", raw);
  context.SetMetric(step_name, "path_length_shortcut_rad", planning::PathLength(shortcut));
  context.SetMetric(step_name, "path_length_final_rad", final_length);
  context.SetMetric(step_name, "final_to_raw_length_ratio", raw > 0 ? final_length / raw : 1.0);
  context.SetMetric(step_name, "min_clearance_mm", 1e3 * clearance);
  context.SetMetric(step_name, "min_self_distance_mm",
                    std::isfinite(self_distance) ? 1e3 * self_distance : 0.0);
  context.SetMetric(step_name, "duration_s", timed.trajectory.duration_s());
  context.SetMetric(step_name, "raw_waypoints", static_cast<double>(plan.path.size()));
  context.SetMetric(step_name, "validity_checks", static_cast<double>(plan.validity_checks));
  context.SetMetric(step_name, "smoothing_fallbacks", bezier_stats.fallbacks);
  context.SetMetric(step_name, "max_velocity_ratio", timed.max_velocity_ratio);
  context.SetMetric(step_name, "max_acceleration_ratio", timed.max_acceleration_ratio);
  context.Publish(step_name, std::move(motion));
}

}  // namespace testbed::runner
