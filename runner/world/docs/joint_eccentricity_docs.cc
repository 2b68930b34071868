// What `testbed describe joint_eccentricity` prints; the parser is checked
// against it.
#include "runner/world/feature_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> JointEccentricityErrorsKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots",
       "the simulated robot whose joints move with errors"},
      {"preset", "enum{none|seed_002}", "", "none", "",
       "seed_002: the KR5's measured motion errors D + A·sin(θ + φ) (seed 002 Tables 5–7, 6 "
       "joints); none: no periodic errors"},
      {"scale", "number", "", "1", "in [0, 100]",
       "factor on every offset and amplitude of the preset"},
      {"harmonics", "list of vector[5]", "", "", "",
       "extra terms [joint (from 1), error (0..4: dx dy dz ex ey), amplitude (mm for dx..dz, deg "
       "for ex, ey; at most 10), period_deg > 0, phase_rad]"},
      {"backlash_urad", "vector[n]", "µrad", "", "in [0, 100000]",
       "direction-dependent play per joint"},
      {"rest_scatter_urad", "vector[n]", "µrad", "", "in [0, 100000]",
       "σ of where each joint comes to rest, redrawn at every motion (the robot's repeatability)"},
  };
}

}  // namespace testbed::runner
