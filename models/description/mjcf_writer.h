#pragma once
// An MJCF model of a robot written from its description file alone
// (`testbed mjcf FILE`), for a robot of one's own that has no MJCF: what the
// testbed simulates then is exactly what the file says. The model holds
//  - the chain: one body per link (the description's link_bodies), placed by
//    the chain's constant transforms, a hinge per joint (its limits), the
//    flange site at the tool frame, reflector sites at reflector_positions_m;
//  - collision shapes by a documented rule: per link a capsule from its
//    joint's origin to the next joint's (or the flange), radius
//    link_radius_m (default 0.045 m); a sphere of that radius where two
//    origins coincide (a spherical wrist); the base a cylinder of 1.5 radii
//    standing on a floor r + 1 cm below the base frame (so that a first
//    link starting at the base's origin clears it);
//  - masses: link_masses_kg, or the estimate density × capsule volume with
//    2000 kg/m³ (between an aluminium casting's 2700 and the hollow links'
//    fill; the bundled UR5e's published masses are 1.3-2.4× that estimate
//    for its long links, closer for the wrists); the inertia follows from
//    the capsule (MuJoCo, geom mass);
//  - joints with damping 1 N·m·s/rad and armature 0.1 kg·m² (assumptions
//    of the order of the bundled models'), torque motors of ±tau_max;
//  - a floor, lights, and a camera `<name>_view` looking at the robot from
//    2.5 reaches away.
// Numbers are written as the shortest decimals that read back exactly, so
// the model's kinematics are the chain's to rounding (tests: 1e-9 m).

#include <string>
#include <vector>

#include "models/kinematics/robot_description.h"

namespace testbed::models {

struct MjcfWriteOptions {
  std::vector<std::string> header_comments;  ///< written as an XML comment first
};

/// The MJCF text. Throws std::invalid_argument if the description lacks
/// names for its bodies, joints or motors, or gives reflector positions for
/// other than its reflector sites.
std::string FormatMjcf(const RobotDescription& robot, const MjcfWriteOptions& options = {});

/// The capsule radius FormatMjcf uses for `robot` (m).
double GeneratedLinkRadius(const RobotDescription& robot);

}  // namespace testbed::models
