#pragma once
// Error injection into the simulated robot's dynamics: the inertial
// parameters of its links, joint friction (Coulomb and viscous), rotor
// armature, a payload on the flange and, for models built with elastic
// joints, the joint stiffness and damping. Rewrites the loaded MuJoCo model
// only; a controller's nominal model is a separate model and stays nominal.

#include <vector>

#include <Eigen/Core>

#include "mujoco_adapter/mujoco_inertia.h"
#include "sim/world.h"

namespace testbed::sim {

/// The dynamics the simulated robot really has, per chain joint (the link
/// is the body the joint moves). Empty vectors leave the model's values.
struct ActualDynamics {
  std::vector<BodyInertia> links;       ///< without the payload
  Eigen::VectorXd coulomb_Nm;           ///< MuJoCo dof_frictionloss
  Eigen::VectorXd viscous_Nms_per_rad;  ///< dof_damping of the motor dof
  Eigen::VectorXd armature_kgm2;        ///< dof_armature of the motor dof (rotor)
  Payload payload;
  /// Elastic joints only (RobotBinding::elastic()): spring and damper
  /// between motor and link.
  Eigen::VectorXd stiffness_Nm_per_rad;
  Eigen::VectorXd elastic_damping_Nms_per_rad;
};

/// The robot's dynamics as the loaded model has them now (no payload).
ActualDynamics ReadDynamics(const World& world, const RobotBinding& robot);
/// Rewrites the model: link inertias (the last one with the payload), the
/// motor dofs' friction, damping and armature and, for elastic joints, the
/// springs. Recomputes MuJoCo's derived constants and the kinematics at the
/// current state. Throws std::invalid_argument for sizes that do not match
/// the robot or stiffness on a rigid robot.
void ApplyDynamics(World& world, const RobotBinding& robot, const ActualDynamics& actual);

/// Mounts `payload` on the flange of a robot whose links are `links` (what
/// ApplyDynamics or ReadDynamics gave): the operator changing the load.
void MountPayload(World& world, const RobotBinding& robot, const std::vector<BodyInertia>& links,
                  const Payload& payload);

/// Total mass of the bodies of the robot's links (payload included), kg.
double RobotMass(const World& world, const RobotBinding& robot);

}  // namespace testbed::sim
