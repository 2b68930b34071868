#pragma once
// Fields many step and world-feature parsers read the same way.

#include <string>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"
#include "models/dynamics/rigid_body.h"

namespace testbed::runner {

/// The path `value` names, absolute and normalised: a relative one is
/// relative to the file that wrote it (a base scenario's own folder for a
/// path it sets), or to the working directory for --set.
std::string ResolvePath(const YamlValue& value);

/// Reads `key` (default "robot") as a robot of the catalog that the scenario
/// lists under `robots`; fails naming it otherwise.
std::string ReadScenarioRobot(MapReader& reader, const Scenario& scenario,
                              const std::string& key = "robot");

/// Reads `key` as the name of a sensor declared under world.sensors.
std::string ReadSensorName(MapReader& reader, const Scenario& scenario, const std::string& key);

/// Reads what a step measuring with the laser tracker names: `robot` (a
/// robot of the scenario carrying reflectors), `tracker` (a declared
/// tracker) and `reflectors` (how many of its reflector sites are read;
/// `*reflectors` holds the default).
void ReadTrackerMeasurement(MapReader& reader, const Scenario& scenario, std::string* robot,
                            std::string* tracker, int* reflectors);

/// Reads a payload map {mass_kg, com_m (flange frame), inertia_kgm2 ([ixx,
/// iyy, izz] or six values, about the COM; default: a point mass)}.
models::Payload ReadPayload(const YamlValue& value);

}  // namespace testbed::runner
