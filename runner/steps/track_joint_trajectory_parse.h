#pragma once
// Parsing of `type: track_joint_trajectory` steps.

#include <string>
#include <vector>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

StepConfig ParseTrackJointTrajectory(MapReader& reader, const Scenario& scenario);
std::vector<std::string> TrackJointTrajectoryMetrics();

}  // namespace testbed::runner
