// What `testbed describe robot_geometry` prints; the parser is checked
// against it.
#include "runner/world/feature_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> RobotGeometryErrorsKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots",
       "the simulated robot whose geometry is changed"},
      {"table", "map", "", "", "",
       "errors added to entries of the robot's DH / MDH / Hayati table"},
      {"table.*", "number", "m or rad", "", "in [-0.1, 0.1]",
       "a<j>, d<j> (m), alpha<j>, theta<j>, beta<j> (rad) with j the joint from 1: the error "
       "added to that entry"},
      {"joint_offsets_rad", "vector[n]", "rad", "(zeros)", "in [-0.1, 0.1]",
       "encoder zero offset per joint (the true angle is the reading plus it)"},
      {"base", "map", "", "", "", "error of the robot's base placement"},
      {"base.position_m", "vector[3]", "m", "", "in [-0.1, 0.1]", "base translation error"},
      {"base.rpy_deg", "vector[3]", "deg", "", "in [-5, 5]",
       "base rotation error (roll, pitch, yaw)"},
      {"reflectors_m", "list of vector[3]", "m", "",
       "in [-0.01, 0.01]; at most the reflector count",
       "seat offset of each reflector (flange frame), in the order of the robot's reflector sites"},
      {"random", "map", "", "", "",
       "Gaussian draws (from the entry's stream) on every parameter of the irreducible model, "
       "applied through that model so they are exactly representable"},
      {"random.translation_m", "number", "m", "0", "in [0, 0.01]",
       "σ of each link translation parameter"},
      {"random.rotation_rad", "number", "rad", "0", "in [0, 0.01]",
       "σ of each link rotation parameter"},
      {"random.joint_offset_rad", "number", "rad", "0", "in [0, 0.01]", "σ of each joint offset"},
      {"random.base_translation_m", "number", "m", "0", "in [0, 0.01]",
       "σ of each base translation parameter"},
      {"random.base_rotation_rad", "number", "rad", "0", "in [0, 0.01]",
       "σ of each base rotation parameter"},
      {"random.reflector_m", "number", "m", "0", "in [0, 0.01]",
       "σ of each reflector position parameter"},
  };
}

}  // namespace testbed::runner
