#include "runner/steps/track_joint_trajectory_parse.h"

#include <algorithm>
#include <cmath>

#include "models/kinematics/robot_catalog.h"
#include "runner/steps/render_settings_parse.h"

namespace testbed::runner {
namespace {

std::string FormatRad(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

}  // namespace

std::vector<std::string> TrackJointTrajectoryMetrics() {
  return {"joint_rms_rad", "joint_max_error_rad", "ee_rms_error_mm", "ee_max_error_mm",
          "duration_s"};
}

StepConfig ParseTrackJointTrajectory(MapReader& r, const Scenario& scenario) {
  TrackJointTrajectoryStep step;
  const YamlValue robot = r.Required("robot");
  step.robot = robot.AsString();
  if (std::find(scenario.robots.begin(), scenario.robots.end(), step.robot) ==
      scenario.robots.end()) {
    robot.Fail("robot '" + step.robot + "' is not listed under the scenario's 'robots'");
  }
  const models::RobotDescription& description = models::RobotByName(step.robot);
  const int n = description.num_joints();

  const YamlValue waypoints = r.Required("waypoints_rad");
  for (const YamlValue& w : waypoints.AsSequence()) {
    Eigen::VectorXd q = w.AsVector(n);
    for (int i = 0; i < n; ++i) {
      if (q[i] < description.q_min_rad[i] || q[i] > description.q_max_rad[i]) {
        w.Fail("joint " + std::to_string(i + 1) + " = " + FormatRad(q[i]) +
               " rad is outside the " + step.robot + "'s limits [" +
               FormatRad(description.q_min_rad[i]) + ", " + FormatRad(description.q_max_rad[i]) +
               "]");
      }
    }
    step.waypoints_rad.push_back(q);
  }
  if (step.waypoints_rad.size() < 2) waypoints.Fail("expected at least 2 waypoints");

  const YamlValue durations = r.Required("segment_durations_s");
  const Eigen::VectorXd d = durations.AsVector(static_cast<int>(step.waypoints_rad.size() - 1),
                                               Range::Between(0.01, 3600));
  step.segment_durations_s.assign(d.data(), d.data() + d.size());

  if (auto kp = r.Optional("kp_Nm_per_rad")) step.kp_Nm_per_rad = kp->AsVector(n, Range::AtLeast(0));
  if (auto kd = r.Optional("kd_Nms_per_rad")) step.kd_Nms_per_rad = kd->AsVector(n, Range::AtLeast(0));

  if (auto ff = r.Optional("feedforward")) {
    const std::string text = ff->AsString();
    if (text == "none") step.feedforward = Feedforward::kNone;
    else if (text == "gravity") step.feedforward = Feedforward::kGravity;
    else if (text == "inverse_dynamics") step.feedforward = Feedforward::kInverseDynamics;
    else ff->Fail("expected one of: none, gravity, inverse_dynamics; got '" + text + "'");
  }
  step.control_rate_hz = r.Number("control_rate_hz", step.control_rate_hz, Range::Between(1, 10000));
  const double physics_hz = 1.0 / scenario.world.timestep_s;
  const double ratio = physics_hz / step.control_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0 - 1e-9) {
    const std::optional<YamlValue> rate = r.Optional("control_rate_hz");
    (rate ? *rate : r.self())
        .Fail("the physics rate (" + std::to_string(physics_hz) +
              " Hz) must be an integer multiple of control_rate_hz");
  }
  step.settle_s = r.Number("settle_s", step.settle_s, Range::Between(0, 3600));
  if (auto render = r.Optional("render")) step.render = ParseRenderSettings(*render);
  return step;
}

}  // namespace testbed::runner
