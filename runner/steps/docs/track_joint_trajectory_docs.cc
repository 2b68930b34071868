// What `testbed describe track_joint_trajectory` prints; the parser is
// checked against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> TrackJointTrajectoryKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots", "the robot to drive"},
      {"waypoints_rad", "list of vector[n]", "rad", kRequired,
       "at least 2; each within the joint limits",
       "joint positions (n = the robot's joints) visited in order; the step starts at rest on the "
       "first"},
      {"segment_durations_s", "vector[waypoints - 1]", "s", kRequired, "in [0.01, 3600]",
       "duration of each quintic segment between consecutive waypoints (rest to rest)"},
      {"kp_Nm_per_rad", "vector[n]", "N·m/rad", "(the robot's servo gains)", ">= 0",
       "proportional gain per joint"},
      {"kd_Nms_per_rad", "vector[n]", "N·m·s/rad", "(the robot's servo gains)", ">= 0",
       "derivative gain per joint"},
      {"feedforward", "enum{none|gravity|inverse_dynamics}", "", "(gravity)", "",
       "the torque added to PD from the controller's nominal model: none, gravity compensation, "
       "or full inverse dynamics of the reference"},
      {"control_rate_hz", "number", "Hz", "1000", "in [1, 10000]",
       "servo update rate; the physics rate must be an integer multiple of it"},
      {"settle_s", "number", "s", "0", "in [0, 3600]",
       "extra time holding the last waypoint after the trajectory ends (scored too)"},
      {"render", "map", "", "", "", "record frames of the step", &RenderKeys()},
  };
}

std::vector<MetricDoc> TrackJointTrajectoryMetrics() {
  return {
      {"joint_rms_rad", "rad",
       "RMS over every control tick and joint of reference − measured joint position (encoders, "
       "the state the controller sees), settle time included"},
      {"joint_max_error_rad", "rad", "largest |reference − measured| over ticks and joints"},
      {"ee_rms_error_mm", "mm",
       "RMS over control ticks of the distance between the true simulated flange and the nominal "
       "chain's flange at the reference (placed on the true base): joint errors and model errors "
       "together"},
      {"ee_max_error_mm", "mm",
       "largest distance over control ticks between the true flange and the nominal chain's "
       "flange at the reference"},
      {"duration_s", "s", "simulated time of the step: the segments' durations plus settle_s"},
  };
}

}  // namespace testbed::runner
