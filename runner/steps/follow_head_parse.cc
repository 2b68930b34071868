// Parsing of `type: follow_head` (follow_head_step.h): strict keys, ranges
// and cross-checks, each failure located in the scenario file.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/description/robot_catalog.h"
#include "models/kinematics/camera_platform.h"
#include "runner/steps/follow_head_step.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

sim::HeadTrajectory::Offset6 MmDeg(const Eigen::VectorXd& v) {
  sim::HeadTrajectory::Offset6 o;
  o << 1e-3 * v.head<3>(), kDeg * v.tail<3>();
  return o;
}

Eigen::VectorXd ToMmDeg(const sim::HeadTrajectory::Offset6& o) {
  Eigen::VectorXd v(6);
  v << 1e3 * o.head<3>(), o.tail<3>() / kDeg;
  return v;
}

// [min, max] with min <= max, both in `range`.
Eigen::Vector2d Interval(MapReader& m, const std::string& key, const Eigen::Vector2d& fallback,
                         const Range& range) {
  const Eigen::Vector2d v = m.Vector(key, fallback, range);
  if (v[1] < v[0]) m.Required(key).Fail("expected [min, max] with min <= max");
  return v;
}

// An optional [min, max] into *lo, *hi (their values are the default).
void ReadInterval(MapReader& m, const std::string& key, const Range& range, double* lo,
                  double* hi) {
  const Eigen::Vector2d v = Interval(m, key, {*lo, *hi}, range);
  *lo = v[0];
  *hi = v[1];
}

void ParsePath(const YamlValue& value, FollowHeadConfig* c) {
  MapReader p(value);
  const YamlValue offsets = p.Required("offsets_mm_deg");
  for (const YamlValue& w : offsets.AsSequence()) {
    c->path_offsets.push_back(MmDeg(w.AsVector(6, Range::Between(-90, 90))));
  }
  if (c->path_offsets.size() < 2) offsets.Fail("expected at least 2 offsets");
  const YamlValue durations = p.Required("durations_s");
  const Eigen::VectorXd d =
      durations.AsVector(static_cast<int>(c->path_offsets.size() - 1), Range::Between(0.05, 600));
  c->path_durations_s.assign(d.data(), d.data() + d.size());
  p.Finish();
}

// `motion.jerks.times_s`: any number of start times, `[]` for none (which
// YamlValue::AsVector, asking for a non-empty list, would refuse).
std::vector<double> JerkTimes(const YamlValue& value) {
  if (value.IsSequence() && value.node().size() == 0) return {};
  const Eigen::VectorXd v = value.AsVector(-1, Range::Between(0, 3600));
  return {v.data(), v.data() + v.size()};
}

// Writes the preset's value of an absent list key into the document, as
// MapReader does for a number, so that `testbed dump` shows what the motion
// uses (in particular the preset's jerk times a jerks: block keeps).
void ResolveVector(const MapReader& m, const std::string& key, const std::vector<double>& values) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const double x : values) list.push_back(ShortestDecimal(x));
  YAML::Node node = m.self().node();
  node[key] = list;
}

// `motion:` — a preset, then any of its parameters (sim/head_motion.h). Each
// key given replaces that one value of the preset; every key left out,
// inside a sub-block too, keeps the preset's.
sim::HeadMotionOptions ParseMotion(const YamlValue& value) {
  MapReader m(value);
  sim::HeadMotionOptions o;
  const std::string preset = m.String("preset", "rest");
  if (!sim::HeadMotionPreset(preset, &o)) {
    std::string names;
    for (const std::string& n : sim::HeadMotionPresetNames())
      names += (names.empty() ? "" : ", ") + n;
    m.Required("preset").Fail("unknown preset '" + preset + "' (known: " + names + ")");
  }
  o.duration_s = m.Number("duration_s", o.duration_s, Range::Between(1, 3600));
  o.drift_rate = MmDeg(m.Vector("drift_mm_deg_per_min", ToMmDeg(o.drift_rate) * 60.0,
                                Range::Between(-10, 10))) /
                 60.0;
  if (auto s = m.Optional("sway")) {
    MapReader sm(*s);
    o.sway_amplitude =
        MmDeg(sm.Vector("amplitude_mm_deg", ToMmDeg(o.sway_amplitude), Range::Between(0, 20)));
    ReadInterval(sm, "frequency_hz", Range::Between(0.01, 5), &o.sway_min_hz, &o.sway_max_hz);
    sm.Finish();
  }
  if (auto s = m.Optional("shifts")) {
    MapReader sm(*s);
    o.shift_rate_per_s =
        sm.Number("per_min", 60.0 * o.shift_rate_per_s, Range::Between(0, 60)) / 60.0;
    o.shift_m = 1e-3 * sm.Number("translation_mm", 1e3 * o.shift_m, Range::Between(0, 50));
    o.shift_rad = kDeg * sm.Number("rotation_deg", o.shift_rad / kDeg, Range::Between(0, 30));
    ReadInterval(sm, "duration_s", Range::Between(0.05, 10), &o.shift_min_s, &o.shift_max_s);
    sm.Finish();
  }
  if (auto s = m.Optional("turns")) {
    MapReader tm(*s);
    o.turn_every_s = tm.Number("every_s", o.turn_every_s, Range::Between(0, 600));
    o.turn_start_s = tm.Number("start_s", o.turn_start_s, Range::Between(0, 3600));
    o.turn_yaw_rad = kDeg * tm.Number("yaw_deg", o.turn_yaw_rad / kDeg, Range::Between(0, 90));
    o.turn_pitch_rad =
        kDeg * tm.Number("pitch_deg", o.turn_pitch_rad / kDeg, Range::Between(0, 90));
    o.turn_duration_s = tm.Number("duration_s", o.turn_duration_s, Range::Between(0.1, 60));
    o.turn_hold_s = tm.Number("hold_s", o.turn_hold_s, Range::Between(0, 600));
    tm.Finish();
  }
  if (auto s = m.Optional("jerks")) {
    MapReader jm(*s);
    // Like every other key, absent times keep the preset's (a jerks: block
    // that only changes the distance must not remove the jerk); `[]` is the
    // way to say "no jerks".
    if (auto t = jm.Optional("times_s")) {
      o.jerk_times_s = JerkTimes(*t);
    } else {
      ResolveVector(jm, "times_s", o.jerk_times_s);
    }
    if (std::optional<YamlValue> dir = jm.Optional("direction")) {
      o.jerk_direction = dir->AsVector(3, Range::Between(-1, 1));
      if (o.jerk_direction.norm() < 1e-6) dir->Fail("expected a non-zero direction");
    } else {
      const Eigen::Vector3d& d = o.jerk_direction;
      ResolveVector(jm, "direction", {d.x(), d.y(), d.z()});
    }
    o.jerk_distance_m =
        1e-3 * jm.Number("distance_mm", 1e3 * o.jerk_distance_m, Range::Between(0, 100));
    o.jerk_duration_s = jm.Number("duration_s", o.jerk_duration_s, Range::Between(0.05, 10));
    o.jerk_hold_s = jm.Number("hold_s", o.jerk_hold_s, Range::Between(0, 600));
    o.jerk_return_s = jm.Number("return_s", o.jerk_return_s, Range::Between(0.05, 60));
    jm.Finish();
  }
  std::string why;
  if (!o.IsValid(&why)) m.self().Fail("invalid head motion: " + why);
  m.Finish();
  return o;
}

// `sensors:` — noise, outliers, range, disconnection, and the schedule: the
// VL6180X timing polled in turn (default), or a legacy explicit
// update_rate_hz / latency_s.
void ParseSensors(std::optional<YamlValue> value, FollowHeadConfig* c) {
  // Defaults reproduce Table 4.1 (Table41SensorNoise).
  const std::array<double, 7> noise = Table41SensorNoise();
  for (size_t i = 0; i < 7; ++i) {
    c->sensors[i].noise_sigma_m = noise[i];
    c->sensors[i].outlier_probability = 0.002;
  }
  sim::Vl6180xTiming timing;
  // Front, side, side, extrusion, then the pairs' second sensors: each pair's
  // two sensors half a cycle apart, so each axis is refreshed twice a cycle.
  std::vector<int> order = {0, 2, 4, 6, 1, 3, 5};
  bool legacy = false;
  double rate = 50.0, latency = 0.008;
  if (value) {
    MapReader m(*value);
    if (auto n = m.Optional("noise_sigma_mm")) {
      const Eigen::VectorXd v = n->AsVector(7, Range::Between(0, 50));
      for (size_t i = 0; i < 7; ++i) c->sensors[i].noise_sigma_m = 1e-3 * v[static_cast<long>(i)];
    }
    const double p_out =
        m.Number("outlier_probability", c->sensors[0].outlier_probability, Range::Between(0, 1));
    const Eigen::Vector2d out_mm = Interval(m, "outlier_mm", {10, 50}, Range::Between(0, 200));
    legacy = m.Has("update_rate_hz") || m.Has("latency_s");
    if (legacy) {
      if (m.Has("timing") || m.Has("poll_order")) {
        m.self().Fail("give either update_rate_hz/latency_s or timing/poll_order, not both");
      }
      rate = m.Number("update_rate_hz", rate, Range::Between(1, 1000));
      latency = m.Number("latency_s", latency, Range::Between(0, 1));
      if (latency >= 1.0 / rate) {
        (m.Optional("latency_s") ? *m.Optional("latency_s") : m.self())
            .Fail("latency_s must be shorter than a sample period (1/update_rate_hz)");
      }
    } else {
      if (auto t = m.Optional("timing")) {
        MapReader tm(*t);
        timing.pre_calibration_s =
            1e-3 *
            tm.Number("pre_calibration_ms", 1e3 * timing.pre_calibration_s, Range::Between(0, 100));
        timing.convergence_s =
            1e-3 * tm.Number("convergence_ms", 1e3 * timing.convergence_s, Range::Between(0, 100));
        timing.readout_averaging_s =
            1e-3 * tm.Number("readout_averaging_ms", 1e3 * timing.readout_averaging_s,
                             Range::Between(0, 100));
        timing.bus_overhead_s = 1e-3 * tm.Number("bus_overhead_ms", 1e3 * timing.bus_overhead_s,
                                                 Range::Between(0, 100));
        if (!(timing.SlotTime() > 0.0)) tm.self().Fail("the phases must not all be zero");
        tm.Finish();
      }
      if (auto po = m.Optional("poll_order")) {
        const Eigen::VectorXd v = po->AsVector(7, Range::Between(0, 6));
        std::vector<int> o(7);
        for (int i = 0; i < 7; ++i) o[static_cast<size_t>(i)] = static_cast<int>(v[i]);
        std::vector<int> sorted = o;
        std::sort(sorted.begin(), sorted.end());
        for (int i = 0; i < 7; ++i) {
          if (sorted[static_cast<size_t>(i)] != i || v[i] != std::round(v[i])) {
            po->Fail("expected each sensor index 0-6 exactly once");
          }
        }
        order = o;
      }
    }
    const Eigen::Vector2d range_mm =
        m.Vector("range_mm", Eigen::Vector2d(0, 150), Range::Between(0, 1000));
    if (range_mm[1] <= range_mm[0])
      m.Required("range_mm").Fail("expected [min, max] with min < max");
    for (size_t i = 0; i < 7; ++i) {
      c->sensors[i].outlier_probability = p_out;
      c->sensors[i].outlier_min_m = 1e-3 * out_mm[0];
      c->sensors[i].outlier_max_m = 1e-3 * out_mm[1];
      c->sensors[i].min_range_m = 1e-3 * range_mm[0];
      c->sensors[i].max_range_m = 1e-3 * range_mm[1];
    }
    if (auto dis = m.Optional("disconnect")) {
      MapReader dm(*dis);
      c->disconnect_sensor = static_cast<int>(dm.Integer("sensor", 0, Range::Between(0, 6)));
      c->disconnect_time_s = dm.Number("time_s", 0.0, Range::Positive());
      dm.Finish();
    }
    m.Finish();
  }
  if (legacy) {
    // The multiplexer polls the sensors in turn (§3.1): staggered phases.
    for (size_t i = 0; i < 7; ++i) {
      c->sensors[i].update_rate_hz = rate;
      c->sensors[i].latency_s = latency;
      c->sensors[i].phase_s = static_cast<double>(i) / (7.0 * rate);
    }
  } else {
    std::vector<sim::Vl6180xOptions> o(c->sensors.begin(), c->sensors.end());
    sim::ApplyPollingSchedule(timing, order, &o);
    std::copy(o.begin(), o.end(), c->sensors.begin());
  }
}

// `safety:` — the supervisor's contact and approach checks and the stale
// limit's allowance (control/safety_supervisor.h).
void ParseSafety(std::optional<YamlValue> value, FollowHeadConfig* c) {
  control::SafetySupervisor::Options& s = c->controller.safety;
  int missed = 1;
  if (value) {
    MapReader m(*value);
    s.contact_force_limit_N =
        m.Number("contact_force_limit_N", s.contact_force_limit_N, Range::Between(0, 1000));
    if (auto legacy = m.Optional("collision_noise_N")) {
      // Files from before the momentum observer: the key still loads, but
      // the noise now enters as joint-torque noise (collision_detection).
      (void)legacy->AsNumber();
      const SourceLocation where = legacy->where();
      std::fprintf(stderr,
                   "warning: %s: safety.collision_noise_N has no effect any more: the "
                   "collision detection estimates the force from the joint torques "
                   "(collision_detection.torque_noise_Nm)\n",
                   where.ToString().c_str());
    }
    s.min_distance_m =
        1e-3 * m.Number("min_distance_mm", 1e3 * s.min_distance_m, Range::Between(0, 150));
    s.approach_horizon_s =
        m.Number("approach_horizon_s", s.approach_horizon_s, Range::Between(0, 2));
    s.approach_baseline_s =
        m.Number("approach_baseline_s", s.approach_baseline_s, Range::Between(0, 2));
    // The guard after a trip (control/safety_guard.h).
    control::SafetyGuard::Options& g = c->controller.guard;
    g.travel_limit_m =
        1e-3 * m.Number("retreat_distance_mm", 1e3 * g.travel_limit_m, Range::Between(1, 200));
    g.max_speed_m_s =
        1e-3 * m.Number("retreat_speed_mm_s", 1e3 * g.max_speed_m_s, Range::Between(1, 1000));
    g.keep_out_m = 1e-3 * m.Number("keep_out_mm", 1e3 * g.keep_out_m, Range::Between(1, 150));
    g.gain_per_s = m.Number("retreat_gain_per_s", g.gain_per_s, Range::Between(0.1, 200));
    g.max_accel_m_s2 = m.Number("retreat_accel_m_s2", g.max_accel_m_s2, Range::Between(0.1, 50));
    g.admittance_m_s_per_N =
        1e-3 * m.Number("yield_mm_s_per_N", 1e3 * g.admittance_m_s_per_N, Range::Between(0, 1000));
    g.force_deadband_N = m.Number("yield_deadband_N", g.force_deadband_N, Range::Between(0, 100));
    g.resume = m.Bool("resume", g.resume);
    g.resume_distance_m =
        1e-3 * m.Number("resume_distance_mm", 1e3 * g.resume_distance_m, Range::Between(1, 150));
    g.resume_after_s = m.Number("resume_after_s", g.resume_after_s, Range::Between(0, 600));
    g.resume_force_N = m.Number("resume_force_N", g.resume_force_N, Range::Between(0, 100));
    if (!(g.resume_distance_m > g.keep_out_m)) {
      (m.Optional("resume_distance_mm") ? *m.Optional("resume_distance_mm") : m.self())
          .Fail("resume_distance_mm must exceed keep_out_mm (the hysteresis)");
    }
    s.max_accel_m_s2 =
        m.Number("max_platform_accel_m_s2", s.max_accel_m_s2, Range::Between(0, 1000));
    g.lookahead_s = s.approach_horizon_s;  // one prediction horizon for the trip and the guard
    missed = static_cast<int>(m.Integer("missed_samples", missed, Range::Between(0, 100)));
    m.Finish();
  }
  // Stale: the slowest sensor's latency and period plus the allowance.
  double limit = 0.0;
  for (const sim::Vl6180xOptions& o : c->sensors) {
    limit = std::max(limit, control::StaleSampleLimit(1.0 / o.update_rate_hz, o.latency_s, missed));
  }
  s.max_sample_age_s = limit;
}

// `neck:` — the subject's neck that pulls the head towards its scripted
// pose (sim/neck_drive.h).
void ParseNeck(std::optional<YamlValue> value, sim::NeckOptions* n) {
  if (!value) return;
  MapReader m(*value);
  n->translational_stiffness_N_m =
      m.Number("stiffness_N_per_m", n->translational_stiffness_N_m, Range::Between(1, 1e5));
  n->translational_damping_N_s_m =
      m.Number("damping_Ns_per_m", n->translational_damping_N_s_m, Range::Between(0, 1e4));
  n->rotational_stiffness_N_m_rad = m.Number(
      "rotational_stiffness_Nm_per_rad", n->rotational_stiffness_N_m_rad, Range::Between(0.1, 1e3));
  n->rotational_damping_N_m_s_rad = m.Number(
      "rotational_damping_Nms_per_rad", n->rotational_damping_N_m_s_rad, Range::Between(0, 100));
  std::string why;
  if (!n->IsValid(&why)) m.self().Fail("invalid neck: " + why);
  m.Finish();
}

// `filter:` the median outlier filter and the Kalman filters' poles.
void ParseFilter(std::optional<YamlValue> value, control::HeadFollowController::Options* options) {
  if (!value) return;
  control::HeadFollowController::Options& o = *options;
  MapReader m(*value);
  o.median_enabled = m.Bool("median", o.median_enabled);
  o.median_k_sigma = m.Number("median_k_sigma", o.median_k_sigma, Range::Positive());
  o.median_window =
      static_cast<int>(m.Integer("median_window", o.median_window, Range::Between(1, 1001)));
  if (auto kp = m.Optional("kalman_position")) {
    const Eigen::VectorXd v = kp->AsVector(2, Range::Between(0, 200));
    o.kalman_position.kp_per_s = v[0];
    o.kalman_position.kv_per_s = v[1];
  }
  if (auto ko = m.Optional("kalman_orientation")) {
    const Eigen::VectorXd v = ko->AsVector(2, Range::Between(0, 200));
    o.kalman_orientation.kp_per_s = v[0];
    o.kalman_orientation.kv_per_s = v[1];
  }
  m.Finish();
}

// `control:` the rate, the poles, mid-ranging, bands and the pose model.
void ParseControl(std::optional<YamlValue> value, const models::RobotDescription& arm,
                  FollowHeadConfig* c) {
  if (!value) return;
  control::HeadFollowController::Options& o = c->controller;
  MapReader m(*value);
  c->control_rate_hz = m.Number("rate_hz", c->control_rate_hz, Range::Between(1, 1000));
  o.position_pole_rad_s =
      m.Number("position_pole_rad_s", o.position_pole_rad_s, Range::Between(0.01, 100));
  o.orientation_pole_rad_s =
      m.Number("orientation_pole_rad_s", o.orientation_pole_rad_s, Range::Between(0.01, 100));
  o.derivative_filter_N =
      m.Number("derivative_filter_N", o.derivative_filter_N, Range::Between(1, 1000));
  o.midrange_gain_per_s =
      m.Number("midrange_gain_per_s", o.midrange_gain_per_s, Range::Between(0, 100));
  o.midrange_reference_rad = m.Number("midrange_reference_rad", o.midrange_reference_rad,
                                      Range::Between(arm.q_min_rad[2], arm.q_max_rad[2]));
  o.safety.stop_ramp_s = m.Number("stop_ramp_s", o.safety.stop_ramp_s, Range::Between(0.004, 1));
  o.max_joint_accel_rad_s2 =
      m.Number("max_joint_accel_rad_s2", o.max_joint_accel_rad_s2, Range::Between(0.1, 1000));
  if (m.Has("position_band_mm")) {
    const Eigen::Vector2d b = 1e-3 * Interval(m, "position_band_mm", {0, 0}, Range::Between(0, 20));
    o.position_band = {b[0], b[1]};
  }
  if (m.Has("orientation_band_deg")) {
    const Eigen::Vector2d b =
        kDeg * Interval(m, "orientation_band_deg", {0, 0}, Range::Between(0, 20));
    o.orientation_band = {b[0], b[1]};
  }
  if (m.Has("rotation_center_mm")) {
    o.rotation_center_P =
        1e-3 * m.Required("rotation_center_mm").AsVector(3, Range::Between(-500, 500));
  }
  const std::string current =
      !o.fit_head_shape ? "flat" : (o.use_fitted_pose ? "head_shape" : "flat_checked");
  const std::string pose_model = m.String("pose_model", current);
  if (pose_model != "flat" && pose_model != "flat_checked" && pose_model != "head_shape") {
    m.Required("pose_model")
        .Fail("expected 'flat', 'flat_checked' or 'head_shape', got '" + pose_model + "'");
  }
  o.fit_head_shape = pose_model != "flat";
  o.use_fitted_pose = pose_model == "head_shape";
  o.head_fit.consistent_rms_m =
      1e-3 *
      m.Number("consistent_rms_mm", 1e3 * o.head_fit.consistent_rms_m, Range::Between(0.1, 50));
  o.max_inconsistent_s =
      m.Number("max_inconsistent_s", o.max_inconsistent_s, Range::Between(0.004, 10));
  m.Finish();
}

// The rates, the controller's settings and the disconnection against the
// step's timing; returns the step's end (s).
double CheckTiming(MapReader& r, const Scenario& scenario, FollowHeadConfig* config) {
  FollowHeadConfig& c = *config;
  control::HeadFollowController::Options& o = c.controller;
  const double physics_hz = 1.0 / scenario.world.timestep_s;
  const double ratio = physics_hz / c.control_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0 - 1e-9) {
    r.self().Fail("the physics rate (" + std::to_string(physics_hz) +
                  " Hz) must be an integer multiple of control.rate_hz");
  }
  o.h_s = 1.0 / c.control_rate_hz;
  o.init_samples = std::max(1, static_cast<int>(std::floor(0.9 * c.init_s * c.control_rate_hz)));
  std::string why;
  if (!o.IsValid(&why)) r.self().Fail("invalid controller settings: " + why);
  if (c.disconnect_sensor && c.disconnect_time_s <= c.init_s) {
    r.self().Fail(
        "sensors.disconnect.time_s must come after init_s (the reference is taken first)");
  }
  // A disconnection after the step's end would never happen, and the
  // sensor-loss metrics would silently be missing.
  double path_s = 0.0;
  for (const double d : c.path_durations_s) path_s += d;
  if (c.motion) path_s = c.motion->duration_s;
  const double end_s = c.init_s + path_s + c.hold_s;
  if (c.disconnect_sensor && c.disconnect_time_s >= end_s) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "sensors.disconnect.time_s (%g s) must come before the step's end at %g s "
                  "(init_s + the head's motion + hold_s)",
                  c.disconnect_time_s, end_s);
    r.self().Fail(text);
  }
  return end_s;
}

std::unique_ptr<Step> ParseFollowHead(MapReader& r, const Scenario& scenario) {
  FollowHeadConfig c;
  const YamlValue robot = r.Required("robot");
  c.robot = robot.AsString();
  if (c.robot != "yumi_right") robot.Fail("the camera platform is on 'yumi_right'");
  if (std::find(scenario.robots.begin(), scenario.robots.end(), c.robot) == scenario.robots.end()) {
    robot.Fail("robot '" + c.robot + "' is not listed under the scenario's 'robots'");
  }
  const models::RobotDescription& arm = scenario.Robot(c.robot);
  const YamlValue q = r.Required("start_q_rad");
  c.start_q_rad = q.AsVector(arm.num_joints());
  for (int i = 0; i < arm.num_joints(); ++i) {
    if (c.start_q_rad[i] < arm.q_min_rad[i] || c.start_q_rad[i] > arm.q_max_rad[i]) {
      q.Fail("joint " + std::to_string(i + 1) + " is outside the limits of Table 3.2");
    }
  }
  c.init_s = r.Number("init_s", c.init_s, Range::Between(0.1, 10));
  if (auto kp = r.Optional("servo_kp_Nm_per_rad")) {
    c.servo_kp_Nm_per_rad = kp->AsVector(arm.num_joints(), Range::AtLeast(0));
  }
  if (auto kd = r.Optional("servo_kd_Nms_per_rad")) {
    c.servo_kd_Nms_per_rad = kd->AsVector(arm.num_joints(), Range::AtLeast(0));
  }
  c.hold_s = r.Number("hold_s", c.hold_s, Range::Between(0, 60));

  if (r.Has("path") == r.Has("motion")) {
    r.self().Fail("expected exactly one of 'path' (waypoints) and 'motion' (a seeded head motion)");
  }
  if (auto path = r.Optional("path")) ParsePath(*path, &c);
  if (auto motion = r.Optional("motion")) c.motion = ParseMotion(*motion);

  ParseSensors(r.Optional("sensors"), &c);

  control::HeadFollowController::Options& o = c.controller;
  // Where the testbed is safer than the thesis it defaults to it: the
  // formulas' pose, every sample checked against the head's shape
  // (base/yumi_head_follow.yaml keeps the thesis's unchecked formulas).
  o.fit_head_shape = true;
  o.use_fitted_pose = false;
  ParseFilter(r.Optional("filter"), &o);
  ParseControl(r.Optional("control"), arm, &c);
  ParseSafety(r.Optional("safety"), &c);
  ParseNeck(r.Optional("neck"), &c.neck);
  if (auto cd = r.Optional("collision_detection")) {
    MapReader m(*cd);
    c.collision_detection.gain_per_s =
        m.Number("bandwidth_per_s", c.collision_detection.gain_per_s, Range::Between(1, 1000));
    c.torque_noise_Nm = m.Number("torque_noise_Nm", c.torque_noise_Nm, Range::Between(0, 10));
    m.Finish();
  }
  const double end_s = CheckTiming(r, scenario, &c);
  if (auto render = r.Optional("render")) c.render = ParseRenderSettings(*render, end_s);
  return std::make_unique<FollowHeadStep>(std::move(c));
}

}  // namespace

std::array<double, 7> Table41SensorNoise() {
  const control::Pose6 s = control::Table41Sigma();
  const models::CameraPlatformDesign& d = models::YumiCameraPlatform();
  const double q2 = 1e-6 / 12.0;  // 1 mm quantisation variance (m²)
  const double front = std::sqrt(2.0 * s[0] * s[0] - q2);
  const double side = std::sqrt(4.0 * s[1] * s[1] - q2);
  const double e6 = s[2] / std::sin(d.extrusion_elevation_rad);
  const double extrusion = std::sqrt(e6 * e6 - q2);
  return {front, front, side, side, side, side, extrusion};
}

StepTypeInfo FollowHeadStepType() {
  return {"follow_head",
          "the YuMi's camera platform follows a scripted or seeded head motion from seven "
          "simulated ToF sensors (seed 004)",
          FollowHeadMetrics(),
          &ParseFollowHead,
          {"", FollowHeadKeys()}};
}

}  // namespace testbed::runner
