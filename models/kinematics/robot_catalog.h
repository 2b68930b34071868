#pragma once
// Nominal descriptions of the testbed's robots: the kinematic tables of the
// seeds, joint limits, and the names that tie them to the MJCF models.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/kinematic_chain.h"

namespace testbed::models {

/// One robot (or one arm of the YuMi) as the algorithms know it.
struct RobotDescription {
  std::string name;  ///< "panda", "kr5", "yumi_right" or "yumi_left"
  /// Nominal chain; its base frame is the MJCF body `base_body`.
  KinematicChain chain;
  std::string base_body;                    ///< MJCF body of the chain's base frame
  std::string flange_site;                  ///< MJCF site at the tool frame
  std::vector<std::string> joint_names;     ///< MJCF hinges, in chain order
  std::vector<std::string> actuator_names;  ///< MJCF torque motors, chain order
  Eigen::VectorXd q_min_rad;
  Eigen::VectorXd q_max_rad;
  Eigen::VectorXd dq_max_rad_s;
  Eigen::VectorXd tau_max_Nm;
  /// A collision-free rest pose inside the limits, where runs start.
  Eigen::VectorXd q_home_rad;
  /// MJCF sites of the laser-tracker reflectors on the last link (may be empty).
  std::vector<std::string> reflector_sites;

  int num_joints() const { return chain.num_joints(); }
};

/// Franka Emika Panda: Craig's modified DH as in seed 001 (0.333, 0.316,
/// 0.0825, −0.0825, 0.384, 0.088 m), flange 0.107 m along z7; Franka's limits.
const RobotDescription& Panda();
/// KUKA KR5 sixx R650: seed 002 Table 1 (DH, Hayati β on joint 2 since axes
/// 2 and 3 are parallel).
const RobotDescription& Kr5();
/// ABB YuMi IRB 14000 right arm: seed 004 Table 3.1 (DH) in the physical
/// joint order 1, 2, 7, 3, 4, 5, 6 with Table 3.2's limits.
const RobotDescription& YumiRight();
/// The YuMi's left arm: same table and limits, mirrored mounting.
const RobotDescription& YumiLeft();

/// All of the above, in a fixed order.
const std::vector<const RobotDescription*>& AllRobots();
/// Looks a robot up by name; throws std::invalid_argument naming the choices.
const RobotDescription& RobotByName(std::string_view name);

}  // namespace testbed::models
