#include "runner/steps/follow_head_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <optional>
#include <random>

#include "models/description/robot_catalog.h"
#include "models/kinematics/camera_platform.h"
#include "control/momentum_observer.h"
#include "control/nominal_dynamics.h"
#include "control/tof_readings.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/steps/follow_head_scores.h"
#include "runner/steps/step_failure.h"
#include "sim/contact_force.h"
#include "sim/neck_drive.h"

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

// The series: tracking errors and the filter's stages per control tick.
std::vector<std::string> FollowColumns() {
  std::vector<std::string> c = {"time_s"};
  for (const char* stage : {"error", "measured", "estimated"}) {
    for (const char* axis : {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"})
      c.push_back(std::string(stage) + "_" + axis);
  }
  for (const char* extra :
       {"error_mm", "error_deg", "min_true_range_mm", "contact_force_N", "mode"})
    c.push_back(extra);
  return c;
}

Series& AddFollowSeries(RunContext& context, const std::string& step) {
  Series& s = context.AddSeries(step, "follow", FollowColumns());
  s.Plot({"Head position error vs reference, platform frame (mm)",
          "time_s",
          {"error_mm", "error_x_mm", "error_y_mm", "error_z_mm"}});
  s.Plot({"Head orientation error vs reference (deg)",
          "time_s",
          {"error_deg", "error_rx_deg", "error_ry_deg", "error_rz_deg"}});
  s.Plot({"Filter: measured and estimated head position - reference (mm)",
          "time_s",
          {"measured_x_mm", "measured_y_mm", "measured_z_mm", "estimated_x_mm", "estimated_y_mm",
           "estimated_z_mm"}});
  s.Plot({"Filter: measured and estimated head angles - reference (deg)",
          "time_s",
          {"measured_rx_deg", "measured_ry_deg", "measured_rz_deg", "estimated_rx_deg",
           "estimated_ry_deg", "estimated_rz_deg"}});
  s.Plot({"Closest true ToF range (mm)", "time_s", {"min_true_range_mm"}});
  s.Plot({"Head-robot contact force (N)", "time_s", {"contact_force_N"}});
  return s;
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

// The noise-free measurement map m(δ) of a head displaced by δ from its
// start pose, linearised by central differences (the sim knows the
// geometry): scoring needs the head pose the controller's reference stands
// for.
struct MeasurementMap {
  Eigen::Matrix<double, 6, 6> M;
  control::Pose6 m0;
  std::array<double, 7> start_ranges{};
};

std::array<double, 7> TrueRanges(const sim::Vl6180xArray& sensors, const mjData* d) {
  std::array<double, 7> r{};
  for (int i = 0; i < 7; ++i) r[static_cast<size_t>(i)] = sensors.TrueRange(d, i);
  return r;
}

MeasurementMap LineariseMeasurement(sim::World& world, const sim::NeckDrive& head,
                                    const sim::Vl6180xArray& sensors,
                                    const Eigen::Isometry3d& X_WH0) {
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();
  mjData* d = world.mutable_data();
  auto measure_at = [&](const sim::HeadPath::Offset6& delta) {
    head.Teleport(world.model(), d, X_WH0 * Exp6(delta));
    world.Forward();
    return control::PoseFromRanges(design, TrueRanges(sensors, d));
  };
  MeasurementMap map;
  for (int j = 0; j < 6; ++j) {
    const double eps = j < 3 ? 1e-4 : 1e-3;
    sim::HeadPath::Offset6 delta = sim::HeadPath::Offset6::Zero();
    delta[j] = eps;
    map.M.col(j) = (measure_at(delta) - measure_at(-delta)) / (2 * eps);
  }
  map.m0 = measure_at(sim::HeadPath::Offset6::Zero());
  map.start_ranges = TrueRanges(sensors, d);
  for (double r : map.start_ranges) {
    if (r < 0.0) throw std::runtime_error("a ToF ray misses the head at the start pose");
  }
  if (std::abs(map.M.determinant()) < 1e-12) {
    throw std::runtime_error("the ToF layout does not observe all six head coordinates");
  }
  return map;
}

std::unique_ptr<sim::HeadTrajectory> MakeTrajectory(const FollowHeadConfig& cfg,
                                                    RunContext& context,
                                                    const std::string& step_name) {
  if (cfg.motion) {
    return std::make_unique<sim::HeadMotion>(*cfg.motion,
                                             context.Rng("steps." + step_name + ".head_motion")());
  }
  return std::make_unique<sim::HeadPath>(cfg.path_offsets, cfg.path_durations_s);
}

double Speed(const mjModel* m, const mjData* d, int body, bool angular) {
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body, vel, 0);
  const int o = angular ? 0 : 3;
  return std::sqrt(vel[o] * vel[o] + vel[o + 1] * vel[o + 1] + vel[o + 2] * vel[o + 2]);
}

// The scripted head pose at path time tp in the world, with its world-frame
// twist and acceleration (central differences over `dt`; the trajectories
// are quintic blends and sinusoids, smooth at that scale): what the neck
// drive pulls the head towards.
struct HeadTarget {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  sim::NeckDrive::Vector6d twist = sim::NeckDrive::Vector6d::Zero();
  sim::NeckDrive::Vector6d accel = sim::NeckDrive::Vector6d::Zero();
};

HeadTarget TargetAt(const sim::HeadTrajectory& path, const Eigen::Isometry3d& X_WH0, double tp,
                    double dt) {
  const Eigen::Isometry3d before = path.PoseAt(tp - dt), now = path.PoseAt(tp),
                          after = path.PoseAt(tp + dt);
  const Eigen::Matrix3d& R0 = X_WH0.linear();
  auto omega = [dt](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::Vector3d(RotationVector(b.linear() * a.linear().transpose()) / dt);
  };
  HeadTarget target;
  target.X_WH = X_WH0 * now;
  target.twist.head<3>() = R0 * (after.translation() - before.translation()) / (2 * dt);
  target.twist.tail<3>() = R0 * 0.5 * (omega(before, now) + omega(now, after));
  target.accel.head<3>() =
      R0 * (after.translation() - 2 * now.translation() + before.translation()) / (dt * dt);
  target.accel.tail<3>() = R0 * (omega(now, after) - omega(before, now)) / dt;
  return target;
}

}  // namespace

namespace {

// The seven sensors' options on the run's clock: their phases from the
// step's start, and the scripted disconnection.
std::vector<sim::Vl6180xOptions> SensorOptions(const FollowHeadConfig& cfg, double t0) {
  std::vector<sim::Vl6180xOptions> options(cfg.sensors.begin(), cfg.sensors.end());
  if (cfg.disconnect_sensor) {
    options[static_cast<size_t>(*cfg.disconnect_sensor)].disconnect_time_s =
        t0 + cfg.disconnect_time_s;
  }
  for (auto& s : options) s.phase_s += t0;
  return options;
}

// The arm's chain with the platform frame as its tool.
models::KinematicChain PlatformChain(const models::RobotDescription& arm,
                                     const models::CameraPlatformDesign& design) {
  models::KinematicChain chain = arm.chain;
  chain.set_tool(arm.chain.X_NT() * design.X_FP);
  return chain;
}

std::vector<std::string> SensorSites(const models::CameraPlatformDesign& design) {
  std::vector<std::string> names;
  for (const models::TofMount& s : design.sensors) names.push_back(s.site);
  return names;
}

// One follow_head run: the rig (head, sensors, the arm's collision
// detection, the controller) set up on the world, the 1 kHz loop with the
// controller at its rate, and the traces the scoring reads.
class HeadFollowRun {
 public:
  HeadFollowRun(const FollowHeadConfig& cfg, const std::string& step_name, RunContext& context);
  void Simulate();
  void Score();

 private:
  // The controller's tick: ToF samples, the drives' torques through the
  // collision detection, the controller, the servo's reference.
  void ControlTick(double t);
  // What the scoring traces at a control tick once the path has begun.
  void TraceTick(double t, double tp, const HeadTarget& target, const Eigen::Isometry3d& X_WH);
  // The truth after every physics step: ranges, contact, the stop.
  void TraceRanges(double tp);
  void TraceContact(double t);

  const FollowHeadConfig& cfg_;
  const std::string& step_;
  RunContext& context_;
  sim::World& world_;
  mjModel* m_;
  mjData* d_;
  const sim::RobotBinding& robot_;
  RobotServo& servo_;
  const models::CameraPlatformDesign& design_;
  sim::NeckDrive head_;
  const int platform_body_;
  // Head–robot contact: the head against any part of the YuMi.
  const sim::ContactForceMonitor contact_;
  const double t0_;
  sim::Vl6180xArray sensors_;
  std::mt19937_64& collision_rng_;
  std::normal_distribution<double> collision_noise_{0.0, 1.0};
  // The arm's collision detection: a momentum observer on the joint torques
  // the drives report (the applied torque plus current-sensing noise), on
  // the controller's own nominal model; the force it implies at the platform
  // (where the head touches) is what the controller sees.
  control::NominalDynamics observer_model_;
  control::MomentumObserver observer_;
  control::FrameJacobianFilter jacobian_filter_;
  models::KinematicChain platform_chain_;
  models::ChainData platform_data_;
  const int n_;
  Eigen::VectorXd tau_motor_;
  // Set up in the constructor's body, in order.
  Eigen::Isometry3d X_WP0_, X_PH0_, X_WH0_;
  MeasurementMap map_;
  std::unique_ptr<sim::HeadTrajectory> path_;
  std::optional<control::HeadFollowController> controller_;
  int period_ = 1;
  double h_ = 0.0, dt_ = 0.0, path_start_ = 0.0, duration_ = 0.0, t_loss_ = 0.0;
  long total_steps_ = 0;
  Series* series_ = nullptr;
  // The loop's state.
  FollowTraces tr_;
  Eigen::Isometry3d X_PH_ref_;
  bool have_reference_ = false;
  Eigen::Vector3d p_at_event_ = Eigen::Vector3d::Zero();
  double contact_force_ = 0.0;  // after the last physics step (N)
  Eigen::VectorXd q_, dq_;
  std::array<control::TofSample, 7> tof_;
  std::vector<control::TofReadingRow> tof_readings_;
  bool started_ = false;
  double contact_run_s_ = 0.0;  // the current contact episode's length
  std::vector<double> row_;
  // What the events series marks: changes since the last control tick.
  void MarkEvents(double t);
  int marked_trips_ = 0, marked_resumes_ = 0;
  control::HeadFollowController::Mode marked_mode_ = control::HeadFollowController::Mode::kIdle;
  bool marked_loss_ = false;
  double contact_since_s_ = -1.0;  // start of the contact being traced, or < 0
};

HeadFollowRun::HeadFollowRun(const FollowHeadConfig& cfg, const std::string& step_name,
                             RunContext& context)
    : cfg_(cfg),
      step_(step_name),
      context_(context),
      world_(context.world()),
      m_(world_.mutable_model()),
      d_(world_.mutable_data()),
      robot_(world_.Robot(cfg.robot)),
      servo_(context.Servo(cfg.robot)),
      design_(models::YumiCameraPlatform()),
      head_(m_, "head", cfg.neck),
      platform_body_(mj_name2id(m_, mjOBJ_BODY, "yumi_r_platform")),
      contact_(sim::ContactForceMonitor::WithSubtree(m_, "head", "yumi_body")),
      t0_(world_.time_s()),
      sensors_(m_, SensorSites(design_), SensorOptions(cfg, t0_),
               context.Rng("steps." + step_name + ".tof")()),
      collision_rng_(context.Rng("steps." + step_name + ".collision_detection")),
      observer_model_(context.scenario().world.model_path),
      observer_(&observer_model_, observer_model_.AddArm(context.scenario().Robot(cfg.robot)),
                cfg.collision_detection),
      jacobian_filter_(observer_),
      platform_chain_(PlatformChain(context.scenario().Robot(cfg.robot), design_)),
      platform_data_(platform_chain_.MakeData()),
      n_(robot_.num_joints()),
      tau_motor_(n_),
      q_(n_),
      dq_(n_) {
  servo_.Configure(cfg.servo_kp_Nm_per_rad, cfg.servo_kd_Nms_per_rad, Feedforward::kGravity);
  if (platform_body_ < 0) throw std::runtime_error("the model has no body 'yumi_r_platform'");
  const models::RobotDescription& arm = context.scenario().Robot(cfg.robot);
  // Start: the arm at rest at start_q, the head framed by the platform.
  world_.SetJointState(robot_, cfg.start_q_rad, Eigen::VectorXd::Zero(n_));
  servo_.HoldCurrent(world_);
  X_WP0_ = BodyPose(d_, platform_body_);
  X_PH0_ = Eigen::Isometry3d::Identity();
  X_PH0_.translation() = kHeadInPlatformAtStart;
  X_WH0_ = X_WP0_ * X_PH0_;
  map_ = LineariseMeasurement(world_, head_, sensors_, X_WH0_);
  head_.Teleport(m_, d_, X_WH0_);
  world_.Forward();
  path_ = MakeTrajectory(cfg, context, step_name);
  // The fit knows the sensors' range: beyond it a ray reads no target.
  control::HeadFollowController::Options controller_options = cfg.controller;
  controller_options.head_fit.max_range_m = cfg.sensors.front().max_range_m;
  controller_.emplace(arm, design_, controller_options);
  period_ = static_cast<int>(std::lround(1.0 / (cfg.control_rate_hz * world_.timestep_s())));
  h_ = 1.0 / cfg.control_rate_hz;
  dt_ = world_.timestep_s();
  path_start_ = cfg.init_s;
  duration_ = cfg.init_s + path_->duration_s() + cfg.hold_s;
  total_steps_ = std::lround(duration_ / dt_);
  t_loss_ = cfg.disconnect_sensor ? cfg.disconnect_time_s : duration_ + 1.0;
  X_PH_ref_ = X_PH0_;
}

void HeadFollowRun::ControlTick(double t) {
  control::HeadFollowController& controller = *controller_;
  world_.ReadJointState(robot_, &q_, &dq_);
  bool all_reported = true;
  for (int i = 0; i < 7; ++i) {
    const control::TofSample sample = ToControl(sensors_.reading(i));
    // A new sample is a reading the controller sees (readings file).
    const control::TofSample& last = tof_[static_cast<size_t>(i)];
    if (sample.stamp_s >= 0.0 && (sample.stamp_s != last.stamp_s || sample.status != last.status))
      tof_readings_.push_back({t, i, sample});
    tof_[static_cast<size_t>(i)] = sample;
    all_reported = all_reported && sensors_.reading(i).stamp_s >= 0.0;
  }
  if (!started_ && all_reported) {
    controller.Start(q_);
    started_ = true;
  }
  // The torque that acted over the tick just ended (the servo's held
  // command), as the drives measure it.
  for (int i = 0; i < n_; ++i) {
    tau_motor_[i] = d_->qfrc_actuator[robot_.dof_address[static_cast<size_t>(i)]] +
                    cfg_.torque_noise_Nm * collision_noise_(collision_rng_);
  }
  platform_chain_.Jacobian(q_, &platform_data_);
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
  if (!observer_.is_reset()) {
    observer_.Reset(q_, dq_);
    jacobian_filter_.Reset(platform_data_.J_WT);
  } else {
    const Eigen::VectorXd& r = observer_.Update(tau_motor_, q_, dq_, h_);
    // Force and moment: the head touches the platform off its frame's
    // origin (its edge, when the head turns), where the force alone would
    // be misread; damped near the wrist's singular poses.
    wrench = control::ExternalWrenchAtFrame(jacobian_filter_.Update(platform_data_.J_WT, h_), r);
  }
  const double external_force = wrench.head<3>().norm();
  tr_.max_force_estimate_N = std::max(tr_.max_force_estimate_N, external_force);
  controller.Step(tof_, t, q_, dq_, wrench.head<3>(), wrench.tail<3>());
  // Detection latency: the first tick, from the first real contact above
  // the limit on, at which the collision detection sees it.
  if (tr_.first_contact_s >= 0.0 && tr_.first_contact_detect_s < 0.0 &&
      external_force > cfg_.controller.safety.contact_force_limit_N) {
    tr_.first_contact_detect_s = t;
  }
  if (started_) {
    servo_.reference().q = controller.q_ref();
    servo_.reference().dq = controller.dq_ref();
    servo_.reference().ddq.setZero();
  }
  if (!have_reference_ && controller.mode() == control::HeadFollowController::Mode::kTracking) {
    const control::Pose6 delta = map_.M.partialPivLu().solve(controller.reference_pose() - map_.m0);
    X_PH_ref_ = X_PH0_ * Exp6(delta);
    have_reference_ = true;
  }
  for (int i = 0; i < n_; ++i) {
    tr_.min_joint_margin_rad =
        std::min({tr_.min_joint_margin_rad, q_[i] - robot_.description->q_min_rad[i],
                  robot_.description->q_max_rad[i] - q_[i]});
  }
}

void HeadFollowRun::TraceTick(double t, double tp, const HeadTarget& target,
                              const Eigen::Isometry3d& X_WH) {
  const control::HeadFollowController& controller = *controller_;
  const Eigen::Isometry3d X_WP = BodyPose(d_, platform_body_);
  const Eigen::Isometry3d X_PH = X_WP.inverse() * X_WH;
  tr_.t.push_back(t);
  tr_.e_pos.push_back(X_PH.translation() - X_PH_ref_.translation());
  tr_.e_rot.push_back(RotationVector(X_PH.linear() * X_PH_ref_.linear().transpose()));
  tr_.e_pos0.push_back(X_PH.translation() - X_PH0_.translation());
  tr_.e_rot0.push_back(RotationVector(X_PH.linear() * X_PH0_.linear().transpose()));
  // A platform that never moves from X_WP0, on the same head motion: the
  // baseline the tracking must beat.
  const Eigen::Isometry3d X_PH_static = X_WP0_.inverse() * target.X_WH;
  tr_.e_pos_static.push_back(X_PH_static.translation() - X_PH0_.translation());
  tr_.e_rot_static.push_back(RotationVector(X_PH_static.linear() * X_PH0_.linear().transpose()));
  if (context_.capturing()) {
    char status[112];
    std::snprintf(status, sizeof(status), "position error %.2f mm\n%s",
                  1e3 * tr_.e_pos.back().norm(), control::ModeName(controller.mode()));
    context_.SetStatusText(status);
  }
  tr_.p_target.push_back((X_WH * X_PH_ref_.inverse()).translation());
  tr_.p_actual.push_back(X_WP.translation());
  mjtNum vel[6];
  mj_objectVelocity(m_, d_, mjOBJ_BODY, platform_body_, vel, 0);
  tr_.v_lin.push_back(Eigen::Vector3d(vel[3], vel[4], vel[5]));
  // The head's own speed (start frame), by central differences.
  const sim::HeadTrajectory::Offset6 dv =
      (path_->OffsetAt(tp + 0.5 * h_) - path_->OffsetAt(tp - 0.5 * h_)) / h_;
  if (tp + 0.5 * h_ <= path_->duration_s() && tp >= 0.5 * h_) {
    tr_.head_v.push_back(dv.head<3>());
    tr_.head_w.push_back(dv.tail<3>());
  }
  if (!series_->enabled()) return;
  row_.assign(1, t);
  auto add = [this](const Eigen::Vector3d& v, double scale) {
    row_.insert(row_.end(), {scale * v.x(), scale * v.y(), scale * v.z()});
  };
  add(tr_.e_pos.back(), 1e3);
  add(tr_.e_rot.back(), 1.0 / kDeg);
  const control::Pose6 measured = controller.measured_pose() - controller.reference_pose();
  const control::Pose6 estimated = controller.estimated_pose() - controller.reference_pose();
  for (const control::Pose6* p : {&measured, &estimated}) {
    add(p->head<3>(), 1e3);
    add(p->tail<3>(), 1.0 / kDeg);
  }
  const std::array<double, 7> ranges = TrueRanges(sensors_, d_);
  double closest = std::numeric_limits<double>::quiet_NaN();
  for (double r : ranges) {
    if (r >= 0.0) closest = std::isnan(closest) ? r : std::min(closest, r);
  }
  row_.insert(row_.end(), {1e3 * tr_.e_pos.back().norm(), tr_.e_rot.back().norm() / kDeg,
                           1e3 * closest, contact_force_, static_cast<double>(controller.mode())});
  series_->Append(row_);
}

void HeadFollowRun::TraceRanges(double tp) {
  if (tp < 0.0) return;
  bool out_of_range = false;
  for (int i = 0; i < 7; ++i) {
    const double r = sensors_.TrueRange(d_, i);
    out_of_range = out_of_range || r < 0.0 || r > sensors_.options(i).max_range_m;
  }
  if (out_of_range && !controller_->supervisor().tripped()) tr_.out_of_range_s += dt_;
  for (double r : TrueRanges(sensors_, d_)) {
    if (r < 0.0) continue;
    tr_.min_head_distance_m = std::min(tr_.min_head_distance_m, r);
    if (tr_.event) tr_.min_distance_after_event_m = std::min(tr_.min_distance_after_event_m, r);
  }
}

void HeadFollowRun::TraceContact(double t) {
  contact_force_ = contact_.NormalForce(m_, d_);
  tr_.max_contact_force_N = std::max(tr_.max_contact_force_N, contact_force_);
  tr_.max_neck_force_N = std::max(tr_.max_neck_force_N, head_.NeckForce().norm());
  if (controller_->supervisor().trips() > 0) {
    tr_.max_contact_force_after_trip_N =
        std::max(tr_.max_contact_force_after_trip_N, contact_force_);
  }
  contact_run_s_ = contact_force_ > 0.0 ? contact_run_s_ + dt_ : 0.0;
  tr_.longest_contact_s = std::max(tr_.longest_contact_s, contact_run_s_);
  if (contact_force_ > 0.0) tr_.contact_time_s += dt_;
  if (tr_.first_contact_s < 0.0 && contact_force_ > cfg_.controller.safety.contact_force_limit_N) {
    tr_.first_contact_s = t;
  }
}

void HeadFollowRun::Simulate() {
  const control::HeadFollowController& controller = *controller_;
  if (context_.recorder() && cfg_.render) context_.recorder()->Begin(world_, *cfg_.render);
  series_ = &AddFollowSeries(context_, step_);
  for (long k = 0; k < total_steps_; ++k) {
    const double t = world_.time_s() - t0_;
    const double tp = t - path_start_;
    const HeadTarget target = TargetAt(*path_, X_WH0_, tp, dt_);
    head_.Apply(m_, d_, target.X_WH, target.twist, target.accel);
    // The head as it is (it yields to contact), for scoring.
    const Eigen::Isometry3d X_WH = head_.Pose(d_);
    const bool control_tick = k % period_ == 0;
    if (control_tick) {
      ControlTick(t);
      MarkEvents(t);
      if (tp >= -1e-9) TraceTick(t, tp, target, X_WH);
      // The safety event: the disconnection, else the supervisor's trip.
      if (!tr_.event && (t >= t_loss_ - 1e-9 || controller.supervisor().tripped())) {
        tr_.event = true;
        tr_.event_time_s =
            cfg_.disconnect_sensor ? t_loss_ : controller.supervisor().first_trip_time_s();
        tr_.last_moving_time_s = tr_.event_time_s;
        p_at_event_ = BodyPose(d_, platform_body_).translation();
      }
    }
    // The reaction to the event: until tracking resumes (if it does).
    if (tr_.event && controller.resumes() == 0) {
      tr_.stop_distance_m = std::max(
          tr_.stop_distance_m, (BodyPose(d_, platform_body_).translation() - p_at_event_).norm());
      if (Speed(m_, d_, platform_body_, false) > kRestSpeed_m_s ||
          Speed(m_, d_, platform_body_, true) > kRestRate_rad_s) {
        tr_.last_moving_time_s = t;
      }
    }
    TraceRanges(tp);
    context_.StepPhysics(control_tick);
    // sensordata now holds the rangefinders at time t (computed before the
    // integration inside mj_step), and d->contact the contacts resolved.
    sensors_.Update(d_, t0_ + t);
    TraceContact(t);
    // Contact intervals, for the plots.
    if (contact_force_ > 0.0 && contact_since_s_ < 0.0) contact_since_s_ = t;
    if (contact_force_ <= 0.0 && contact_since_s_ >= 0.0) {
      series_->MarkSpan(contact_since_s_, t, "contact");
      contact_since_s_ = -1.0;
    }
    if ((k & 255) == 0)
      context_.report_progress(static_cast<double>(k) / static_cast<double>(total_steps_));
  }
  if (contact_since_s_ >= 0.0)
    series_->MarkSpan(contact_since_s_, world_.time_s() - t0_, "contact");
  if (context_.recorder()) context_.recorder()->End();
  servo_.HoldCurrent(world_);
  WriteStepReadingsFile(context_, step_, control::FormatTofReadings(tof_readings_));
  if (!have_reference_) {
    throw StepFailure("the controller never took a reference (mode " +
                      std::string(control::ModeName(controller.mode())) + ", fault " +
                      control::FaultName(controller.supervisor().fault()) + ")");
  }
}

// Trips with their fault, resumes, mode changes and the sensor's loss, at
// the control tick they happen on.
void HeadFollowRun::MarkEvents(double t) {
  const control::HeadFollowController& controller = *controller_;
  const control::SafetySupervisor& supervisor = controller.supervisor();
  if (supervisor.trips() > marked_trips_) {
    marked_trips_ = supervisor.trips();
    series_->Mark(t, std::string("trip: ") + control::FaultName(supervisor.fault()));
  }
  if (controller.resumes() > marked_resumes_) {
    marked_resumes_ = controller.resumes();
    series_->Mark(t, "resume");
  }
  if (controller.mode() != marked_mode_) {
    marked_mode_ = controller.mode();
    series_->Mark(t, std::string("mode: ") + control::ModeName(marked_mode_));
  }
  if (cfg_.disconnect_sensor && !marked_loss_ && t >= t_loss_ - 1e-9) {
    marked_loss_ = true;
    series_->Mark(t_loss_, "sensor lost");
  }
}

void HeadFollowRun::Score() {
  const control::HeadFollowController& controller = *controller_;
  const control::SafetySupervisor& supervisor = controller.supervisor();
  FollowRunFacts facts;
  facts.h_s = h_;
  facts.path_end_s = path_start_ + path_->duration_s();
  facts.duration_s = duration_;
  facts.reference_error_m = (X_PH_ref_.translation() - X_PH0_.translation()).norm();
  facts.reference_error_rad =
      RotationVector(X_PH_ref_.linear() * X_PH0_.linear().transpose()).norm();
  facts.reference_distance_m =
      *std::min_element(map_.start_ranges.begin(), map_.start_ranges.end());
  facts.follow_end_s = tr_.event ? tr_.event_time_s : duration_ + 1.0;
  facts.joint_limit_hits = controller.joint_limit_hits();
  facts.rejected_samples = controller.rejected_samples();
  facts.inconsistent_samples = controller.inconsistent_samples();
  facts.held_outliers = controller.held_outliers();
  facts.tested_samples = controller.tested_samples();
  world_.ReadJointState(robot_, &q_, &dq_);
  facts.midrange_error_rad =
      std::abs(q_[cfg_.controller.midrange_joint] - cfg_.controller.midrange_reference_rad);
  facts.tripped = supervisor.trips() > 0;
  facts.disconnect = cfg_.disconnect_sensor.has_value();
  facts.trip_time_s = supervisor.first_trip_time_s();
  facts.fault_code = static_cast<int>(supervisor.first_fault());
  facts.trips = supervisor.trips();
  facts.resumes = controller.resumes();
  facts.sensor_rate_hz = cfg_.sensors[0].update_rate_hz;
  facts.stale_limit_s = cfg_.controller.safety.max_sample_age_s;
  ScoreFollowRun(tr_, facts, step_, context_);
}

}  // namespace

void FollowHeadStep::Run(const std::string& step_name, RunContext& context) const {
  HeadFollowRun run(config_, step_name, context);
  run.Simulate();
  run.Score();
}

}  // namespace testbed::runner
