#pragma once
// `type: execute_trajectory`: seed 001's feedforward controller on the
// simulated robot. The planned samples (dt = 0.01 s) are differentiated
// numerically for dq and ddq, interpolated to the 1 kHz control rate, and
// tracked by PD plus computed-torque feedforward from the controller's own
// nominal model (mj_inverse); the same motion is run again with PD only (and
// with gravity feedforward only) from the same start, for comparison.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "runner/scenario/scenario.h"
#include "runner/steps/step.h"
#include "runner/steps/render_settings_parse.h"

namespace testbed::runner {

struct ExecuteTrajectoryConfig {
  std::string trajectory_step;  ///< the plan_joint_path step whose motion to run
  /// Optional step that published a models::KinematicChain: the model whose
  /// flange positions along the reference define the intended path (default:
  /// the model the plan was made with).
  std::string model_step;
  Eigen::VectorXd kp_Nm_per_rad;   ///< empty: the robot's default gains
  Eigen::VectorXd kd_Nms_per_rad;  ///< empty: the robot's default gains
  double settle_s = 0.3;           ///< holding the last sample after the motion
  double control_rate_hz = 1000.0;
  std::optional<RenderSettings> render;  ///< captures the feedforward run
};

class ExecuteTrajectoryStep : public Step {
 public:
  explicit ExecuteTrajectoryStep(ExecuteTrajectoryConfig config) : config_(std::move(config)) {}
  const ExecuteTrajectoryConfig& config() const { return config_; }

  /// Runs PD-only, gravity-only and inverse-dynamics feedforward executions
  /// (each from rest at the trajectory's start) and records joint RMS errors,
  /// the end-effector error of the true flange against the intended path and
  /// goal, and the clearance of the true simulated arm (FCL on MuJoCo's body
  /// poses) from the obstacles.
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override {
    if (config_.render) CheckRenderCamera(*config_.render, model);
  }

 private:
  ExecuteTrajectoryConfig config_;
};

StepTypeInfo ExecuteTrajectoryStepType();

}  // namespace testbed::runner
