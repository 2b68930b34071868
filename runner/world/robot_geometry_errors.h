#pragma once
// `world.errors: - type: robot_geometry`: static geometric errors injected
// into one simulated robot — errors of its nominal table (lengths, twists,
// joint zero offsets), a base offset, displaced reflectors, and/or random
// errors drawn on the whole irreducible parameter set of seed 001's model.
// The actual geometry goes into the run's Truth (Truth::Geometry), for
// scoring only.

#include "runner/world/world_feature.h"

namespace testbed::runner {

WorldFeatureType RobotGeometryErrorsType();

}  // namespace testbed::runner
