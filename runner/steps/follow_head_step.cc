#include "runner/steps/follow_head_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

void FollowHeadStep::Run(const std::string& step_name, RunContext& context) const {
  const FollowHeadConfig& cfg = config_;
  sim::World& world = context.world();
  mjModel* m = world.mutable_model();
  mjData* d = world.mutable_data();
  const sim::RobotBinding& robot = world.Robot(cfg.robot);
  RobotServo& servo = context.Servo(cfg.robot);
  servo.Configure(cfg.servo_kp_Nm_per_rad, cfg.servo_kd_Nms_per_rad, Feedforward::kGravity);
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();

  sim::NeckDrive head(m, "head", cfg.neck);
  const int platform_body = mj_name2id(m, mjOBJ_BODY, "yumi_r_platform");
  if (platform_body < 0) throw std::runtime_error("the model has no body 'yumi_r_platform'");
  // Head–robot contact: the head against any part of the YuMi.
  const sim::ContactForceMonitor contact =
      sim::ContactForceMonitor::WithSubtree(m, "head", "yumi_body");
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
  std::mt19937_64& collision_rng = context.Rng("steps." + step_name + ".collision_detection");
  std::normal_distribution<double> collision_noise(0.0, 1.0);
  // The arm's collision detection: a momentum observer on the joint
  // torques the drives report (the applied torque plus current-sensing
  // noise), on the controller's own nominal model; the force it implies at
  // the platform (where the head touches) is what the controller sees.
  const models::RobotDescription& arm = context.scenario().Robot(cfg.robot);
  control::NominalDynamics observer_model(context.scenario().world.model_path);
  control::MomentumObserver observer(&observer_model, observer_model.AddArm(arm),
                                     cfg.collision_detection);
  control::FrameJacobianFilter jacobian_filter(observer);
  models::KinematicChain platform_chain = arm.chain;
  platform_chain.set_tool(arm.chain.X_NT() * design.X_FP);
  models::ChainData platform_data = platform_chain.MakeData();
  Eigen::VectorXd tau_motor(robot.num_joints());

  // Start: the arm at rest at start_q, the head framed by the platform.
  const int n = robot.num_joints();
  world.SetJointState(robot, cfg.start_q_rad, Eigen::VectorXd::Zero(n));
  servo.HoldCurrent(world);
  const Eigen::Isometry3d X_WP0 = BodyPose(d, platform_body);
  Eigen::Isometry3d X_PH0 = Eigen::Isometry3d::Identity();
  X_PH0.translation() = kHeadInPlatformAtStart;
  const Eigen::Isometry3d X_WH0 = X_WP0 * X_PH0;
  const MeasurementMap map = LineariseMeasurement(world, head, sensors, X_WH0);
  head.Teleport(m, d, X_WH0);
  world.Forward();

  const std::unique_ptr<sim::HeadTrajectory> path = MakeTrajectory(cfg, context, step_name);
  // The fit knows the sensors' range: beyond it a ray reads no target.
  control::HeadFollowController::Options controller_options = cfg.controller;
  controller_options.head_fit.max_range_m = cfg.sensors.front().max_range_m;
  control::HeadFollowController controller(context.scenario().Robot(cfg.robot), design,
                                           controller_options);
  const int period =
      static_cast<int>(std::lround(1.0 / (cfg.control_rate_hz * world.timestep_s())));
  const double h = 1.0 / cfg.control_rate_hz;
  const double dt = world.timestep_s();
  const double path_start = cfg.init_s;
  const double duration = cfg.init_s + path->duration_s() + cfg.hold_s;
  const long total_steps = std::lround(duration / dt);
  if (context.recorder() && cfg.render) context.recorder()->Begin(world, *cfg.render);

  FollowTraces tr;
  Eigen::Isometry3d X_PH_ref = X_PH0;
  bool have_reference = false;
  const double t_loss = cfg.disconnect_sensor ? cfg.disconnect_time_s : duration + 1.0;
  Eigen::Vector3d p_at_event = Eigen::Vector3d::Zero();
  double contact_force = 0.0;  // after the last physics step (N)

  Eigen::VectorXd q(n), dq(n);
  std::array<control::TofSample, 7> tof;
  std::vector<control::TofReadingRow> tof_readings;
  bool started = false;
  double contact_run_s = 0.0;  // the current contact episode's length
  Series& series = AddFollowSeries(context, step_name);
  std::vector<double> row;
  for (long k = 0; k < total_steps; ++k) {
    const double t = world.time_s() - t0;
    const double tp = t - path_start;
    const HeadTarget target = TargetAt(*path, X_WH0, tp, dt);
    head.Apply(m, d, target.X_WH, target.twist, target.accel);
    // The head as it is (it yields to contact), for scoring.
    const Eigen::Isometry3d X_WH = head.Pose(d);
    const bool control_tick = k % period == 0;
    if (control_tick) {
      world.ReadJointState(robot, &q, &dq);
      bool all_reported = true;
      for (int i = 0; i < 7; ++i) {
        const control::TofSample sample = ToControl(sensors.reading(i));
        // A new sample is a reading the controller sees (readings file).
        const control::TofSample& last = tof[static_cast<size_t>(i)];
        if (sample.stamp_s >= 0.0 &&
            (sample.stamp_s != last.stamp_s || sample.status != last.status))
          tof_readings.push_back({t, i, sample});
        tof[static_cast<size_t>(i)] = sample;
        all_reported = all_reported && sensors.reading(i).stamp_s >= 0.0;
      }
      if (!started && all_reported) {
        controller.Start(q);
        started = true;
      }
      // The torque that acted over the tick just ended (the servo's held
      // command), as the drives measure it.
      for (int i = 0; i < n; ++i) {
        tau_motor[i] = d->qfrc_actuator[robot.dof_address[static_cast<size_t>(i)]] +
                       cfg.torque_noise_Nm * collision_noise(collision_rng);
      }
      platform_chain.Jacobian(q, &platform_data);
      Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
      if (!observer.is_reset()) {
        observer.Reset(q, dq);
        jacobian_filter.Reset(platform_data.J_WT);
      } else {
        const Eigen::VectorXd& r = observer.Update(tau_motor, q, dq, h);
        // Force and moment: the head touches the platform off its frame's
        // origin (its edge, when the head turns), where the force alone would
        // be misread; damped near the wrist's singular poses.
        wrench = control::ExternalWrenchAtFrame(jacobian_filter.Update(platform_data.J_WT, h), r);
      }
      const double external_force = wrench.head<3>().norm();
      tr.max_force_estimate_N = std::max(tr.max_force_estimate_N, external_force);
      controller.Step(tof, t, q, dq, wrench.head<3>(), wrench.tail<3>());
      // Detection latency: the first tick, from the first real contact above
      // the limit on, at which the collision detection sees it.
      if (tr.first_contact_s >= 0.0 && tr.first_contact_detect_s < 0.0 &&
          external_force > cfg.controller.safety.contact_force_limit_N) {
        tr.first_contact_detect_s = t;
      }
      if (started) {
        servo.reference().q = controller.q_ref();
        servo.reference().dq = controller.dq_ref();
        servo.reference().ddq.setZero();
      }
      if (!have_reference && controller.mode() == control::HeadFollowController::Mode::kTracking) {
        const control::Pose6 delta =
            map.M.partialPivLu().solve(controller.reference_pose() - map.m0);
        X_PH_ref = X_PH0 * Exp6(delta);
        have_reference = true;
      }
      for (int i = 0; i < n; ++i) {
        tr.min_joint_margin_rad =
            std::min({tr.min_joint_margin_rad, q[i] - robot.description->q_min_rad[i],
                      robot.description->q_max_rad[i] - q[i]});
      }
      if (tp >= -1e-9) {
        const Eigen::Isometry3d X_WP = BodyPose(d, platform_body);
        const Eigen::Isometry3d X_PH = X_WP.inverse() * X_WH;
        tr.t.push_back(t);
        tr.e_pos.push_back(X_PH.translation() - X_PH_ref.translation());
        tr.e_rot.push_back(RotationVector(X_PH.linear() * X_PH_ref.linear().transpose()));
        tr.e_pos0.push_back(X_PH.translation() - X_PH0.translation());
        tr.e_rot0.push_back(RotationVector(X_PH.linear() * X_PH0.linear().transpose()));
        // A platform that never moves from X_WP0, on the same head motion:
        // the baseline the tracking must beat.
        const Eigen::Isometry3d X_PH_static = X_WP0.inverse() * target.X_WH;
        tr.e_pos_static.push_back(X_PH_static.translation() - X_PH0.translation());
        tr.e_rot_static.push_back(
            RotationVector(X_PH_static.linear() * X_PH0.linear().transpose()));
        if (context.capturing()) {
          char status[112];
          std::snprintf(status, sizeof(status), "position error %.2f mm\n%s",
                        1e3 * tr.e_pos.back().norm(), control::ModeName(controller.mode()));
          context.SetStatusText(status);
        }
        tr.p_target.push_back((X_WH * X_PH_ref.inverse()).translation());
        tr.p_actual.push_back(X_WP.translation());
        mjtNum vel[6];
        mj_objectVelocity(m, d, mjOBJ_BODY, platform_body, vel, 0);
        tr.v_lin.push_back(Eigen::Vector3d(vel[3], vel[4], vel[5]));
        // The head's own speed (start frame), by central differences.
        const sim::HeadTrajectory::Offset6 dv =
            (path->OffsetAt(tp + 0.5 * h) - path->OffsetAt(tp - 0.5 * h)) / h;
        if (tp + 0.5 * h <= path->duration_s() && tp >= 0.5 * h) {
          tr.head_v.push_back(dv.head<3>());
          tr.head_w.push_back(dv.tail<3>());
        }
        if (series.enabled()) {
          row.assign(1, t);
          auto add = [&row](const Eigen::Vector3d& v, double scale) {
            row.insert(row.end(), {scale * v.x(), scale * v.y(), scale * v.z()});
          };
          add(tr.e_pos.back(), 1e3);
          add(tr.e_rot.back(), 1.0 / kDeg);
          const control::Pose6 measured = controller.measured_pose() - controller.reference_pose();
          const control::Pose6 estimated =
              controller.estimated_pose() - controller.reference_pose();
          for (const control::Pose6* p : {&measured, &estimated}) {
            add(p->head<3>(), 1e3);
            add(p->tail<3>(), 1.0 / kDeg);
          }
          const std::array<double, 7> ranges = TrueRanges(sensors, d);
          double closest = std::numeric_limits<double>::quiet_NaN();
          for (double r : ranges) {
            if (r >= 0.0) closest = std::isnan(closest) ? r : std::min(closest, r);
          }
          row.insert(row.end(),
                     {1e3 * tr.e_pos.back().norm(), tr.e_rot.back().norm() / kDeg, 1e3 * closest,
                      contact_force, static_cast<double>(controller.mode())});
          series.Append(row);
        }
      }
      // The safety event: the disconnection, else the supervisor's trip.
      if (!tr.event && (t >= t_loss - 1e-9 || controller.supervisor().tripped())) {
        tr.event = true;
        tr.event_time_s =
            cfg.disconnect_sensor ? t_loss : controller.supervisor().first_trip_time_s();
        tr.last_moving_time_s = tr.event_time_s;
        p_at_event = BodyPose(d, platform_body).translation();
      }
    }
    // The reaction to the event: until tracking resumes (if it does).
    if (tr.event && controller.resumes() == 0) {
      tr.stop_distance_m = std::max(tr.stop_distance_m,
                                    (BodyPose(d, platform_body).translation() - p_at_event).norm());
      if (Speed(m, d, platform_body, false) > kRestSpeed_m_s ||
          Speed(m, d, platform_body, true) > kRestRate_rad_s) {
        tr.last_moving_time_s = t;
      }
    }
    if (tp >= 0.0) {
      bool out_of_range = false;
      for (int i = 0; i < 7; ++i) {
        const double r = sensors.TrueRange(d, i);
        out_of_range = out_of_range || r < 0.0 || r > sensors.options(i).max_range_m;
      }
      if (out_of_range && !controller.supervisor().tripped()) tr.out_of_range_s += dt;
      for (double r : TrueRanges(sensors, d)) {
        if (r < 0.0) continue;
        tr.min_head_distance_m = std::min(tr.min_head_distance_m, r);
        if (tr.event) tr.min_distance_after_event_m = std::min(tr.min_distance_after_event_m, r);
      }
    }
    context.StepPhysics(control_tick);
    // sensordata now holds the rangefinders at time t (computed before the
    // integration inside mj_step), and d->contact the contacts resolved.
    sensors.Update(d, t0 + t);
    contact_force = contact.NormalForce(m, d);
    tr.max_contact_force_N = std::max(tr.max_contact_force_N, contact_force);
    tr.max_neck_force_N = std::max(tr.max_neck_force_N, head.NeckForce().norm());
    if (controller.supervisor().trips() > 0) {
      tr.max_contact_force_after_trip_N =
          std::max(tr.max_contact_force_after_trip_N, contact_force);
    }
    contact_run_s = contact_force > 0.0 ? contact_run_s + dt : 0.0;
    tr.longest_contact_s = std::max(tr.longest_contact_s, contact_run_s);
    if (contact_force > 0.0) tr.contact_time_s += dt;
    if (tr.first_contact_s < 0.0 && contact_force > cfg.controller.safety.contact_force_limit_N) {
      tr.first_contact_s = t;
    }
    if ((k & 255) == 0)
      context.report_progress(static_cast<double>(k) / static_cast<double>(total_steps));
  }
  if (context.recorder()) context.recorder()->End();
  servo.HoldCurrent(world);
  WriteStepReadingsFile(context, step_name, control::FormatTofReadings(tof_readings));
  if (!have_reference) {
    throw StepFailure("the controller never took a reference (mode " +
                      std::string(control::ModeName(controller.mode())) + ", fault " +
                      control::FaultName(controller.supervisor().fault()) + ")");
  }

  const control::SafetySupervisor& supervisor = controller.supervisor();
  FollowRunFacts facts;
  facts.h_s = h;
  facts.path_end_s = path_start + path->duration_s();
  facts.duration_s = duration;
  facts.reference_error_m = (X_PH_ref.translation() - X_PH0.translation()).norm();
  facts.reference_error_rad = RotationVector(X_PH_ref.linear() * X_PH0.linear().transpose()).norm();
  facts.reference_distance_m = *std::min_element(map.start_ranges.begin(), map.start_ranges.end());
  facts.follow_end_s = tr.event ? tr.event_time_s : duration + 1.0;
  facts.joint_limit_hits = controller.joint_limit_hits();
  facts.rejected_samples = controller.rejected_samples();
  facts.inconsistent_samples = controller.inconsistent_samples();
  facts.held_outliers = controller.held_outliers();
  facts.tested_samples = controller.tested_samples();
  world.ReadJointState(robot, &q, &dq);
  facts.midrange_error_rad =
      std::abs(q[cfg.controller.midrange_joint] - cfg.controller.midrange_reference_rad);
  facts.tripped = supervisor.trips() > 0;
  facts.disconnect = cfg.disconnect_sensor.has_value();
  facts.trip_time_s = supervisor.first_trip_time_s();
  facts.fault_code = static_cast<int>(supervisor.first_fault());
  facts.trips = supervisor.trips();
  facts.resumes = controller.resumes();
  facts.sensor_rate_hz = cfg.sensors[0].update_rate_hz;
  facts.stale_limit_s = cfg.controller.safety.max_sample_age_s;
  ScoreFollowRun(tr, facts, step_name, context);
}

}  // namespace testbed::runner
