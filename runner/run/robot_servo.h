#pragma once
// Keeps one simulated robot under joint control for the whole run: PD towards
// its current reference plus feedforward from the controller's own nominal
// model. Robots no step is driving simply hold their pose.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "control/joint_pd_controller.h"
#include "control/joint_trajectory.h"
#include "control/nominal_dynamics.h"
#include "runner/scenario/scenario.h"
#include "sim/world.h"

namespace testbed::runner {

class RobotServo {
 public:
  /// `nominal_mjcf`: the model file the controller believes in (no injected
  /// errors, no scenario objects); `description`: what it knows of the robot
  /// (gains, limits, names; the scenario's, see Scenario::Robot). Both must
  /// outlive the servo.
  RobotServo(const sim::RobotBinding& robot, const models::RobotDescription& description,
             const std::string& nominal_mjcf);

  const sim::RobotBinding& robot() const { return *robot_; }

  /// Replaces gains (empty vectors restore the description's) and feedforward.
  void Configure(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, Feedforward feedforward);
  /// Holds the robot where it is now, at rest.
  void HoldCurrent(const sim::World& world);
  /// Reference to track from the next control tick on.
  control::JointReference& reference() { return reference_; }

  /// Reads the encoders, computes the torque and writes it to the actuators.
  void Update(sim::World& world);

 private:
  const sim::RobotBinding* robot_;
  const models::RobotDescription* description_;
  control::NominalDynamics dynamics_;
  std::unique_ptr<control::JointPdController> pd_;
  Feedforward feedforward_ = Feedforward::kGravity;
  control::JointReference reference_;
  Eigen::VectorXd q_, dq_, zero_, tau_ff_, tau_;
};

}  // namespace testbed::runner
