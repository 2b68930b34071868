#pragma once
// Reads the kinematic chain of a URDF (parsed by urdfdom, the ROS reference
// parser) from a base link to a tip link, for a description file's `urdf:`
// block (models/robots/README.md). What it takes:
//  - revolute and continuous joints become the chain's joints, in order from
//    the base: A_i(q) = before_i · Rz(q) · after_i with before_i the fixed
//    joints' origins since the previous joint, the joint's <origin> and a
//    rotation taking z onto its <axis>, and after_i that rotation's inverse,
//    so the chain's frame after joint i is the URDF's child link frame;
//  - fixed joints are folded into the next joint's origin, and those after
//    the last joint into the tool: the tip link's frame is the flange;
//  - lower/upper, velocity and effort of each <limit> (NaN where the URDF
//    gives none: a continuous joint's range, a zero velocity or effort);
//  - each joint's moving mass: the child link's <inertial> mass plus the
//    links fixed to it (a link without one weighs nothing; NaN if none has).
// What it leaves: geometry, visuals and meshes (the MJCF writer gives each
// link a capsule), inertia tensors, dynamics, transmissions, gazebo tags and
// everything off the chain (e.g. a gripper's fingers).
// Refused, with one message "FILE:LINE: what" (a RobotFileError): a file
// urdfdom cannot parse, a missing base or tip link, a tip not below the
// base, several tips when none is named, a prismatic, planar or floating
// joint or a mimic joint on the chain, a zero axis, no joint at all.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/description/robot_file_error.h"
#include "models/kinematics/kinematic_chain.h"

namespace testbed::models {

struct UrdfChainOptions {
  std::string base_link;  ///< empty: the URDF's root link
  std::string tip_link;   ///< empty: the one leaf below the base
};

struct UrdfChain {
  std::string base_link, tip_link;
  /// Base at the base link's frame, tool at the tip link's frame.
  KinematicChain chain{std::vector<JointGeometry>{}};
  std::vector<std::string> joint_names;  ///< the chain's URDF joints, base first
  std::vector<std::string> link_names;   ///< each joint's child link
  /// Per joint, NaN where the URDF has no value.
  Eigen::VectorXd q_min_rad, q_max_rad, dq_max_rad_s, tau_max_Nm, link_masses_kg;
  /// Line of each chain joint's <joint> element, for messages.
  std::vector<int> joint_lines;
};

/// Reads the chain from `path`; throws RobotFileError.
UrdfChain ReadUrdfChain(const std::string& path, const UrdfChainOptions& options = {});

}  // namespace testbed::models
