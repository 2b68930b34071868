#include "runner/run/robot_servo.h"

namespace testbed::runner {

RobotServo::RobotServo(const sim::RobotBinding& robot, const models::RobotDescription& description,
                       control::NominalDynamics& dynamics)
    : robot_(&robot),
      description_(&description),
      dynamics_(&dynamics),
      arm_(dynamics.AddArm(description)) {
  const int n = robot.num_joints();
  q_.setZero(n);
  dq_.setZero(n);
  zero_.setZero(n);
  tau_ff_.setZero(n);
  tau_.setZero(n);
  reference_ = {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Configure({}, {}, Feedforward::kGravity);
}

void RobotServo::Configure(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                           Feedforward feedforward) {
  control::JointPdController::Options options;
  // The description's gains (models/robots/<name>.yaml, servo:).
  options.kp_Nm_per_rad = description_->kp_Nm_per_rad;
  options.kd_Nms_per_rad = description_->kd_Nms_per_rad;
  if (kp.size() > 0) options.kp_Nm_per_rad = kp;
  if (kd.size() > 0) options.kd_Nms_per_rad = kd;
  options.tau_max_Nm = description_->tau_max_Nm;
  pd_ = std::make_unique<control::JointPdController>(options);
  feedforward_ = feedforward;
}

void RobotServo::HoldCurrent(const sim::World& world) {
  world.ReadJointState(*robot_, &q_, &dq_);
  reference_.q = q_;
  reference_.dq.setZero();
  reference_.ddq.setZero();
}

bool RobotServo::PrepareFeedforward(const sim::World& world) {
  world.ReadJointState(*robot_, &q_, &dq_);
  switch (feedforward_) {
    case Feedforward::kNone:
      return false;
    case Feedforward::kGravity:
      // Gravity only: evaluated at the measured pose, at rest.
      dynamics_->SetMotion(arm_, q_, zero_, zero_);
      return true;
    case Feedforward::kInverseDynamics:
      // Computed torque on the reference (the controller's belief of the
      // motion), as in seed 001's feedforward controller.
      dynamics_->SetMotion(arm_, reference_.q, reference_.dq, reference_.ddq);
      return true;
  }
  return false;
}

void RobotServo::Apply(sim::World& world) {
  if (feedforward_ == Feedforward::kNone) {
    tau_ff_.setZero();
  } else {
    dynamics_->Torques(arm_, &tau_ff_);
  }
  pd_->Compute(reference_, q_, dq_, tau_ff_, &tau_);
  world.SetTorques(*robot_, tau_);
}

void RobotServo::Update(sim::World& world) {
  if (PrepareFeedforward(world)) dynamics_->Solve();
  Apply(world);
}

}  // namespace testbed::runner
