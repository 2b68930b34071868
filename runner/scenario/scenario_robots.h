#pragma once
// The scenario's `robots:` list: each entry a robot name, or
// {name, description: file} to load a description file (e.g. a calibration's
// export) that the scenario's estimators and controllers use in place of the
// bundled one, while the simulated world keeps the bundled robot.

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

/// Fills scenario->robots and scenario->loaded_descriptions; fails naming
/// the entry (file:line:column: robots[i]...) on an unknown robot, a
/// duplicate, a missing file or a description that does not fit the robot.
void ParseRobots(const YamlValue& robots, Scenario* scenario);

}  // namespace testbed::runner
