#pragma once
// `world.errors: - type: joint_eccentricity`: joint eccentricities (seed 002
// §6: δx, δy, δz, εx, εy per joint as D + A·sin(θ + φ), optionally with
// higher harmonics) and backlash injected into one simulated robot through
// sim::JointEccentricity. `preset: seed_002` loads the seed's identified
// Tables 5–7 (KR5). The injected errors go into the run's Truth
// (Truth::Eccentricity), for scoring only.

#include <vector>

#include "runner/world/world_feature.h"
#include "sim/joint_eccentricity.h"

namespace testbed::runner {

WorldFeatureType JointEccentricityErrorsType();

/// Seed 002 Tables 5–7 (test 2) in SI units: D, A of δ in m (tables: mm);
/// D, A of ε in rad — the tables label them "mm", which cannot be right for
/// an angle; we read them as degrees, the reading that gives reflector
/// displacements of the size of the δ terms (0.1–0.3 mm); φ in rad.
std::vector<sim::JointMotionErrors> Seed002Eccentricities();

}  // namespace testbed::runner
