// What `testbed describe execute_trajectory` prints; the parser is checked
// against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> ExecuteTrajectoryKeys() {
  return {
      {"trajectory", "string", "", kRequired, "an earlier plan_joint_path step",
       "the planned motion to execute (its robot, samples and obstacles)"},
      {"model", "string", "", "", "an earlier step that published a kinematic chain",
       "the model whose flange positions along the reference define the intended path; absent: "
       "the model the plan was made with"},
      {"kp_Nm_per_rad", "vector[n]", "N·m/rad", "(the robot's servo gains)", ">= 0",
       "proportional gain per joint"},
      {"kd_Nms_per_rad", "vector[n]", "N·m·s/rad", "(the robot's servo gains)", ">= 0",
       "derivative gain per joint"},
      {"settle_s", "number", "s", "0.3", "in [0, 60]",
       "time holding the last sample after the motion (scored too)"},
      {"control_rate_hz", "number", "Hz", "1000", "in [1, 10000]",
       "servo update rate; the physics rate must be an integer multiple of it"},
      {"render", "map", "", "", "", "record frames of the computed-torque run", &RenderKeys()},
  };
}

std::vector<MetricDoc> ExecuteTrajectoryMetrics() {
  return {
      {"joint_rms_rad", "rad",
       "RMS over control ticks and joints of reference − measured joint position, PD + "
       "computed-torque feedforward (the controller's nominal model)"},
      {"joint_max_error_rad", "rad", "largest |reference − measured| of that run"},
      {"joint_rms_no_feedforward_rad", "rad", "joint RMS of the same motion under PD only"},
      {"joint_rms_gravity_only_rad", "rad", "joint RMS under PD + gravity feedforward only"},
      {"joint_rms_ratio", "",
       "joint_rms_no_feedforward_rad / joint_rms_rad: what feedforward gains"},
      {"ee_rms_error_mm", "mm",
       "RMS over ticks of the true simulated flange's distance from the intended path (the model's "
       "flange at the reference), computed-torque run"},
      {"ee_max_error_mm", "mm",
       "largest distance of the true flange from the intended path, computed-torque run"},
      {"ee_max_error_no_feedforward_mm", "mm",
       "largest distance of the true flange from the intended path, PD-only run"},
      {"goal_error_mm", "mm",
       "distance of the true flange at the end of the computed-torque run from the plan's goal "
       "target"},
      {"min_clearance_mm", "mm",
       "smallest true distance of the simulated arm (FCL on MuJoCo's body poses) from the "
       "obstacles, computed-torque run; 0 without obstacles",
       true},
      {"min_clearance_no_feedforward_mm", "mm",
       "smallest true distance of the simulated arm from the obstacles, PD-only run", true},
      {"max_torque_ratio", "", "largest |τ| / τ_max over ticks and joints, computed-torque run"},
      {"duration_s", "s", "the trajectory's duration plus settle_s"},
  };
}

}  // namespace testbed::runner
