#pragma once
// `type: track_joint_trajectory`: one robot follows quintic segments through
// joint waypoints under PD control (plus optional feedforward) in MuJoCo;
// scored on joint and end-effector tracking error.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runner/scenario/scenario.h"
#include "runner/steps/step.h"
#include "runner/steps/render_settings_parse.h"

namespace testbed::runner {

struct TrackJointTrajectoryConfig {
  std::string robot;
  std::vector<Eigen::VectorXd> waypoints_rad;
  std::vector<double> segment_durations_s;
  Eigen::VectorXd kp_Nm_per_rad;   ///< empty: the robot's default gains
  Eigen::VectorXd kd_Nms_per_rad;  ///< empty: the robot's default gains
  Feedforward feedforward = Feedforward::kGravity;
  double control_rate_hz = 1000.0;
  double settle_s = 0.0;  ///< extra time holding the last waypoint
  std::optional<RenderSettings> render;
};

class TrackJointTrajectoryStep : public Step {
 public:
  explicit TrackJointTrajectoryStep(TrackJointTrajectoryConfig config)
      : config_(std::move(config)) {}
  const TrackJointTrajectoryConfig& config() const { return config_; }

  /// Drives the robot along its waypoints and records joint and end-effector
  /// tracking errors (RMS and max over every control tick); the end-effector
  /// error compares the true simulated flange with the nominal model's
  /// flange at the reference.
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override {
    if (config_.render) CheckRenderCamera(*config_.render, model);
  }

 private:
  TrackJointTrajectoryConfig config_;
};

StepTypeInfo TrackJointTrajectoryStepType();

}  // namespace testbed::runner
