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

void ExecuteTrajectoryStep::Run(const std::string& step_name, RunContext& context) const {
  const ExecuteTrajectoryConfig& step = config_;
  const PlannedMotion& motion =
      context.Artifact<PlannedMotion>(step.trajectory_step, "a planned motion");
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(motion.robot);
  const models::RobotDescription& description = context.scenario().Robot(motion.robot);
  const int n = robot.num_joints();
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
  models::ChainData chain_data = chain.MakeData();
  const SampledReference reference(motion.trajectory);

  // Scoring world: the planner's shapes placed on the TRUE simulated bodies.
  planning::CollisionWorld::Options scoring_options;
  scoring_options.reference_q = motion.reference_q;
  planning::CollisionWorld scoring(motion.collision_model, chain, motion.obstacles,
                                   scoring_options);
  std::vector<int> body_ids;
  for (const std::string& body : motion.collision_model.link_bodies) {
    const int id = mj_name2id(world.model(), mjOBJ_BODY, body.c_str());
    if (id < 0) throw std::runtime_error("the simulated model has no body '" + body + "'");
    body_ids.push_back(id);
  }
  std::vector<Eigen::Isometry3d> X_WL(body_ids.size());
  auto true_clearance = [&]() {
    const mjData* d = world.data();
    for (size_t l = 0; l < body_ids.size(); ++l) {
      const int b = body_ids[l];
      Eigen::Isometry3d X_WBody = Eigen::Isometry3d::Identity();
      X_WBody.translation() =
          Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      X_WBody.linear() = Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1],
                                            d->xquat[4 * b + 2], d->xquat[4 * b + 3])
                             .toRotationMatrix();
      X_WL[l] = X_WBody * motion.collision_model.X_LBody[l].inverse();
    }
    scoring.SetLinkPoses(X_WL);
    return scoring.ObstacleDistanceAtCurrent();
  };

  RobotServo& servo = context.Servo(motion.robot);
  const int period =
      static_cast<int>(std::lround(1.0 / (step.control_rate_hz * world.timestep_s())));
  const double duration = reference.duration_s() + step.settle_s;
  const long total_steps = std::lround(duration / world.timestep_s());

  // Overlay for the rendered run: the intended flange path and its ends.
  sim::Overlay overlay;
  {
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
  }

  // The series: the computed-torque run, with the end-effector error of the
  // two runs before it at the same ticks.
  Series& series =
      AddJointTrackingSeries(context, step_name, n,
                             {"ee_error_gravity_only_mm", "ee_error_no_feedforward_mm",
                              "clearance_mm", "torque_ratio_max"},
                             {"ee_error_gravity_only_mm", "ee_error_no_feedforward_mm"});
  series.Plot({"True clearance to obstacles (mm)", "time_s", {"clearance_mm"}});
  series.Plot({"Largest |torque| / limit over the joints", "time_s", {"torque_ratio_max"}});
  std::vector<double> row;
  std::vector<double> extra;
  const RunScore* earlier[2] = {nullptr, nullptr};  // gravity only, PD only

  auto execute = [&](Feedforward feedforward, bool render, int run_index) {
    RunScore score;
    const bool record = render;
    servo.Configure(step.kp_Nm_per_rad, step.kd_Nms_per_rad, feedforward);
    world.SetJointState(robot, motion.trajectory.q.front(), Eigen::VectorXd::Zero(n));
    servo.reference() = {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                         Eigen::VectorXd::Zero(n)};
    reference.Sample(0.0, &servo.reference());
    if (render && context.recorder() && step.render) {
      context.overlay().polylines = overlay.polylines;
      context.overlay().markers = overlay.markers;
      context.recorder()->Begin(world, *step.render);
    }
    Eigen::VectorXd q(n), dq(n);
    double ee = 0.0;  // at the last control tick (m)
    for (long k = 0; k < total_steps; ++k) {
      const bool control_tick = k % period == 0;
      if (control_tick) {
        reference.Sample(static_cast<double>(k) * world.timestep_s(), &servo.reference());
        world.ReadJointState(robot, &q, &dq);
        const Eigen::VectorXd& q_ref = servo.reference().q;
        score.joint_sq_sum += (q_ref - q).squaredNorm();
        score.joint_max = std::max(score.joint_max, (q_ref - q).cwiseAbs().maxCoeff());
        chain.ForwardKinematics(q_ref, &chain_data);
        ee = (world.FlangePose(robot).translation() - chain_data.X_WT.translation()).norm();
        score.ee_sq_sum += ee * ee;
        score.ee_max = std::max(score.ee_max, ee);
        const double clearance = true_clearance();
        score.clearance_min = std::min(score.clearance_min, clearance);
        if (series.enabled() && !record) score.ee_trace.push_back(ee);
        if (record && context.capturing()) {
          char status[96];
          std::snprintf(status, sizeof(status), "joint error %.3f mrad\nflange error %.2f mm",
                        1e3 * (q_ref - q).cwiseAbs().maxCoeff(), 1e3 * ee);
          context.SetStatusText(status);
        }
        if (series.enabled() && record) {
          const size_t tick = static_cast<size_t>(score.samples);
          extra = {
              1e3 * earlier[0]->ee_trace[tick], 1e3 * earlier[1]->ee_trace[tick],
              std::isfinite(clearance) ? 1e3 * clearance : std::numeric_limits<double>::quiet_NaN(),
              0.0};
        }
        ++score.samples;
      }
      context.StepPhysics(control_tick);
      if (control_tick) {
        double ratio = 0.0;
        for (int i = 0; i < n; ++i) {
          const double tau = world.data()->ctrl[robot.actuator_id[i]];
          ratio = std::max(ratio, std::abs(tau) / description.tau_max_Nm[i]);
        }
        score.torque_ratio_max = std::max(score.torque_ratio_max, ratio);
        if (record && series.enabled()) {
          extra.back() = ratio;
          AppendJointTracking(series, static_cast<double>(k) * world.timestep_s(),
                              servo.reference().q, q, ee, extra, &row);
        }
      }
      if ((k & 255) == 0) {
        context.report_progress(
            (run_index + static_cast<double>(k) / static_cast<double>(total_steps)) / 3.0);
      }
    }
    if (render && context.recorder() && step.render) {
      context.recorder()->End();
      context.overlay().polylines.clear();
      context.overlay().markers.clear();
    }
    score.clearance_min = std::min(score.clearance_min, true_clearance());
    score.goal_error = (world.FlangePose(robot).translation() - motion.goal_target_m).norm();
    return score;
  };

  // PD only and gravity only first; the computed-torque run last, rendered,
  // so the world ends in its final state.
  const RunScore none = execute(Feedforward::kNone, false, 0);
  const RunScore gravity = execute(Feedforward::kGravity, false, 1);
  earlier[0] = &gravity;
  earlier[1] = &none;
  const RunScore full = execute(Feedforward::kInverseDynamics, true, 2);
  servo.Configure(step.kp_Nm_per_rad, step.kd_Nms_per_rad, Feedforward::kGravity);
  servo.HoldCurrent(world);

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
  context.SetMetric(step_name, "duration_s", duration);
}

}  // namespace testbed::runner
