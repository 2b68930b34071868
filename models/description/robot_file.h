#pragma once
// Reads one robot description file (models/robots/<name>.yaml; see
// models/robots/README.md for the keys) into a models::RobotDescription,
// strictly: an unknown key, a wrong type or a wrong length is one
// RobotFileError naming file:line:column and the key.

#include <string>

#include "models/description/robot_file_error.h"
#include "models/kinematics/robot_description.h"

namespace testbed::models {

/// Loads the description at `path` (e.g. a calibrated copy of a bundled file).
RobotDescription LoadRobotDescription(const std::string& path);

}  // namespace testbed::models
