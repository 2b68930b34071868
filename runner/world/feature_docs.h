#pragma once
// The key tables of each world.errors / world.sensors type
// (runner/world/docs/), one file per type beside its parser.

#include <vector>

#include "runner/scenario/key_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> RobotGeometryErrorsKeys();
std::vector<KeyDoc> JointEccentricityErrorsKeys();
std::vector<KeyDoc> RobotDynamicsErrorsKeys();
std::vector<KeyDoc> ThermalDriftErrorsKeys();
std::vector<KeyDoc> LaserTrackerSensorKeys();

}  // namespace testbed::runner
