#include "runner/steps/calibration/model_export.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "models/description/mjcf_writer.h"
#include "models/description/robot_catalog.h"
#include "models/description/robot_file_writer.h"
#include "models/description/urdf_writer.h"
#include "runner/report/report.h"

namespace testbed::runner {

std::string ExportCalibratedModel(RunContext& context, const ModelExport& model) {
  if (context.output_dir().empty()) return "";
  const Scenario& scenario = context.scenario();
  models::RobotDescription robot = scenario.Robot(model.robot);
  if (model.chain.num_joints() != robot.num_joints()) {
    throw std::runtime_error("step '" + model.step + "': the identified chain has " +
                             std::to_string(model.chain.num_joints()) + " joints, the " +
                             model.robot + " " + std::to_string(robot.num_joints()));
  }
  // A bundled file is named as in the repository, so that the header does
  // not depend on where the checkout lives.
  std::string copied_from = robot.source_file;
  const std::string bundled_dir = models::RobotsDirectory() + "/";
  if (copied_from.starts_with(bundled_dir)) {
    copied_from = "models/robots/" + copied_from.substr(bundled_dir.size());
  }
  robot.chain = model.chain;

  models::RobotFileWriteOptions options;
  options.header_comments = {
      "Calibrated " + model.robot + ", written by testbed run: scenario " + scenario.file + " (" +
          scenario.name + "), step " + model.step + " (" + model.type + "), seed " +
          std::to_string(context.seed()) + ".",
      "kinematics: identified (base in the " + robot.base_body +
          " frame); everything else copied from " + copied_from + ".",
      "Load it with robots: [{name: " + model.robot + ", description: <this file>}]."};
  for (const std::string& note : model.notes) options.header_comments.push_back(note);

  // The same chain as a URDF, for the rest of a robot stack.
  models::UrdfWriteOptions urdf;
  urdf.header_comments = {options.header_comments[0],
                          "Kinematics and joint limits only: the inertias and shapes stay in "
                          "the robot's MJCF.",
                          "The flange is the link " + models::UrdfFlangeLink(robot) + "."};
  for (const std::string& note : model.notes) urdf.header_comments.push_back(note);

  const std::filesystem::path dir = std::filesystem::path(context.output_dir()) / "models";
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / (model.step + "_" + model.robot)).string();
  const std::string path = stem + ".yaml";
  WriteFileAtomically(path, models::FormatRobotDescription(robot, options));
  WriteFileAtomically(stem + ".urdf", models::FormatUrdf(robot, urdf));
  // And as an MJCF generated from the calibrated description (capsules and
  // masses by the writer's rule unless the description declares them), for
  // a simulator that should move as the calibrated robot does.
  models::MjcfWriteOptions mjcf;
  mjcf.header_comments = {options.header_comments[0],
                          "Generated from the calibrated description: the kinematics are the "
                          "identified ones; shapes and masses follow the description's mjcf: "
                          "block or the writer's rule, not the robot's own MJCF."};
  WriteFileAtomically(stem + ".xml", models::FormatMjcf(robot, mjcf));
  if (context.verbose()) {
    std::printf("[%s] calibrated model: %s (and .urdf, .xml)\n", model.step.c_str(), path.c_str());
    std::fflush(stdout);
  }
  return path;
}

}  // namespace testbed::runner
