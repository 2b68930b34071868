#include "runner/steps/follow_head_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/kinematics/camera_platform.h"
#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/score/tracking_scores.h"
#include "runner/steps/render_settings_parse.h"
#include "sim/mocap_body.h"

namespace testbed::runner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Head frame H (skull centre) in the platform frame P at the start: the
// semicircle sits 0.04 m above the skull's centre (models/yumi_head.xml).
const Eigen::Vector3d kHeadInPlatformAtStart(0.0, 0.0, -0.04);
// "At rest" for the stop time: the thesis's platform carries cameras, so a
// standstill means below 1 mm/s and 0.5 deg/s.
constexpr double kRestSpeed_m_s = 1e-3;
constexpr double kRestRate_rad_s = 0.5 * kDeg;

std::vector<std::string> Metrics() {
  return {"position_rms_mm",
          "position_max_mm",
          "orientation_rms_deg",
          "orientation_max_deg",
          "position_rms_vs_start_mm",
          "orientation_rms_vs_start_deg",
          "reference_error_mm",
          "reference_error_deg",
          "lag_s",
          "joint_limit_hits",
          "min_joint_margin_deg",
          "jab_mm",
          "peak_accel_m_s2",
          "position_reversals",
          "orientation_reversals",
          "orientation_overshoot_deg",
          "position_overshoot_mm",
          "rejected_fraction",
          "midrange_error_deg",
          "oscillation_mm",
          "oscillation_deg",
          "cycle_ticks",
          "duration_s",
          "stop_time_s",
          "detect_time_s",
          "stop_distance_mm",
          "min_head_distance_mm",
          "reference_distance_mm",
          "tripped"};
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Isometry3d Exp6(const sim::HeadPath::Offset6& d) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = d.head<3>();
  const double angle = d.tail<3>().norm();
  if (angle > 0.0) X.linear() = Eigen::AngleAxisd(angle, d.tail<3>() / angle).toRotationMatrix();
  return X;
}

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d->xmat[9 * body + 3 * r + c];
  }
  return X;
}

control::TofSample ToControl(const sim::TofReading& r) {
  control::TofSample s;
  s.range_m = r.range_m;
  s.stamp_s = r.stamp_s;
  switch (r.status) {
    case sim::TofStatus::kOk:
      s.status = control::TofSample::Status::kOk;
      break;
    case sim::TofStatus::kNoTarget:
      s.status = control::TofSample::Status::kNoTarget;
      break;
    case sim::TofStatus::kDisconnected:
      s.status = control::TofSample::Status::kDisconnected;
      break;
  }
  return s;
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

  {
    MapReader p(r.Required("path"));
    const YamlValue offsets = p.Required("offsets_mm_deg");
    for (const YamlValue& w : offsets.AsSequence()) {
      const Eigen::VectorXd v = w.AsVector(6, Range::Between(-90, 90));
      sim::HeadPath::Offset6 o;
      o << 1e-3 * v.head<3>(), kDeg * v.tail<3>();
      c.path_offsets.push_back(o);
    }
    if (c.path_offsets.size() < 2) offsets.Fail("expected at least 2 offsets");
    const YamlValue durations = p.Required("durations_s");
    const Eigen::VectorXd d =
        durations.AsVector(static_cast<int>(c.path_offsets.size() - 1), Range::Between(0.05, 600));
    c.path_durations_s.assign(d.data(), d.data() + d.size());
    p.Finish();
  }

  // Sensors: defaults reproduce Table 4.1 (Table41SensorNoise).
  const std::array<double, 7> noise = Table41SensorNoise();
  for (size_t i = 0; i < 7; ++i) {
    c.sensors[i].noise_sigma_m = noise[i];
    c.sensors[i].outlier_probability = 0.002;
  }
  if (auto s = r.Optional("sensors")) {
    MapReader m(*s);
    if (auto n = m.Optional("noise_sigma_mm")) {
      const Eigen::VectorXd v = n->AsVector(7, Range::Between(0, 50));
      for (size_t i = 0; i < 7; ++i) c.sensors[i].noise_sigma_m = 1e-3 * v[static_cast<long>(i)];
    }
    const double p_out =
        m.Number("outlier_probability", c.sensors[0].outlier_probability, Range::Between(0, 1));
    Eigen::Vector2d out_mm(10, 50);
    if (auto o = m.Optional("outlier_mm")) {
      out_mm = o->AsVector(2, Range::Between(0, 200));
      if (out_mm[1] < out_mm[0]) o->Fail("expected [min, max] with min <= max");
    }
    const double rate = m.Number("update_rate_hz", 50.0, Range::Between(1, 1000));
    const double latency = m.Number("latency_s", 0.008, Range::Between(0, 1));
    if (latency >= 1.0 / rate) {
      (m.Optional("latency_s") ? *m.Optional("latency_s") : m.self())
          .Fail("latency_s must be shorter than a sample period (1/update_rate_hz)");
    }
    Eigen::Vector2d range_mm(0, 150);
    if (auto rr = m.Optional("range_mm")) {
      range_mm = rr->AsVector(2, Range::Between(0, 1000));
      if (range_mm[1] <= range_mm[0]) rr->Fail("expected [min, max] with min < max");
    }
    for (size_t i = 0; i < 7; ++i) {
      c.sensors[i].outlier_probability = p_out;
      c.sensors[i].outlier_min_m = 1e-3 * out_mm[0];
      c.sensors[i].outlier_max_m = 1e-3 * out_mm[1];
      c.sensors[i].update_rate_hz = rate;
      c.sensors[i].latency_s = latency;
      c.sensors[i].min_range_m = 1e-3 * range_mm[0];
      c.sensors[i].max_range_m = 1e-3 * range_mm[1];
    }
    if (auto dis = m.Optional("disconnect")) {
      MapReader dm(*dis);
      c.disconnect_sensor = static_cast<int>(dm.Integer("sensor", 0, Range::Between(0, 6)));
      c.disconnect_time_s = dm.Number("time_s", 0.0, Range::Positive());
      dm.Finish();
    }
    m.Finish();
  }
  // The multiplexer polls the sensors in turn (§3.1): staggered phases.
  for (size_t i = 0; i < 7; ++i) {
    c.sensors[i].phase_s = static_cast<double>(i) / (7.0 * c.sensors[i].update_rate_hz);
  }

  control::HeadFollowController::Options& o = c.controller;
  if (auto f = r.Optional("filter")) {
    MapReader m(*f);
    o.median_enabled = m.Bool("median", o.median_enabled);
    o.median_k_sigma = m.Number("median_k_sigma", o.median_k_sigma, Range::Positive());
    o.median_window =
        static_cast<int>(m.Integer("median_window", o.median_window, Range::Between(1, 1001)));
    if (auto w = m.Optional("median_window_holds")) {
      const std::string text = w->AsString();
      if (text == "accepted")
        o.median_window_of_accepted = true;
      else if (text == "all")
        o.median_window_of_accepted = false;
      else
        w->Fail("expected 'accepted' or 'all', got '" + text + "'");
    }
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
  if (auto ctl = r.Optional("control")) {
    MapReader m(*ctl);
    c.control_rate_hz = m.Number("rate_hz", c.control_rate_hz, Range::Between(1, 1000));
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
    m.Finish();
  }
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
  if (auto render = r.Optional("render")) c.render = ParseRenderSettings(*render);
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
          "the YuMi's camera platform follows a scripted head from seven simulated ToF sensors "
          "(seed 004)",
          Metrics(), &ParseFollowHead};
}

void FollowHeadStep::Run(const std::string& step_name, RunContext& context) const {
  const FollowHeadConfig& cfg = config_;
  sim::World& world = context.world();
  mjModel* m = world.mutable_model();
  mjData* d = world.mutable_data();
  const sim::RobotBinding& robot = world.Robot(cfg.robot);
  RobotServo& servo = context.Servo(cfg.robot);
  servo.Configure(cfg.servo_kp_Nm_per_rad, cfg.servo_kd_Nms_per_rad, Feedforward::kGravity);
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();

  const sim::MocapBody head(m, "head");
  const int platform_body = mj_name2id(m, mjOBJ_BODY, "yumi_r_platform");
  if (platform_body < 0) throw std::runtime_error("the model has no body 'yumi_r_platform'");
  std::vector<std::string> names;
  for (const models::TofMount& s : design.sensors) names.push_back(s.site);
  std::vector<sim::Vl6180xOptions> sensor_options(cfg.sensors.begin(), cfg.sensors.end());
  const double t0 = world.time_s();
  if (cfg.disconnect_sensor) {
    sensor_options[static_cast<size_t>(*cfg.disconnect_sensor)].disconnect_time_s =
        t0 + cfg.disconnect_time_s;
  }
  for (auto& s : sensor_options) s.phase_s += t0;
  sim::Vl6180xArray sensors(m, names, sensor_options, context.Rng("steps." + step_name + ".tof")());

  // Start: the arm at rest at start_q, the head framed by the platform.
  const int n = robot.num_joints();
  world.SetJointState(robot, cfg.start_q_rad, Eigen::VectorXd::Zero(n));
  servo.HoldCurrent(world);
  const Eigen::Isometry3d X_WP0 = BodyPose(d, platform_body);
  Eigen::Isometry3d X_PH0 = Eigen::Isometry3d::Identity();
  X_PH0.translation() = kHeadInPlatformAtStart;
  const Eigen::Isometry3d X_WH0 = X_WP0 * X_PH0;

  // Scoring needs the head pose that the controller's reference stands for:
  // the noise-free measurement map m(δ) of a head displaced by δ from its
  // start, linearised by central differences (the sim knows the geometry).
  auto true_ranges = [&]() {
    std::array<double, 7> r{};
    for (int i = 0; i < 7; ++i) r[static_cast<size_t>(i)] = sensors.TrueRange(d, i);
    return r;
  };
  auto measure_at = [&](const sim::HeadPath::Offset6& delta) {
    head.SetPose(d, X_WH0 * Exp6(delta));
    world.Forward();
    return control::PoseFromRanges(design, true_ranges());
  };
  Eigen::Matrix<double, 6, 6> M;
  for (int j = 0; j < 6; ++j) {
    const double eps = j < 3 ? 1e-4 : 1e-3;
    sim::HeadPath::Offset6 delta = sim::HeadPath::Offset6::Zero();
    delta[j] = eps;
    M.col(j) = (measure_at(delta) - measure_at(-delta)) / (2 * eps);
  }
  const control::Pose6 m0 = measure_at(sim::HeadPath::Offset6::Zero());
  for (double r : true_ranges()) {
    if (r < 0.0) throw std::runtime_error("a ToF ray misses the head at the start pose");
  }
  if (std::abs(M.determinant()) < 1e-12) {
    throw std::runtime_error("the ToF layout does not observe all six head coordinates");
  }
  const std::array<double, 7> start_ranges = true_ranges();
  const double reference_distance = *std::min_element(start_ranges.begin(), start_ranges.end());

  const sim::HeadPath path(cfg.path_offsets, cfg.path_durations_s);
  control::HeadFollowController controller(context.scenario().Robot(cfg.robot), design,
                                           cfg.controller);
  const int period =
      static_cast<int>(std::lround(1.0 / (cfg.control_rate_hz * world.timestep_s())));
  const double path_start = cfg.init_s;
  const double duration = cfg.init_s + path.duration_s() + cfg.hold_s;
  const long total_steps = std::lround(duration / world.timestep_s());
  if (context.recorder() && cfg.render) context.recorder()->Begin(world, *cfg.render);

  // Traces at control ticks from the path's start on.
  std::vector<double> t_trace;
  std::vector<Eigen::Vector3d> e_pos, e_rot, p_target, p_actual;
  std::vector<Eigen::Vector3d> e_pos0, e_rot0;
  std::vector<Eigen::Vector3d> v_lin;
  Eigen::Isometry3d X_PH_ref = X_PH0;
  bool have_reference = false;
  double min_margin = std::numeric_limits<double>::infinity();
  // Safety scoring (physics rate, after the disconnection).
  const double t_loss = cfg.disconnect_sensor ? cfg.disconnect_time_s : duration + 1.0;
  double last_moving_time = t_loss;
  double min_distance_after_loss = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p_at_loss = Eigen::Vector3d::Zero();
  bool loss_seen = false;
  double stop_distance = 0.0;

  Eigen::VectorXd q(n), dq(n);
  std::array<control::TofSample, 7> tof;
  bool started = false;
  for (long k = 0; k < total_steps; ++k) {
    const double t = world.time_s() - t0;
    const Eigen::Isometry3d X_WH = X_WH0 * path.PoseAt(t - path_start);
    head.SetPose(d, X_WH);
    const bool control_tick = k % period == 0;
    if (control_tick) {
      world.ReadJointState(robot, &q, &dq);
      bool all_reported = true;
      for (int i = 0; i < 7; ++i) {
        tof[static_cast<size_t>(i)] = ToControl(sensors.reading(i));
        all_reported = all_reported && sensors.reading(i).stamp_s >= 0.0;
      }
      if (!started && all_reported) {
        controller.Start(q);
        started = true;
      }
      controller.Step(tof, t, q, dq);
      if (started) {
        servo.reference().q = controller.q_ref();
        servo.reference().dq = controller.dq_ref();
        servo.reference().ddq.setZero();
      }
      if (!have_reference && controller.mode() == control::HeadFollowController::Mode::kTracking) {
        const control::Pose6 delta = M.partialPivLu().solve(controller.reference_pose() - m0);
        X_PH_ref = X_PH0 * Exp6(delta);
        have_reference = true;
      }
      for (int i = 0; i < n; ++i) {
        min_margin = std::min({min_margin, q[i] - robot.description->q_min_rad[i],
                               robot.description->q_max_rad[i] - q[i]});
      }
      if (t >= path_start - 1e-9) {
        const Eigen::Isometry3d X_WP = BodyPose(d, platform_body);
        const Eigen::Isometry3d X_PH = X_WP.inverse() * X_WH;
        t_trace.push_back(t);
        e_pos.push_back(X_PH.translation() - X_PH_ref.translation());
        e_rot.push_back(RotationVector(X_PH.linear() * X_PH_ref.linear().transpose()));
        e_pos0.push_back(X_PH.translation() - X_PH0.translation());
        e_rot0.push_back(RotationVector(X_PH.linear() * X_PH0.linear().transpose()));
        p_target.push_back((X_WH * X_PH_ref.inverse()).translation());
        p_actual.push_back(X_WP.translation());
        mjtNum vel[6];
        mj_objectVelocity(m, d, mjOBJ_BODY, platform_body, vel, 0);
        v_lin.push_back(Eigen::Vector3d(vel[3], vel[4], vel[5]));
      }
    }
    if (t >= t_loss - 1e-9) {
      const Eigen::Isometry3d X_WP = BodyPose(d, platform_body);
      if (!loss_seen) {
        p_at_loss = X_WP.translation();
        loss_seen = true;
      }
      stop_distance = std::max(stop_distance, (X_WP.translation() - p_at_loss).norm());
      mjtNum vel[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, platform_body, vel, 0);
      const double w = std::sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
      const double v = std::sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]);
      if (v > kRestSpeed_m_s || w > kRestRate_rad_s) last_moving_time = t;
      for (double r : true_ranges()) {
        if (r >= 0.0) min_distance_after_loss = std::min(min_distance_after_loss, r);
      }
    }
    context.StepPhysics(control_tick);
    // sensordata now holds the rangefinders at time t (computed before the
    // integration inside mj_step).
    sensors.Update(d, t0 + t);
    if ((k & 255) == 0)
      context.report_progress(static_cast<double>(k) / static_cast<double>(total_steps));
  }
  if (context.recorder()) context.recorder()->End();
  servo.HoldCurrent(world);
  if (!have_reference) {
    throw std::runtime_error("the controller never took a reference (mode " +
                             std::string(control::ModeName(controller.mode())) + ", fault " +
                             control::FaultName(controller.supervisor().fault()) + ")");
  }

  // --- scores
  const size_t N = t_trace.size();
  const double h = 1.0 / cfg.control_rate_hz;
  // Following is scored until the disconnection (after it the arm stops).
  size_t n_follow = N;
  for (size_t i = 0; i < N; ++i) {
    if (t_trace[i] >= t_loss) {
      n_follow = i;
      break;
    }
  }
  double sp = 0, sr = 0, sp0 = 0, sr0 = 0, maxp = 0, maxr = 0;
  for (size_t i = 0; i < n_follow; ++i) {
    sp += e_pos[i].squaredNorm();
    sr += e_rot[i].squaredNorm();
    sp0 += e_pos0[i].squaredNorm();
    sr0 += e_rot0[i].squaredNorm();
    maxp = std::max(maxp, e_pos[i].norm());
    maxr = std::max(maxr, e_rot[i].norm());
  }
  const double nf = static_cast<double>(std::max<size_t>(n_follow, 1));
  context.SetMetric(step_name, "position_rms_mm", 1e3 * std::sqrt(sp / nf));
  context.SetMetric(step_name, "position_max_mm", 1e3 * maxp);
  context.SetMetric(step_name, "orientation_rms_deg", std::sqrt(sr / nf) / kDeg);
  context.SetMetric(step_name, "orientation_max_deg", maxr / kDeg);
  context.SetMetric(step_name, "position_rms_vs_start_mm", 1e3 * std::sqrt(sp0 / nf));
  context.SetMetric(step_name, "orientation_rms_vs_start_deg", std::sqrt(sr0 / nf) / kDeg);
  context.SetMetric(step_name, "reference_error_mm",
                    1e3 * (X_PH_ref.translation() - X_PH0.translation()).norm());
  context.SetMetric(step_name, "reference_error_deg",
                    RotationVector(X_PH_ref.linear() * X_PH0.linear().transpose()).norm() / kDeg);

  // Traces of the following phase only.
  auto following = [n_follow](const std::vector<Eigen::Vector3d>& trace) {
    return std::vector<Eigen::Vector3d>(trace.begin(),
                                        trace.begin() + static_cast<std::ptrdiff_t>(n_follow));
  };
  const std::vector<Eigen::Vector3d> e_pos_f = following(e_pos), e_rot_f = following(e_rot);
  // Lag: the shift τ ∈ [0, 1] s that best aligns where the platform is with
  // where it should be.
  context.SetMetric(step_name, "lag_s",
                    score::EstimateLag(following(p_target), following(p_actual), h, 1.0));
  context.SetMetric(step_name, "joint_limit_hits",
                    static_cast<double>(controller.joint_limit_hits()));
  context.SetMetric(step_name, "min_joint_margin_deg", min_margin / kDeg);

  // Jabs and oscillation: the fast part of the errors (minus their centred
  // 0.2 s moving average, i.e. above ~2.5 Hz); the platform's peak
  // acceleration over 0.02 s differences.
  const score::FastErrorStats fast = score::FastErrors(e_pos_f, e_rot_f, h, 0.1);
  context.SetMetric(step_name, "jab_mm", 1e3 * fast.max_position);
  context.SetMetric(step_name, "oscillation_mm", 1e3 * fast.rms_position);
  context.SetMetric(step_name, "oscillation_deg", fast.rms_orientation / kDeg);
  context.SetMetric(step_name, "peak_accel_m_s2",
                    score::PeakAcceleration(following(v_lin), h, 0.02));

  // Oscillation: swings of each error component (hysteresis 0.5 mm / 0.25°)
  // and the overshoot after the path has ended (the head at rest).
  int pos_rev = 0, rot_rev = 0;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> xp, xr;
    for (size_t i = 0; i < n_follow; ++i) {
      xp.push_back(e_pos[i][a]);
      xr.push_back(e_rot[i][a]);
    }
    pos_rev += score::Reversals(xp, 0.5e-3);
    rot_rev += score::Reversals(xr, 0.25 * kDeg);
  }
  context.SetMetric(step_name, "position_reversals", pos_rev);
  context.SetMetric(step_name, "orientation_reversals", rot_rev);
  double pos_over = 0, rot_over = 0;
  for (size_t i = 0; i < n_follow; ++i) {
    if (t_trace[i] < path_start + path.duration_s()) continue;
    pos_over = std::max(pos_over, e_pos[i].norm());
    rot_over = std::max(rot_over, e_rot[i].norm());
  }
  context.SetMetric(step_name, "position_overshoot_mm", 1e3 * pos_over);
  context.SetMetric(step_name, "orientation_overshoot_deg", rot_over / kDeg);
  const double ticks = std::max(1.0, static_cast<double>(n_follow) * 6.0);
  context.SetMetric(step_name, "rejected_fraction",
                    static_cast<double>(controller.rejected_samples()) / ticks);
  world.ReadJointState(robot, &q, &dq);
  context.SetMetric(
      step_name, "midrange_error_deg",
      std::abs(q[cfg.controller.midrange_joint] - cfg.controller.midrange_reference_rad) / kDeg);
  context.SetMetric(step_name, "cycle_ticks", static_cast<double>(N));
  context.SetMetric(step_name, "duration_s", duration);
  context.SetMetric(step_name, "tripped", controller.supervisor().tripped() ? 1.0 : 0.0);
  if (cfg.disconnect_sensor) {
    context.SetMetric(step_name, "stop_time_s", last_moving_time - t_loss);
    context.SetMetric(step_name, "detect_time_s",
                      controller.supervisor().tripped()
                          ? controller.supervisor().trip_time_s() - t_loss
                          : duration - t_loss);
    context.SetMetric(step_name, "stop_distance_mm", 1e3 * stop_distance);
    context.SetMetric(step_name, "min_head_distance_mm", 1e3 * min_distance_after_loss);
    context.SetMetric(step_name, "reference_distance_mm", 1e3 * reference_distance);
  }
}

}  // namespace testbed::runner
