#pragma once
// Writes a models::RobotDescription as a description file in the format
// LoadRobotDescription reads (models/robots/README.md), e.g. a calibrated
// copy of a bundled robot. Numbers are written as the shortest decimal that
// reads back as the same double, and angles in radians, so that reading the
// file back gives the same limits and gains, and the same chain: exactly for
// a convention table, to a few units in the last place for `transforms` rows
// (their rotations pass through roll-pitch-yaw angles).

#include <string>
#include <vector>

#include "models/kinematics/robot_description.h"

namespace testbed::models {

struct RobotFileWriteOptions {
  /// Lines written first as `# ...` comments (e.g. where the model came from).
  std::vector<std::string> header_comments;
};

/// The file's text. A chain with a convention table is written as that table
/// (dh, mdh, hayati rows); one built by KinematicChain::FromTransforms as
/// `transforms` rows.
std::string FormatRobotDescription(const RobotDescription& robot,
                                   const RobotFileWriteOptions& options = {});

}  // namespace testbed::models
