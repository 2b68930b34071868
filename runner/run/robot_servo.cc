#include "runner/run/robot_servo.h"

namespace testbed::runner {

RobotServo::RobotServo(const sim::RobotBinding& robot, const models::RobotDescription& description,
                       const std::string& nominal_mjcf)
    : robot_(&robot), description_(&description), dynamics_(nominal_mjcf, description) {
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

void RobotServo::Update(sim::World& world) {
  world.ReadJointState(*robot_, &q_, &dq_);
  switch (feedforward_) {
    case Feedforward::kNone:
      tau_ff_.setZero();
      break;
    case Feedforward::kGravity:
      // Gravity only: evaluated at the measured pose, at rest.
      dynamics_.BiasTorques(q_, zero_, &tau_ff_);
      break;
    case Feedforward::kInverseDynamics:
      // Computed torque on the reference (the controller's belief of the
      // motion), as in seed 001's feedforward controller.
      dynamics_.InverseDynamics(reference_.q, reference_.dq, reference_.ddq, &tau_ff_);
      break;
  }
  pd_->Compute(reference_, q_, dq_, tau_ff_, &tau_);
  world.SetTorques(*robot_, tau_);
}

}  // namespace testbed::runner
