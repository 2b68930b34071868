#include "runner/steps/track_joint_trajectory_step.h"

#include <cmath>

#include "control/joint_trajectory.h"

namespace testbed::runner {

void RunTrackJointTrajectory(const std::string& step_name, const TrackJointTrajectoryStep& step,
                             RunContext& context) {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(step.robot);
  RobotServo& servo = context.Servo(step.robot);
  servo.Configure(step.kp_Nm_per_rad, step.kd_Nms_per_rad, step.feedforward);

  // The step starts at rest on its first waypoint, as a real cell would after
  // a homing move.
  const control::QuinticWaypointTrajectory trajectory(step.waypoints_rad,
                                                      step.segment_durations_s);
  const int n = robot.num_joints();
  world.SetJointState(robot, step.waypoints_rad.front(), Eigen::VectorXd::Zero(n));
  servo.reference() = trajectory.MakeReference();
  trajectory.Sample(0.0, &servo.reference());

  // Scoring uses the truth: the simulated flange vs the nominal chain placed
  // on the true base.
  models::KinematicChain nominal = robot.description->chain;
  nominal.set_base(world.BasePose(robot));
  models::ChainData chain_data = nominal.MakeData();

  const int period = static_cast<int>(std::lround(1.0 / (step.control_rate_hz * world.timestep_s())));
  const double duration = trajectory.duration_s() + step.settle_s;
  const long total_steps = std::lround(duration / world.timestep_s());
  if (context.recorder() && step.render) context.recorder()->Begin(world, *step.render);

  double joint_sq_sum = 0.0;
  double joint_max = 0.0;
  double ee_sq_sum = 0.0;
  double ee_max = 0.0;
  long samples = 0;
  Eigen::VectorXd q(n), dq(n);
  const double t0 = world.time_s();
  for (long k = 0; k < total_steps; ++k) {
    const bool control_tick = k % period == 0;
    if (control_tick) {
      trajectory.Sample(world.time_s() - t0, &servo.reference());
      // Score the state the controller sees at this tick.
      world.ReadJointState(robot, &q, &dq);
      const Eigen::VectorXd& q_ref = servo.reference().q;
      joint_sq_sum += (q_ref - q).squaredNorm();
      joint_max = std::max(joint_max, (q_ref - q).cwiseAbs().maxCoeff());
      nominal.ForwardKinematics(q_ref, &chain_data);
      const double ee = (world.FlangePose(robot).translation() - chain_data.X_WT.translation()).norm();
      ee_sq_sum += ee * ee;
      ee_max = std::max(ee_max, ee);
      ++samples;
    }
    context.StepPhysics(control_tick);
    if ((k & 255) == 0) context.report_progress(static_cast<double>(k) / static_cast<double>(total_steps));
  }
  if (context.recorder()) context.recorder()->End();
  servo.HoldCurrent(world);

  context.SetMetric(step_name, "joint_rms_rad", std::sqrt(joint_sq_sum / static_cast<double>(samples * n)));
  context.SetMetric(step_name, "joint_max_error_rad", joint_max);
  context.SetMetric(step_name, "ee_rms_error_mm", 1e3 * std::sqrt(ee_sq_sum / static_cast<double>(samples)));
  context.SetMetric(step_name, "ee_max_error_mm", 1e3 * ee_max);
  context.SetMetric(step_name, "duration_s", duration);
}

}  // namespace testbed::runner
