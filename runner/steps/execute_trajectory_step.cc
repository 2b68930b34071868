#include "runner/steps/execute_trajectory_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "models/description/robot_catalog.h"
#include "planning/collision_world.h"
#include "planning/time_parameterization.h"
#include "runner/report/joint_tracking_series.h"
#include "runner/run/overlay_text.h"
#include "runner/run/run_context.h"
#include "runner/steps/plan_joint_path_step.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

std::unique_ptr<Step> ParseExecuteTrajectory(MapReader& r, const Scenario& scenario) {
  ExecuteTrajectoryConfig step;
  const YamlValue trajectory = r.Required("trajectory");
  step.trajectory_step = trajectory.AsString();
  // scenario.steps holds the steps parsed so far, i.e. the earlier ones.
  bool planned = false;
  for (const StepSpec& s : scenario.steps)
    planned = planned || (s.name == step.trajectory_step && s.type == "plan_joint_path");
  if (!planned) {
    trajectory.Fail("no earlier plan_joint_path step named '" + step.trajectory_step + "'");
  }
  step.model_step = r.String("model", "");
  if (auto kp = r.Optional("kp_Nm_per_rad"))
    step.kp_Nm_per_rad = kp->AsVector(-1, Range::AtLeast(0));
  if (auto kd = r.Optional("kd_Nms_per_rad"))
    step.kd_Nms_per_rad = kd->AsVector(-1, Range::AtLeast(0));
  step.settle_s = r.Number("settle_s", step.settle_s, Range::Between(0, 60));
  step.control_rate_hz =
      r.Number("control_rate_hz", step.control_rate_hz, Range::Between(1, 10000));
  const double ratio = 1.0 / (scenario.world.timestep_s * step.control_rate_hz);
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0 - 1e-9) {
    const std::optional<YamlValue> rate = r.Optional("control_rate_hz");
    (rate ? *rate : r.self())
        .Fail("the physics rate must be an integer multiple of control_rate_hz");
  }
  if (auto render = r.Optional("render")) step.render = ParseRenderSettings(*render);
  return std::make_unique<ExecuteTrajectoryStep>(std::move(step));
}

/// The planned samples with seed 001's numerical derivatives, evaluated at
/// any time: cubic Hermite on (q, dq) for position and velocity, linear on
/// ddq; at rest on the last sample after the end.
class SampledReference {
 public:
  explicit SampledReference(const planning::SampledTrajectory& trajectory)
      : q_(trajectory.q), dt_(trajectory.dt_s) {
    planning::DifferentiateSamples(q_, dt_, &dq_, &ddq_);
  }
  double duration_s() const { return dt_ * static_cast<double>(q_.size() - 1); }
  const std::vector<Eigen::VectorXd>& ddq() const { return ddq_; }

  void Sample(double t, control::JointReference* out) const {
    if (t >= duration_s() || q_.size() < 2) {
      out->q = q_.back();
      out->dq.setZero();
      out->ddq.setZero();
      return;
    }
    t = std::max(t, 0.0);
    const size_t k = std::min(q_.size() - 2, static_cast<size_t>(t / dt_));
    const double u = t / dt_ - static_cast<double>(k);
    const double u2 = u * u, u3 = u2 * u;
    out->q = (2 * u3 - 3 * u2 + 1) * q_[k] + (u3 - 2 * u2 + u) * dt_ * dq_[k] +
             (-2 * u3 + 3 * u2) * q_[k + 1] + (u3 - u2) * dt_ * dq_[k + 1];
    out->dq = ((6 * u2 - 6 * u) / dt_) * q_[k] + (3 * u2 - 4 * u + 1) * dq_[k] +
              ((-6 * u2 + 6 * u) / dt_) * q_[k + 1] + (3 * u2 - 2 * u) * dq_[k + 1];
    out->ddq = (1 - u) * ddq_[k] + u * ddq_[k + 1];
  }

 private:
  std::vector<Eigen::VectorXd> q_, dq_, ddq_;
  double dt_;
};

struct RunScore {
  double joint_sq_sum = 0.0;
  double joint_max = 0.0;
  double ee_sq_sum = 0.0;
  double ee_max = 0.0;
  double clearance_min = std::numeric_limits<double>::infinity();
  double torque_ratio_max = 0.0;
  double goal_error = 0.0;
  long samples = 0;
  std::vector<double> ee_trace;  ///< end-effector error per control tick (m)
};

}  // namespace

StepTypeInfo ExecuteTrajectoryStepType() {
  return {"execute_trajectory",
          "runs a planned motion under PD + computed-torque feedforward (and without) at 1 kHz",
          ExecuteTrajectoryMetrics(),
          &ParseExecuteTrajectory,
          {"", ExecuteTrajectoryKeys()}};
}

namespace {

// The intended flange path and its ends, drawn on the rendered run.
sim::Overlay PathOverlay(const PlannedMotion& motion) {
  sim::Overlay overlay;
  sim::Polyline line;
  const size_t stride = std::max<size_t>(1, motion.ee_path_m.size() / 60);
  for (size_t k = 0; k < motion.ee_path_m.size(); k += stride) {
    const Eigen::Vector3d& p = motion.ee_path_m[k];
    line.points.push_back({p.x(), p.y(), p.z()});
  }
  const Eigen::Vector3d& last = motion.ee_path_m.back();
  line.points.push_back({last.x(), last.y(), last.z()});
  line.rgba = {0.1f, 0.8f, 0.2f, 1.0f};
  line.width = 0.006;
  line.width_unit = sim::LineWidthUnit::kMeters;
  overlay.polylines.push_back(line);
  overlay.markers.push_back(
      {{motion.start_target_m.x(), motion.start_target_m.y(), motion.start_target_m.z()},
       0.012,
       {0.2f, 0.4f, 1.0f, 1.0f}});
  overlay.markers.push_back(
      {{motion.goal_target_m.x(), motion.goal_target_m.y(), motion.goal_target_m.z()},
       0.012,
       {1.0f, 0.6f, 0.1f, 1.0f}});
  return overlay;
}

// The planned motion run on the simulated robot under one feedforward at a
// time, scored against the plan (joint and flange error) and the TRUE
// clearance: the planner's shapes placed on the simulated bodies.
class TrajectoryRuns {
 public:
  TrajectoryRuns(const ExecuteTrajectoryConfig& step, const std::string& step_name,
                 RunContext& context, const PlannedMotion& motion,
                 const models::KinematicChain& chain)
      : step_(step),
        context_(context),
        motion_(motion),
        world_(context.world()),
        robot_(world_.Robot(motion.robot)),
        description_(context.scenario().Robot(motion.robot)),
        n_(robot_.num_joints()),
        chain_(chain),
        chain_data_(chain.MakeData()),
        reference_(motion.trajectory),
        scoring_(motion.collision_model, chain, motion.obstacles, ScoringOptions(motion)),
        servo_(context.Servo(motion.robot)),
        period_(static_cast<int>(std::lround(1.0 / (step.control_rate_hz * world_.timestep_s())))),
        duration_(reference_.duration_s() + step.settle_s),
        total_steps_(std::lround(duration_ / world_.timestep_s())),
        overlay_(PathOverlay(motion)),
        // The series: the computed-torque run, with the end-effector error of
        // the two runs before it at the same ticks.
        series_(
            AddJointTrackingSeries(context, step_name, n_,
                                   {"ee_error_gravity_only_mm", "ee_error_no_feedforward_mm",
                                    "clearance_mm", "torque_ratio_max"},
                                   {"ee_error_gravity_only_mm", "ee_error_no_feedforward_mm"})) {
    for (const std::string& body : motion.collision_model.link_bodies) {
      const int id = mj_name2id(world_.model(), mjOBJ_BODY, body.c_str());
      if (id < 0) throw std::runtime_error("the simulated model has no body '" + body + "'");
      body_ids_.push_back(id);
    }
    X_WL_.resize(body_ids_.size());
    series_.Plot({"True clearance to obstacles (mm)", "time_s", {"clearance_mm"}});
    series_.Plot({"Largest |torque| / limit over the joints", "time_s", {"torque_ratio_max"}});
  }

  double duration_s() const { return duration_; }
  int joints() const { return n_; }
  /// One run from the trajectory's start; `earlier` (gravity only, PD only)
  /// are the runs whose flange errors the recorded run's series carries.
  RunScore Execute(Feedforward feedforward, bool render, int run_index,
                   const RunScore* gravity_only = nullptr, const RunScore* pd_only = nullptr);

 private:
  static planning::CollisionWorld::Options ScoringOptions(const PlannedMotion& motion) {
    planning::CollisionWorld::Options options;
    options.reference_q = motion.reference_q;
    return options;
  }
  double TrueClearance();

  const ExecuteTrajectoryConfig& step_;
  RunContext& context_;
  const PlannedMotion& motion_;
  sim::World& world_;
  const sim::RobotBinding& robot_;
  const models::RobotDescription& description_;
  const int n_;
  const models::KinematicChain& chain_;
  models::ChainData chain_data_;
  const SampledReference reference_;
  planning::CollisionWorld scoring_;
  RobotServo& servo_;
  const int period_;
  const double duration_;
  const long total_steps_;
  const sim::Overlay overlay_;
  Series& series_;
  std::vector<int> body_ids_;
  std::vector<Eigen::Isometry3d> X_WL_;
};

double TrajectoryRuns::TrueClearance() {
  const mjData* d = world_.data();
  for (size_t l = 0; l < body_ids_.size(); ++l) {
    const int b = body_ids_[l];
    Eigen::Isometry3d X_WBody = Eigen::Isometry3d::Identity();
    X_WBody.translation() = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    X_WBody.linear() = Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2],
                                          d->xquat[4 * b + 3])
                           .toRotationMatrix();
    X_WL_[l] = X_WBody * motion_.collision_model.X_LBody[l].inverse();
  }
  scoring_.SetLinkPoses(X_WL_);
  return scoring_.ObstacleDistanceAtCurrent();
}

RunScore TrajectoryRuns::Execute(Feedforward feedforward, bool render, int run_index,
                                 const RunScore* gravity_only, const RunScore* pd_only) {
  const int n = n_;
  RunScore score;
  const bool record = render;
  servo_.Configure(step_.kp_Nm_per_rad, step_.kd_Nms_per_rad, feedforward);
  world_.SetJointState(robot_, motion_.trajectory.q.front(), Eigen::VectorXd::Zero(n));
  servo_.reference() = {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                        Eigen::VectorXd::Zero(n)};
  reference_.Sample(0.0, &servo_.reference());
  if (render && context_.recorder() && step_.render) {
    context_.overlay().polylines = overlay_.polylines;
    context_.overlay().markers = overlay_.markers;
    context_.recorder()->Begin(world_, *step_.render);
  }
  Eigen::VectorXd q(n), dq(n);
  std::vector<double> row, extra;
  double ee = 0.0;  // at the last control tick (m)
  const bool mark = record && series_.enabled();
  double closest_s = 0.0, saturated_since_s = -1.0;
  for (long k = 0; k < total_steps_; ++k) {
    const bool control_tick = k % period_ == 0;
    if (control_tick) {
      reference_.Sample(static_cast<double>(k) * world_.timestep_s(), &servo_.reference());
      world_.ReadJointState(robot_, &q, &dq);
      const Eigen::VectorXd& q_ref = servo_.reference().q;
      score.joint_sq_sum += (q_ref - q).squaredNorm();
      score.joint_max = std::max(score.joint_max, (q_ref - q).cwiseAbs().maxCoeff());
      chain_.ForwardKinematics(q_ref, &chain_data_);
      ee = (world_.FlangePose(robot_).translation() - chain_data_.X_WT.translation()).norm();
      score.ee_sq_sum += ee * ee;
      score.ee_max = std::max(score.ee_max, ee);
      const double clearance = TrueClearance();
      if (clearance < score.clearance_min) closest_s = static_cast<double>(k) * world_.timestep_s();
      score.clearance_min = std::min(score.clearance_min, clearance);
      if (series_.enabled() && !record) score.ee_trace.push_back(ee);
      if (record && context_.capturing()) {
        context_.SetStatusText(TrackingStatusText((q_ref - q).cwiseAbs().maxCoeff(), ee));
      }
      if (series_.enabled() && record) {
        const size_t tick = static_cast<size_t>(score.samples);
        extra = {
            1e3 * gravity_only->ee_trace[tick], 1e3 * pd_only->ee_trace[tick],
            std::isfinite(clearance) ? 1e3 * clearance : std::numeric_limits<double>::quiet_NaN(),
            0.0};
      }
      ++score.samples;
    }
    context_.StepPhysics(control_tick);
    if (control_tick) {
      double ratio = 0.0;
      for (int i = 0; i < n; ++i) {
        const double tau = world_.data()->ctrl[robot_.actuator_id[i]];
        ratio = std::max(ratio, std::abs(tau) / description_.tau_max_Nm[i]);
      }
      score.torque_ratio_max = std::max(score.torque_ratio_max, ratio);
      const double t = static_cast<double>(k) * world_.timestep_s();
      if (mark && ratio >= 1.0 && saturated_since_s < 0.0) saturated_since_s = t;
      if (mark && ratio < 1.0 && saturated_since_s >= 0.0) {
        series_.MarkSpan(saturated_since_s, t, "torque at its limit");
        saturated_since_s = -1.0;
      }
      if (record && series_.enabled()) {
        extra.back() = ratio;
        AppendJointTracking(series_, static_cast<double>(k) * world_.timestep_s(),
                            servo_.reference().q, q, ee, extra, &row);
      }
    }
    if ((k & 255) == 0) {
      context_.report_progress(
          (run_index + static_cast<double>(k) / static_cast<double>(total_steps_)) / 3.0);
    }
  }
  if (render && context_.recorder() && step_.render) {
    context_.recorder()->End();
    context_.overlay().polylines.clear();
    context_.overlay().markers.clear();
  }
  score.clearance_min = std::min(score.clearance_min, TrueClearance());
  if (mark) {
    if (saturated_since_s >= 0.0)
      series_.MarkSpan(saturated_since_s, duration_, "torque at its limit");
    series_.Mark(reference_.duration_s(), "motion ends, settling");
    if (std::isfinite(score.clearance_min)) series_.Mark(closest_s, "closest approach");
  }
  score.goal_error = (world_.FlangePose(robot_).translation() - motion_.goal_target_m).norm();
  return score;
}

void RecordRunMetrics(RunContext& context, const std::string& step_name, int n,
                      const RunScore& none, const RunScore& gravity, const RunScore& full,
                      double duration_s) {
  auto rms = [n](const RunScore& s) {
    return std::sqrt(s.joint_sq_sum / static_cast<double>(s.samples * n));
  };
  auto finite_mm = [](double d) { return std::isfinite(d) ? 1e3 * d : 0.0; };
  context.SetMetric(step_name, "joint_rms_rad", rms(full));
  context.SetMetric(step_name, "joint_max_error_rad", full.joint_max);
  context.SetMetric(step_name, "joint_rms_no_feedforward_rad", rms(none));
  context.SetMetric(step_name, "joint_rms_gravity_only_rad", rms(gravity));
  context.SetMetric(step_name, "joint_rms_ratio", rms(none) / std::max(rms(full), 1e-12));
  context.SetMetric(step_name, "ee_rms_error_mm",
                    1e3 * std::sqrt(full.ee_sq_sum / static_cast<double>(full.samples)));
  context.SetMetric(step_name, "ee_max_error_mm", 1e3 * full.ee_max);
  context.SetMetric(step_name, "ee_max_error_no_feedforward_mm", 1e3 * none.ee_max);
  context.SetMetric(step_name, "goal_error_mm", 1e3 * full.goal_error);
  context.SetMetric(step_name, "min_clearance_mm", finite_mm(full.clearance_min));
  context.SetMetric(step_name, "min_clearance_no_feedforward_mm", finite_mm(none.clearance_min));
  context.SetMetric(step_name, "max_torque_ratio", full.torque_ratio_max);
  context.SetMetric(step_name, "duration_s", duration_s);
}

}  // namespace

void ExecuteTrajectoryStep::Run(const std::string& step_name, RunContext& context) const {
  const ExecuteTrajectoryConfig& step = config_;
  const PlannedMotion& motion =
      context.Artifact<PlannedMotion>(step.trajectory_step, "a planned motion");
  const int n = context.world().Robot(motion.robot).num_joints();
  if (step.kp_Nm_per_rad.size() > 0 && step.kp_Nm_per_rad.size() != n) {
    throw std::runtime_error("step '" + step_name + "': kp_Nm_per_rad needs " + std::to_string(n) +
                             " values");
  }
  if (step.kd_Nms_per_rad.size() > 0 && step.kd_Nms_per_rad.size() != n) {
    throw std::runtime_error("step '" + step_name + "': kd_Nms_per_rad needs " + std::to_string(n) +
                             " values");
  }
  models::KinematicChain chain = motion.chain;
  if (!step.model_step.empty()) {
    chain = context.Artifact<models::KinematicChain>(step.model_step,
                                                     "a kinematic model (models::KinematicChain)");
  }
  TrajectoryRuns runs(step, step_name, context, motion, chain);
  // PD only and gravity only first; the computed-torque run last, rendered,
  // so the world ends in its final state.
  const RunScore none = runs.Execute(Feedforward::kNone, false, 0);
  const RunScore gravity = runs.Execute(Feedforward::kGravity, false, 1);
  const RunScore full = runs.Execute(Feedforward::kInverseDynamics, true, 2, &gravity, &none);
  RobotServo& servo = context.Servo(motion.robot);
  servo.Configure(step.kp_Nm_per_rad, step.kd_Nms_per_rad, Feedforward::kGravity);
  servo.HoldCurrent(context.world());
  RecordRunMetrics(context, step_name, n, none, gravity, full, runs.duration_s());
}

}  // namespace testbed::runner
