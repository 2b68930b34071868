// What `testbed describe robot_dynamics` prints; the parser is checked
// against it.
#include "runner/world/feature_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> RobotDynamicsErrorsKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots",
       "the simulated robot whose dynamics differ from the controllers' nominal model"},
      {"links", "list of map", "", "", "", "changes of single links"},
      {"links[].link", "integer", "", kRequired, "in [1, n]", "the link (its joint's number)"},
      {"links[].mass_kg", "number", "kg", "", "> 0", "the link's true mass (replaces the model's)"},
      {"links[].mass_relative", "number", "", "0", "in [-0.9, 10]",
       "relative mass change (0.1: 10 % heavier)"},
      {"links[].com_offset_m", "vector[3]", "m", "[0, 0, 0]", "in [-0.5, 0.5]",
       "centre-of-mass offset in the link frame"},
      {"links[].inertia_relative", "number", "", "0", "in [-0.9, 10]",
       "relative change of the rotational inertia"},
      {"random", "map", "", "", "", "uniform ± draws on every link (from the entry's stream)"},
      {"random.mass_relative", "number", "", "0", "in [0, 0.9]",
       "half-width of the relative mass change"},
      {"random.com_m", "number", "m", "0", "in [0, 0.1]",
       "half-width of each COM offset component"},
      {"random.inertia_relative", "number", "", "0", "in [0, 0.9]",
       "half-width of the relative inertia change"},
      {"coulomb_Nm", "vector[n]", "N·m", "(the model's)", "in [0, 100]",
       "true Coulomb friction per joint"},
      {"viscous_Nms_per_rad", "vector[n]", "N·m·s/rad", "(the model's)", "in [0, 1000]",
       "true viscous friction per joint"},
      {"armature_kgm2", "vector[n]", "kg·m²", "(the model's)", "in [0, 100]",
       "true rotor inertia (armature) per joint"},
      {"payload", "map", "", "", "", "a payload on the flange the controllers do not know"},
      {"payload.mass_kg", "number", "kg", kRequired, "in [0, 1000]", "payload mass"},
      {"payload.com_m", "vector[3]", "m", "[0, 0, 0]", "in [-2, 2]", "its COM in the flange frame"},
      {"payload.inertia_kgm2", "vector[3] | vector[6]", "kg·m²", "(a point mass)", "physical",
       "[ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz] about the COM"},
      {"stiffness_Nm_per_rad", "vector[n]", "N·m/rad", "(the model's)", "in [1, 1e8]",
       "true joint stiffness (models with elastic joints only)"},
      {"stiffness_random_relative", "number", "", "0", "in [0, 0.9]",
       "half-width of a uniform relative draw on each joint's stiffness (elastic models)"},
      {"elastic_damping_Nms_per_rad", "vector[n]", "N·m·s/rad", "(the model's)", "in [0, 10000]",
       "damping of the elastic joints (elastic models)"},
  };
}

}  // namespace testbed::runner
