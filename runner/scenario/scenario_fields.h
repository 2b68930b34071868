#pragma once
// Fields many step and world-feature parsers read the same way.

#include <string>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

/// Reads `key` (default "robot") as a robot of the catalog that the scenario
/// lists under `robots`; fails naming it otherwise.
std::string ReadScenarioRobot(MapReader& reader, const Scenario& scenario,
                              const std::string& key = "robot");

/// Reads `key` as the name of a sensor declared under world.sensors.
std::string ReadSensorName(MapReader& reader, const Scenario& scenario, const std::string& key);

}  // namespace testbed::runner
