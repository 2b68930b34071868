#pragma once
// Keeps one simulated robot under joint control for the whole run: PD towards
// its current reference plus feedforward from the controller's own nominal
// model of the scene (shared by every servo: one inverse-dynamics pass per
// control tick serves all arms). Robots no step is driving simply hold their
// pose.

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
  /// `dynamics`: the controller's model of the scene (the nominal MJCF: no
  /// injected errors, no scenario objects), to which the servo binds its
  /// arm; `description`: what it knows of the robot (gains, limits, names;
  /// the scenario's, see Scenario::Robot). All must outlive the servo.
  RobotServo(const sim::RobotBinding& robot, const models::RobotDescription& description,
             control::NominalDynamics& dynamics);

  const sim::RobotBinding& robot() const { return *robot_; }

  /// Replaces gains (empty vectors restore the description's) and feedforward.
  void Configure(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, Feedforward feedforward);
  /// Holds the robot where it is now, at rest.
  void HoldCurrent(const sim::World& world);
  /// Reference to track from the next control tick on.
  control::JointReference& reference() { return reference_; }

  /// A control tick in two halves around one NominalDynamics::Solve() for
  /// every servo: reads the encoders and writes the motion whose torques the
  /// feedforward needs (returns false if it needs none) ...
  bool PrepareFeedforward(const sim::World& world);
  /// ... then reads its arm's torques (if it asked), adds the PD term and
  /// writes the torque to the actuators.
  void Apply(sim::World& world);
  /// Both halves for this servo alone (its own Solve()).
  void Update(sim::World& world);

 private:
  const sim::RobotBinding* robot_;
  const models::RobotDescription* description_;
  control::NominalDynamics* dynamics_;
  int arm_;
  std::unique_ptr<control::JointPdController> pd_;
  Feedforward feedforward_ = Feedforward::kGravity;
  control::JointReference reference_;
  Eigen::VectorXd q_, dq_, zero_, tau_ff_, tau_;
};

}  // namespace testbed::runner
