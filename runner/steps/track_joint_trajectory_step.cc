#include "runner/scenario/scenario_fields.h"
#include "runner/steps/track_joint_trajectory_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control/joint_trajectory.h"
#include "models/description/robot_catalog.h"
#include "runner/report/joint_tracking_series.h"
#include "runner/run/overlay_text.h"
#include "runner/run/run_context.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

std::string FormatRad(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

std::unique_ptr<Step> ParseTrackJointTrajectory(MapReader& r, const Scenario& scenario) {
  TrackJointTrajectoryConfig step;
  step.robot = ReadScenarioRobot(r, scenario);
  const models::RobotDescription& description = scenario.Robot(step.robot);
  const int n = description.num_joints();

  const YamlValue waypoints = r.Required("waypoints_rad");
  for (const YamlValue& w : waypoints.AsSequence()) {
    Eigen::VectorXd q = w.AsVector(n);
    for (int i = 0; i < n; ++i) {
      if (q[i] < description.q_min_rad[i] || q[i] > description.q_max_rad[i]) {
        w.Fail("joint " + std::to_string(i + 1) + " = " + FormatRad(q[i]) + " rad is outside the " +
               step.robot + "'s limits [" + FormatRad(description.q_min_rad[i]) + ", " +
               FormatRad(description.q_max_rad[i]) + "]");
      }
    }
    step.waypoints_rad.push_back(q);
  }
  if (step.waypoints_rad.size() < 2) waypoints.Fail("expected at least 2 waypoints");

  const YamlValue durations = r.Required("segment_durations_s");
  const Eigen::VectorXd d = durations.AsVector(static_cast<int>(step.waypoints_rad.size() - 1),
                                               Range::Between(0.01, 3600));
  step.segment_durations_s.assign(d.data(), d.data() + d.size());

  if (auto kp = r.Optional("kp_Nm_per_rad"))
    step.kp_Nm_per_rad = kp->AsVector(n, Range::AtLeast(0));
  if (auto kd = r.Optional("kd_Nms_per_rad"))
    step.kd_Nms_per_rad = kd->AsVector(n, Range::AtLeast(0));

  if (auto ff = r.Optional("feedforward")) {
    const std::string text = ff->AsString();
    if (text == "none")
      step.feedforward = Feedforward::kNone;
    else if (text == "gravity")
      step.feedforward = Feedforward::kGravity;
    else if (text == "inverse_dynamics")
      step.feedforward = Feedforward::kInverseDynamics;
    else
      ff->Fail("expected one of: none, gravity, inverse_dynamics; got '" + text + "'");
  }
  step.control_rate_hz =
      r.Number("control_rate_hz", step.control_rate_hz, Range::Between(1, 10000));
  const double physics_hz = 1.0 / scenario.world.timestep_s;
  const double ratio = physics_hz / step.control_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0 - 1e-9) {
    const std::optional<YamlValue> rate = r.Optional("control_rate_hz");
    (rate ? *rate : r.self())
        .Fail("the physics rate (" + std::to_string(physics_hz) +
              " Hz) must be an integer multiple of control_rate_hz");
  }
  step.settle_s = r.Number("settle_s", step.settle_s, Range::Between(0, 3600));
  if (auto render = r.Optional("render")) {
    double duration_s = step.settle_s;
    for (const double d_s : step.segment_durations_s) duration_s += d_s;
    step.render = ParseRenderSettings(*render, duration_s);
  }
  return std::make_unique<TrackJointTrajectoryStep>(std::move(step));
}

// The segment boundaries on the time plots: where each waypoint is due and
// where the settling after the last one begins.
void MarkWaypoints(const std::vector<double>& segment_durations_s, Series* series) {
  double t = 0.0;
  for (size_t i = 0; i < segment_durations_s.size(); ++i) {
    t += segment_durations_s[i];
    const bool last = i + 1 == segment_durations_s.size();
    series->Mark(t, "waypoint " + std::to_string(i + 2) + (last ? ", settling" : ""));
  }
}

}  // namespace

StepTypeInfo TrackJointTrajectoryStepType() {
  return {"track_joint_trajectory",
          "one robot follows joint waypoints under PD (+ feedforward) control",
          TrackJointTrajectoryMetrics(),
          &ParseTrackJointTrajectory,
          {"", TrackJointTrajectoryKeys()}};
}

void TrackJointTrajectoryStep::Run(const std::string& step_name, RunContext& context) const {
  const TrackJointTrajectoryConfig& step = config_;
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(step.robot);
  RobotServo& servo = context.Servo(step.robot);
  servo.Configure(step.kp_Nm_per_rad, step.kd_Nms_per_rad, step.feedforward);

  // The step starts at rest on its first waypoint, as a real cell would after
  // a homing move.
  const control::QuinticWaypointTrajectory trajectory(step.waypoints_rad, step.segment_durations_s);
  const int n = robot.num_joints();
  world.SetJointState(robot, step.waypoints_rad.front(), Eigen::VectorXd::Zero(n));
  servo.reference() = trajectory.MakeReference();
  trajectory.Sample(0.0, &servo.reference());

  // Scoring uses the truth: the simulated flange vs the scenario's chain
  // mounted on the true base body (with a loaded description's own base
  // offset, which a calibrated export carries).
  models::KinematicChain nominal = context.scenario().Robot(step.robot).chain;
  nominal.mount_on(world.BasePose(robot));
  models::ChainData chain_data = nominal.MakeData();

  const int period =
      static_cast<int>(std::lround(1.0 / (step.control_rate_hz * world.timestep_s())));
  const double duration = trajectory.duration_s() + step.settle_s;
  const long total_steps = std::lround(duration / world.timestep_s());
  if (context.recorder() && step.render) context.recorder()->Begin(world, *step.render);

  double joint_sq_sum = 0.0;
  double joint_max = 0.0;
  double ee_sq_sum = 0.0;
  double ee_max = 0.0;
  long samples = 0;
  Eigen::VectorXd q(n), dq(n);
  Series& series = AddJointTrackingSeries(context, step_name, n);
  MarkWaypoints(step.segment_durations_s, &series);
  std::vector<double> row;
  const double t0 = world.time_s();
  for (long k = 0; k < total_steps; ++k) {
    const bool control_tick = k % period == 0;
    if (control_tick) {
      trajectory.Sample(world.time_s() - t0, &servo.reference());
      // Score the state the controller sees at this tick.
      world.ReadJointState(robot, &q, &dq);
      const Eigen::VectorXd& q_ref = servo.reference().q;
      joint_sq_sum += (q_ref - q).squaredNorm();
      joint_max = std::max(joint_max, (q_ref - q).cwiseAbs().maxCoeff());
      nominal.ForwardKinematics(q_ref, &chain_data);
      const double ee =
          (world.FlangePose(robot).translation() - chain_data.X_WT.translation()).norm();
      ee_sq_sum += ee * ee;
      ee_max = std::max(ee_max, ee);
      AppendJointTracking(series, world.time_s() - t0, q_ref, q, ee, {}, &row);
      ++samples;
      if (context.capturing()) {
        context.SetStatusText(TrackingStatusText((q_ref - q).cwiseAbs().maxCoeff(), ee));
      }
    }
    context.StepPhysics(control_tick);
    if ((k & 255) == 0)
      context.report_progress(static_cast<double>(k) / static_cast<double>(total_steps));
  }
  if (context.recorder()) context.recorder()->End();
  servo.HoldCurrent(world);

  context.SetMetric(step_name, "joint_rms_rad",
                    std::sqrt(joint_sq_sum / static_cast<double>(samples * n)));
  context.SetMetric(step_name, "joint_max_error_rad", joint_max);
  context.SetMetric(step_name, "ee_rms_error_mm",
                    1e3 * std::sqrt(ee_sq_sum / static_cast<double>(samples)));
  context.SetMetric(step_name, "ee_max_error_mm", 1e3 * ee_max);
  context.SetMetric(step_name, "duration_s", duration);
}

}  // namespace testbed::runner
