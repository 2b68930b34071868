#pragma once
// A calibration step's identified robot as a description file: the
// scenario's description of the robot with the kinematics replaced by the
// identified ones (limits, servo, MJCF names, home copied), written to
// DIR/models/<step>_<robot>.yaml, where a later scenario can load it with
// `robots: [{name: <robot>, description: <file>}]`, and the same chain as
// DIR/models/<step>_<robot>.urdf for MoveIt, Pinocchio or a driver
// (models/description/urdf_writer.h).

#include <string>
#include <vector>

#include "models/kinematics/kinematic_chain.h"
#include "runner/run/run_context.h"

namespace testbed::runner {

struct ModelExport {
  std::string step;   ///< the producing step's name
  std::string type;   ///< its type, for the file's header
  std::string robot;  ///< a robot the scenario lists
  /// The identified chain, based in the robot's base body frame (as every
  /// description's chain is).
  models::KinematicChain chain{std::vector<models::JointGeometry>{}};
  /// Extra header comment lines (e.g. what the file leaves out).
  std::vector<std::string> notes;
};

/// Writes the file atomically (temp + rename) and prints its path; returns
/// the path, or "" when the run writes no files (context.output_dir() empty).
/// Call only once the step has succeeded. Throws std::runtime_error when the
/// file cannot be written.
std::string ExportCalibratedModel(RunContext& context, const ModelExport& model);

}  // namespace testbed::runner
