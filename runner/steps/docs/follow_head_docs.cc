// What `testbed describe follow_head` prints; the parser is checked against
// it. Defaults of motion.* come from the chosen preset (sim/head_motion.h).
#include "runner/steps/step_docs.h"

#include "sim/head_motion.h"

namespace testbed::runner {
namespace {

// "enum{rest|turns|...}" from the presets themselves, so that a new preset
// cannot be left out of the documentation.
std::string MotionPresetEnum() {
  std::string names;
  for (const std::string& n : sim::HeadMotionPresetNames()) names += (names.empty() ? "" : "|") + n;
  return "enum{" + names + "}";
}

}  // namespace

std::vector<KeyDoc> FollowHeadKeys() {
  const std::string preset = "(the preset's)";
  return {
      {"robot", "string", "", kRequired, "yumi_right",
       "the arm carrying the camera platform (models/yumi_head.xml)"},
      {"start_q_rad", "vector[7]", "rad", kRequired, "within Table 3.2's limits",
       "the arm's joint angles at the start"},
      {"init_s", "number", "s", "1", "in [0.1, 10]",
       "head at rest while the controller takes its reference (the median of 90 % of it)"},
      {"servo_kp_Nm_per_rad", "vector[7]", "N·m/rad", "(the robot's servo gains)", ">= 0",
       "proportional gains of the arm's joint servo (the internal controller)"},
      {"servo_kd_Nms_per_rad", "vector[7]", "N·m·s/rad", "(the robot's servo gains)", ">= 0",
       "derivative gains of the arm's joint servo"},
      {"hold_s", "number", "s", "2", "in [0, 60]", "head at rest after its motion"},
      {"path", "map", "", "", "exactly one of path and motion",
       "the head moves along waypoints (quintic blends)"},
      {"path.offsets_mm_deg", "list of vector[6]", "mm, deg", kRequired, "in [-90, 90]; at least 2",
       "head offsets [x, y, z, rx, ry, rz] from its start pose"},
      {"path.durations_s", "vector[offsets - 1]", "s", kRequired, "in [0.05, 600]",
       "duration of each segment"},
      {"motion", "map", "", "", "exactly one of path and motion",
       "a seeded seated-subject motion: a preset plus any of its parameters; each key given "
       "replaces that one value of the preset, each key left out (in a sub-block too) keeps "
       "the preset's"},
      {"motion.preset", MotionPresetEnum(), "", "rest", "",
       "the motion the parameters start from (each preset's values: the motion presets below)"},
      {"motion.duration_s", "number", "s", preset, "in [1, 3600]", "length of the motion"},
      {"motion.drift_mm_deg_per_min", "vector[6]", "mm/min, deg/min", preset, "in [-10, 10]",
       "constant drift rate per axis (random sign)"},
      {"motion.sway", "map", "", "", "", "breathing sway"},
      {"motion.sway.amplitude_mm_deg", "vector[6]", "mm, deg", preset, "in [0, 20]",
       "amplitude per axis (random phase per axis)"},
      {"motion.sway.frequency_hz", "vector[2]", "Hz", preset, "in [0.01, 5]; min <= max",
       "[min, max] of the uniformly drawn sway frequency"},
      {"motion.shifts", "map", "", "", "", "posture shifts: Poisson events the head stays after"},
      {"motion.shifts.per_min", "number", "1/min", preset, "in [0, 60]", "shift rate"},
      {"motion.shifts.translation_mm", "number", "mm", preset, "in [0, 50]",
       "largest translation (each uniform in [½, 1] of it, random direction)"},
      {"motion.shifts.rotation_deg", "number", "deg", preset, "in [0, 30]", "largest rotation"},
      {"motion.shifts.duration_s", "vector[2]", "s", preset, "in [0.05, 10]; min <= max",
       "[min, max] of a shift's uniformly drawn duration"},
      {"motion.turns", "map", "", "", "", "voluntary turns and nods, alternating yaw and pitch"},
      {"motion.turns.every_s", "number", "s", preset, "in [0, 600]", "period (0: none)"},
      {"motion.turns.start_s", "number", "s", preset, "in [0, 3600]", "time of the first"},
      {"motion.turns.yaw_deg", "number", "deg", preset, "in [0, 90]",
       "largest yaw (each uniform in [½, 1] of it, random sign)"},
      {"motion.turns.pitch_deg", "number", "deg", preset, "in [0, 90]", "largest pitch"},
      {"motion.turns.duration_s", "number", "s", preset, "in [0.1, 60]", "time to turn out"},
      {"motion.turns.hold_s", "number", "s", preset, "in [0, 600]",
       "time held before turning back"},
      {"motion.jerks", "map", "", "", "", "sudden jerks"},
      {"motion.jerks.times_s", "vector", "s", preset, "in [0, 3600]; [] for none",
       "when each jerk starts"},
      {"motion.jerks.direction", "vector[3]", "", preset, "in [-1, 1], non-zero",
       "direction in the start frame (normalised)"},
      {"motion.jerks.distance_mm", "number", "mm", preset, "in [0, 100]", "jerk distance"},
      {"motion.jerks.duration_s", "number", "s", preset, "in [0.05, 10]", "time to move"},
      {"motion.jerks.hold_s", "number", "s", preset, "in [0, 600]", "time held"},
      {"motion.jerks.return_s", "number", "s", preset, "in [0.05, 60]", "time to return"},
      {"sensors", "map", "", "", "", "the seven VL6180X rangefinders"},
      {"sensors.noise_sigma_mm", "vector[7]", "mm", "(reproduces Table 4.1)", "in [0, 50]",
       "Gaussian range noise per sensor"},
      {"sensors.outlier_probability", "number", "", "0.002", "in [0, 1]",
       "probability that a reading is an outlier"},
      {"sensors.outlier_mm", "vector[2]", "mm", "[10, 50]", "in [0, 200]; min <= max",
       "[min, max] of an outlier's uniformly drawn error"},
      {"sensors.update_rate_hz", "number", "Hz", "50", "in [1, 1000]",
       "legacy schedule (instead of timing/poll_order): rate of every sensor"},
      {"sensors.latency_s", "number", "s", "0.008", "in [0, 1]; < 1/update_rate_hz",
       "legacy schedule: latency of every sensor"},
      {"sensors.timing", "map", "", "", "",
       "single-shot ranging phases of the sensors, polled in turn on one I²C bus"},
      {"sensors.timing.pre_calibration_ms", "number", "ms", "3.2", "in [0, 100]",
       "pre-calibration phase (ST DocID026171)"},
      {"sensors.timing.convergence_ms", "number", "ms", "1", "in [0, 100]", "convergence phase"},
      {"sensors.timing.readout_averaging_ms", "number", "ms", "4.4", "in [0, 100]",
       "readout averaging phase"},
      {"sensors.timing.bus_overhead_ms", "number", "ms", "2.3", "in [0, 100]",
       "I²C traffic per sensor and measurement"},
      {"sensors.poll_order", "vector[7]", "", "([0, 2, 4, 6, 1, 3, 5])", "each of 0–6 once",
       "the order the sensors are polled in (default: each pair's sensors half a cycle apart)"},
      {"sensors.range_mm", "vector[2]", "mm", "[0, 150]", "in [0, 1000]; min < max",
       "[min, max] range a sensor reports a target in"},
      {"sensors.disconnect", "map", "", "", "", "one sensor is disconnected during the step"},
      {"sensors.disconnect.sensor", "integer", "", "0", "in [0, 6]", "which sensor"},
      {"sensors.disconnect.time_s", "number", "s", "", "> 0; after init_s, before the end",
       "step time of the disconnection"},
      {"filter", "map", "", "", "", "the pose filter: moving median and per-axis observer"},
      {"filter.median", "bool", "", "true", "", "use the moving median with k·σ rejection"},
      {"filter.median_k_sigma", "number", "σ", "10", "> 0",
       "a coordinate farther than this many σ (Table 4.1) from the window's median is rejected"},
      {"filter.median_window", "integer", "samples", "25", "in [1, 1001]",
       "window of the moving median (0.1 s at 250 Hz)"},
      {"filter.kalman_position", "vector[2]", "1/s", "([16, 2])", "in [0, 200]",
       "[kp, kv] of the position observer (eq. 2.22)"},
      {"filter.kalman_orientation", "vector[2]", "1/s", "([1, 1])", "in [0, 200]",
       "[kp, kv] of the orientation observer"},
      {"control", "map", "", "", "", "the platform controller"},
      {"control.rate_hz", "number", "Hz", "250", "in [1, 1000]",
       "control rate; the physics rate must be an integer multiple of it"},
      {"control.position_pole_rad_s", "number", "rad/s", "2", "in [0.01, 100]",
       "double pole at −c of the position loop (k = c², 2c²)"},
      {"control.orientation_pole_rad_s", "number", "rad/s", "0.5", "in [0.01, 100]",
       "double pole of the orientation loop"},
      {"control.derivative_filter_N", "number", "", "10", "in [1, 1000]",
       "N of the derivative filter (eq. 2.14)"},
      {"control.midrange_gain_per_s", "number", "1/s", "0.5", "in [0, 100]",
       "P gain of the null-space mid-ranging of ABB joint 7"},
      {"control.midrange_reference_rad", "number", "rad", "0", "(within joint 7's limits)",
       "the angle mid-ranging drives ABB joint 7 to"},
      {"control.stop_ramp_s", "number", "s", "0.04", "in [0.004, 1]",
       "a stop brings the joint velocity reference to zero along a raised cosine within this"},
      {"control.position_band_mm", "vector[2]", "mm", "[0, 0]",
       "in [0, 20]; min <= max; [0, 0] off",
       "[enter, exit] of the position loop's tolerance band: it holds (comes to rest) while the "
       "estimated error stays below exit, tracks once it exceeds exit, until it is below enter"},
      {"control.orientation_band_deg", "vector[2]", "deg", "[0, 0]", "in [0, 20]; min <= max",
       "[enter, exit] of the orientation loop's tolerance band"},
      {"control.max_joint_accel_rad_s2", "number", "rad/s²", "10", "in [0.1, 1000]",
       "bound on the change of the joint velocity reference while tracking, and the braking "
       "before a joint limit (√(2·a·distance))"},
      {"control.rotation_center_mm", "vector[3]", "mm", "[0, 0, 0]", "in [-500, 500]",
       "the point the platform turns about, in the platform frame: the thesis's origin of the "
       "semicircle; [0, 0, -40] is the skull's centre at the design pose, about which the head "
       "turns (then no turn needs a translation the position loop learns late)"},
      {"control.pose_model", "string", "", "flat_checked", "flat, flat_checked or head_shape",
       "the head's pose from the seven ranges: the §2.7 flat-surface formulas (flat, the "
       "thesis); the formulas with every sample checked by a fit of the head's surface model "
       "(control/head_shape_fit.h: a sample no pose explains is rejected, one sensor's outlier "
       "replaced by its preceding range, and the supervisor trips when the rays leave their "
       "plates); or the fit's own pose (head_shape: exact far from the reference, but seven "
       "ranges leave x, z and pitch to three of them, which admit a second pose in nods)"},
      {"control.consistent_rms_mm", "number", "mm", "1.5", "in [0.1, 50]",
       "flat_checked, head_shape: the RMS range residual above which no pose explains a "
       "sample (99.9 % of a consistent fit's at 1 mm noise lie below 1.4 mm)"},
      {"control.max_inconsistent_s", "number", "s", "0.12", "in [0.004, 10]",
       "flat_checked, head_shape: samples inconsistent for longer than this trip the supervisor "
       "(inconsistent_estimate, a stop); above one sensor cycle (77 ms), so that one held "
       "outlier does not"},
      {"neck", "map", "", "", "",
       "the subject's neck: a spring–damper pulls the free 4.4 kg head towards its scripted "
       "pose, so it yields to contact (sim/neck_drive.h)"},
      {"neck.stiffness_N_per_m", "number", "N/m", "1000", "in [1, 100000]",
       "translational stiffness at the head's centre of mass"},
      {"neck.damping_Ns_per_m", "number", "N·s/m", "93", "in [0, 10000]", "translational damping"},
      {"neck.rotational_stiffness_Nm_per_rad", "number", "N·m/rad", "20", "in [0.1, 1000]",
       "rotational stiffness (on the rotation vector)"},
      {"neck.rotational_damping_Nms_per_rad", "number", "N·m·s/rad", "0.84", "in [0, 100]",
       "rotational damping"},
      {"collision_detection", "map", "", "", "",
       "the arm's collision detection: a generalised-momentum observer on the joint torques the "
       "drives report, mapped to a force at the platform (control/momentum_observer.h)"},
      {"collision_detection.bandwidth_per_s", "number", "1/s", "50", "in [1, 1000]",
       "observer gain K_O: a first-order lag of 1/K_O"},
      {"collision_detection.torque_noise_Nm", "number", "N·m", "0.1", "in [0, 10]",
       "σ of the joint-torque readings' noise per joint and tick"},
      {"safety", "map", "", "", "",
       "the safety supervisor's checks and the guard that keeps the platform out of the head's "
       "way after a trip"},
      {"safety.contact_force_limit_N", "number", "N", "5", "in [0, 1000]",
       "estimated external force on the platform above which the supervisor trips"},
      {"safety.collision_noise_N", "number", "N", "", "in [0, 50]",
       "legacy, no effect (a warning says so): the collision detection now estimates the force "
       "from the joint torques (collision_detection)"},
      {"safety.min_distance_mm", "number", "mm", "20", "in [0, 150]",
       "both sensors of a pair extrapolated below this trip an approach back-off"},
      {"safety.approach_horizon_s", "number", "s", "0.15", "in [0, 2]",
       "look-ahead of the approach check"},
      {"safety.approach_baseline_s", "number", "s", "0.1", "in [0, 2]",
       "shortest span the closing speed is measured over"},
      {"safety.retreat_distance_mm", "number", "mm", "45", "in [1, 200]",
       "farthest the guard backs away from where it tripped (yielding to a push is not bounded)"},
      {"safety.retreat_speed_mm_s", "number", "mm/s", "400", "in [1, 1000]",
       "largest speed of the guard"},
      {"safety.keep_out_mm", "number", "mm", "28", "in [1, 150]",
       "after a trip, the platform backs away from every sensor whose predicted range is below "
       "this"},
      {"safety.retreat_gain_per_s", "number", "1/s", "8", "in [0.1, 200]",
       "escape speed per metre inside the keep-out distance (on top of the head's own closing "
       "speed), per sensor; the ranges are predicted approach_horizon_s ahead"},
      {"safety.retreat_accel_m_s2", "number", "m/s²", "4", "in [0.1, 50]",
       "bound on the guard's acceleration"},
      {"safety.yield_mm_s_per_N", "number", "mm/s per N", "20", "in [0, 1000]",
       "after a trip, the platform moves along the estimated external force at this speed per "
       "newton above yield_deadband_N"},
      {"safety.yield_deadband_N", "number", "N", "3", "in [0, 100]",
       "estimated external force the guard ignores"},
      {"safety.resume", "bool", "", "true", "",
       "tracking resumes after a trip once the resume conditions held for resume_after_s"},
      {"safety.resume_distance_mm", "number", "mm", "32", "in [1, 150]; > keep_out_mm",
       "resume condition: every sensor sees the head at least this far (with all sensors "
       "valid, no force above resume_force_N, nothing to evade, the head within half of "
       "the plausible deviation from the reference)"},
      {"safety.resume_after_s", "number", "s", "1", "in [0, 600]",
       "how long the resume conditions must hold without a break"},
      {"safety.resume_force_N", "number", "N", "1", "in [0, 100]",
       "resume condition: no estimated external force above this (below yield_deadband_N, so "
       "that a light contact the guard tolerates is not tracked back into)"},
      {"safety.max_platform_accel_m_s2", "number", "m/s²", "8", "in [0, 1000]",
       "trip on a measured platform acceleration (over 20 ms) above this; 0 disables"},
      {"safety.missed_samples", "integer", "", "1", "in [0, 100]",
       "sample periods a sensor may miss beyond its latency before it is stale"},
      {"render", "map", "", "", "", "record frames of the step", &RenderKeys()},
  };
}

std::vector<MetricDoc> FollowHeadMetrics() {
  const std::string span =
      "over the control ticks from the head's first move until the end or the safety event";
  return {
      {"position_rms_mm", "mm",
       "RMS of the head's true position in the true platform frame vs the pose the controller's "
       "reference stands for, " +
           span},
      {"position_max_mm", "mm",
       "largest error of the head's true position vs the pose the reference stands for"},
      {"position_median_mm", "mm", "median such position error"},
      {"orientation_rms_deg", "deg", "RMS of the orientation error (rotation vector), " + span},
      {"orientation_max_deg", "deg", "largest orientation error"},
      {"orientation_median_deg", "deg", "median orientation error"},
      {"position_rms_vs_start_mm", "mm",
       "position RMS against the head's true start pose instead of the reference (the "
       "difference is the reference's own error)"},
      {"orientation_rms_vs_start_deg", "deg", "orientation RMS against the true start pose"},
      {"reference_error_mm", "mm",
       "distance of the reference the controller took from the true start pose"},
      {"reference_error_deg", "deg", "rotation of that reference from the true start pose"},
      {"steady_offset_mm", "mm", "norm of the mean position error over the last second at rest"},
      {"steady_offset_deg", "deg",
       "norm of the mean orientation error over the last second at rest"},
      {"lag_s", "s",
       "the shift τ in [0, 1] s that best aligns where the platform is with where it should be"},
      {"joint_limit_hits", "", "control ticks whose joint reference was clamped at a limit"},
      {"inconsistent_samples", "",
       "new ToF samples for which the head-shape fit found no pose (control.pose_model: "
       "flat_checked or head_shape; 0 with flat)"},
      {"held_outliers", "",
       "new ToF samples the head-shape fit explained once one sensor's new range, an outlier, "
       "was replaced by its preceding one"},
      {"min_joint_margin_deg", "deg", "smallest distance of a joint from its limits"},
      {"jab_mm", "mm",
       "largest fast position error (minus its centred 0.2 s moving average: above ~2.5 Hz)"},
      {"peak_accel_m_s2", "m/s²", "the platform's peak acceleration over 0.02 s differences"},
      {"position_reversals", "",
       "swings of the position error components (hysteresis 0.5 mm), summed over x, y, z"},
      {"orientation_reversals", "",
       "swings of the orientation error components (hysteresis 0.25°)"},
      {"orientation_overshoot_deg", "deg",
       "largest orientation error after the head's motion ended"},
      {"position_overshoot_mm", "mm", "largest position error after the head's motion ended"},
      {"rejected_fraction", "", "of the pose coordinates the median filter judged, the rejected"},
      {"midrange_error_deg", "deg", "|ABB joint 7 − control.midrange_reference_rad| at the end"},
      {"oscillation_mm", "mm", "RMS of the fast position error (as jab_mm)"},
      {"oscillation_deg", "deg", "RMS of the fast orientation error"},
      {"cycle_ticks", "", "control ticks recorded"},
      {"duration_s", "s", "the step's simulated time"},
      {"head_mean_speed_mm_s", "mm/s", "the head's own mean speed (truth)"},
      {"head_peak_speed_mm_s", "mm/s", "the head's peak speed"},
      {"head_mean_rate_deg_s", "deg/s", "the head's mean angular rate"},
      {"head_peak_rate_deg_s", "deg/s", "the head's peak angular rate"},
      {"sensor_rate_hz", "Hz", "each sensor's sample rate under the schedule"},
      {"stale_limit_ms", "ms",
       "age beyond which the supervisor treats a sample as stale (latency + missed periods)"},
      {"max_contact_force_N", "N",
       "largest normal force between the head and any part of the robot (mj_contactForce)", true},
      {"max_contact_force_after_trip_N", "N",
       "largest normal force between the head and the robot from the first trip on (the safe "
       "stop's own test)",
       true},
      {"contact_time_s", "s", "time that force is non-zero", true},
      {"longest_contact_s", "s", "longest uninterrupted contact", true},
      {"max_force_estimate_N", "N", "largest force the collision detection estimated"},
      {"max_neck_force_N", "N",
       "largest spring force of the neck (the head pushed off its scripted pose)"},
      {"contact_detect_latency_s", "s",
       "after a contact above contact_force_limit_N (truth): time until the collision "
       "detection's estimate exceeds the limit (the run's end if never)"},
      {"trips", "", "the supervisor's trips (tracking may resume after each)"},
      {"resumes", "", "times tracking resumed after a trip"},
      {"position_rms_static_mm", "mm",
       "position RMS of a platform that never moves, on the same head motion, vs the head's "
       "true start pose (" +
           span + ")"},
      {"orientation_rms_static_deg", "deg",
       "orientation RMS of a platform that never moves, on the same head motion"},
      {"position_rms_vs_static_ratio", "",
       "position_rms_vs_start_mm / position_rms_static_mm: < 1 is better than standing still "
       "(absent when the head does not translate: below 1 µm RMS)"},
      {"orientation_rms_vs_static_ratio", "",
       "orientation_rms_vs_start_deg / orientation_rms_static_deg (absent when the head does "
       "not turn: below 1 µrad RMS)"},
      {"min_head_distance_mm", "mm", "smallest true (noise-free) ToF range while the head moves",
       true},
      {"out_of_range_s", "s",
       "time a true ray missed the head or saw it beyond the sensor's range, before any trip"},
      {"trip_time_s", "s", "step time of the supervisor's first trip (the duration if none)"},
      {"stop_time_s", "s",
       "after the first trip or a disconnection: time until the platform is below 1 mm/s and "
       "0.5°/s for the last time before tracking resumes (or the end), back-off included"},
      {"detect_time_s", "s", "with a disconnection: time from it to the trip"},
      {"stop_distance_mm", "mm", "after the event: farthest the platform moved from where it was"},
      {"min_head_distance_after_stop_mm", "mm", "after the event: smallest true ToF range", true},
      {"reference_distance_mm", "mm", "smallest true ToF range at the start"},
      {"tripped", "", "1 if the safety supervisor tripped at least once"},
      {"fault_code", "",
       "the first trip's fault: 0 none, 1 sensor lost, 2 no target, 3 stale, 4 invalid / 5 "
       "implausible estimate, 6 singular J, 7 contact, 8 approach, 9 implausible motion, 10 "
       "inconsistent estimate (head_shape)"},
  };
}

}  // namespace testbed::runner
