#pragma once
// The robots the testbed knows: one description file per robot in
// models/robots/ (<name>.yaml), read once on first use. A malformed file is a
// RobotFileError naming file:line:column and the key.

#include <string>
#include <string_view>
#include <vector>

#include "models/description/robot_file.h"
#include "models/kinematics/robot_description.h"

namespace testbed::models {

/// The folder of the bundled description files.
std::string RobotsDirectory();

/// Every description in RobotsDirectory(), sorted by file name.
const std::vector<const RobotDescription*>& AllRobots();
/// Looks a robot up by name; throws std::invalid_argument naming the choices.
const RobotDescription& RobotByName(std::string_view name);
/// Whether the catalog has a robot of that name.
bool IsBundledRobot(std::string_view name);

/// Bundled robots that tests and benchmarks use by name.
inline const RobotDescription& Panda() { return RobotByName("panda"); }
inline const RobotDescription& Kr5() { return RobotByName("kr5"); }
inline const RobotDescription& YumiRight() { return RobotByName("yumi_right"); }
inline const RobotDescription& YumiLeft() { return RobotByName("yumi_left"); }

}  // namespace testbed::models
