#pragma once
// `world.errors: - type: thermal_drift`: the links of one simulated robot
// grow as it warms up (sim::ThermalDrift), with the expansion coefficient
// and the temperature rise stated with their source. Listed after the
// robot's joint_eccentricity entry, if any (its hook rewrites the links).

#include "runner/world/world_feature.h"

namespace testbed::runner {

WorldFeatureType ThermalDriftErrorsType();

}  // namespace testbed::runner
