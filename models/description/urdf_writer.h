#pragma once
// Writes a robot description's kinematic chain as a URDF, the format the rest
// of a robot stack reads (MoveIt, Pinocchio, a driver's robot_description):
// one revolute joint per chain joint, its <origin> the chain's constant parts
// between two joints, and fixed joints for the flange. What it carries:
//  - links named by the description's MJCF bodies (the base body, then
//    link_bodies), joints by its MJCF hinges, the flange as
//    `<robot>_flange` (the chain's tool frame);
//  - per joint: axis z of the joint frame, lower/upper, velocity and effort
//    from the description's limits;
//  - no inertias and no geometry (the description has neither; the MJCF
//    holds them), so a MuJoCo compile of the file needs the `<mujoco>`
//    compiler element it carries (boundmass/boundinertia, fusestatic off so
//    the flange stays a body).
// Numbers are the shortest decimals that read back as the same doubles.

#include <string>
#include <vector>

#include "models/kinematics/robot_description.h"

namespace testbed::models {

struct UrdfWriteOptions {
  /// Lines written first as an XML comment (e.g. where the model came from).
  std::vector<std::string> header_comments;
};

/// The URDF text of `robot`: its chain from the base body to the flange.
std::string FormatUrdf(const RobotDescription& robot, const UrdfWriteOptions& options = {});

/// The name FormatUrdf gives the flange link.
std::string UrdfFlangeLink(const RobotDescription& robot);

}  // namespace testbed::models
