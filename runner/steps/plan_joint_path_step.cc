#include "runner/scenario/scenario_fields.h"
#include "runner/steps/plan_joint_path_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"
#include "planning/motion_pipeline.h"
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

namespace {

// The planned motion's series (waypoints, trajectory with its clearance)
// and metrics; fills the motion's flange path.
void RecordPlannedMotion(RunContext& context, const std::string& step_name,
                         const planning::MotionSummary& planned, planning::CollisionWorld& world,
                         PlannedMotion* motion) {
  const planning::PlanResult& plan = planned.plan;
  const planning::JointPath& shortcut = planned.shortcut;
  const planning::JointPath& smooth = planned.smooth;
  const planning::TimeParameterizationResult& timed = planned.timed;
  const models::KinematicChain& chain = motion->chain;
  const std::vector<planning::Obstacle>& obstacles = motion->obstacles;
  const int n = chain.num_joints();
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
    motion->ee_path_m.push_back(data.X_WT.translation());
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
  context.SetMetric(step_name, "smoothing_fallbacks", planned.bezier.fallbacks);
  context.SetMetric(step_name, "max_velocity_ratio", timed.max_velocity_ratio);
  context.SetMetric(step_name, "max_acceleration_ratio", timed.max_acceleration_ratio);
}

}  // namespace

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
  // changes how much it draws. IK: start from home, goal from the start
  // solution (same arm posture).
  std::mt19937_64& ik_rng = context.Rng("steps." + step_name + ".ik");
  std::mt19937_64& shortcut_rng = context.Rng("steps." + step_name + ".shortcut");
  planning::MotionRequest request;
  request.planner = step.planner;
  request.planner.seed =
      static_cast<std::uint32_t>(context.Rng("steps." + step_name + ".planner")() >> 32);
  Eigen::Isometry3d X_target = chain.ToolPose(robot.q_home_rad);
  if (step.ee_rpy_rad) X_target = models::PoseFromXyzRpy(Eigen::Vector3d::Zero(), *step.ee_rpy_rad);
  request.X_start = request.X_goal = X_target;
  request.X_start.translation() = step.start_m;
  request.X_goal.translation() = step.goal_m;
  request.q_seed = robot.q_home_rad;
  request.q_min = robot.q_min_rad;
  request.q_max = robot.q_max_rad;
  request.dq_max = step.velocity_scale * robot.dq_max_rad_s;
  request.ddq_max = step.acceleration_scale * robot.ddq_max_rad_s2;
  request.shortcut.iterations = step.shortcut_iterations;
  request.shortcut.resolution_rad = step.planner.motion_resolution_rad;
  request.bezier.blend_fraction = step.bezier_blend_fraction;
  request.bezier.resolution_rad = step.planner.motion_resolution_rad;
  request.timing.dt_s = step.dt_s;
  const planning::MotionSummary planned =
      planning::PlanMotion(chain, request, is_valid, ik_rng, shortcut_rng);
  using Status = planning::MotionSummary::Status;
  if (planned.status == Status::kStartUnreachable) {
    throw StepFailure("step '" + step_name + "': start " + Vec3(step.start_m) + ": " +
                      planned.message);
  }
  if (planned.status == Status::kGoalUnreachable) {
    throw StepFailure("step '" + step_name + "': goal " + Vec3(step.goal_m) + ": " +
                      planned.message);
  }
  const planning::PlanResult& plan = planned.plan;
  // For the benchmark log, solved or not (a time is never a metric).
  context.RecordTiming(step_name, "planning_s", plan.planning_time_s);
  context.RecordTiming(step_name, "validity_checks", static_cast<double>(plan.validity_checks));
  // The wall-clock failsafe depends on the machine: an error, never data.
  if (planned.status == Status::kTimeout)
    throw std::runtime_error("step '" + step_name + "': " + plan.message);
  if (!planned.solved())
    throw StepFailure("step '" + step_name + "': no path found: " + plan.message);
  if (context.verbose())
    std::printf("%s: %s in %.1f ms\n", step_name.c_str(), plan.message.c_str(),
                1e3 * plan.planning_time_s);
  context.report_progress(0.5);
  PlannedMotion motion{step.robot,      chain,       planned.timed.trajectory, {},
                       step.start_m,    step.goal_m, collision_model,          obstacles,
                       robot.q_home_rad};
  RecordPlannedMotion(context, step_name, planned, world, &motion);
  context.Publish(step_name, std::move(motion));
}

}  // namespace testbed::runner
