#include "runner/world/simulated_robot.h"

#include <cstdio>

#include "models/description/robot_catalog.h"
#include "runner/scenario/scenario_error.h"
#include "sim/model_agreement.h"

namespace testbed::runner {
namespace {

std::string Mm(double m) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g mm", 1e3 * m);
  return text;
}

}  // namespace

const models::RobotDescription& SimulatedDescription(const Scenario& scenario,
                                                     const sim::World& world,
                                                     const std::string& robot) {
  const sim::RobotBinding& binding = world.Robot(robot);
  const auto where_it = scenario.robot_where.find(robot);
  const SourceLocation where =
      where_it != scenario.robot_where.end() ? where_it->second : SourceLocation{scenario.file};
  const auto declared = scenario.simulated_descriptions.find(robot);
  if (declared != scenario.simulated_descriptions.end()) {
    // Declared: it must fit the model, and what the estimators know must be
    // a calibration of it.
    const models::RobotDescription& simulated = *declared->second;
    const double off = sim::FlangeDisagreement_m(world.model(), binding, simulated);
    if (off > kAgreement_m) {
      throw ScenarioError(where, "robots",
                          "the model's " + robot + " does not fit simulated_as " +
                              simulated.source_file + " (flange up to " + Mm(off) + " off)");
    }
    const models::RobotDescription& known = scenario.Robot(robot);
    const double apart = sim::FlangeDisagreement_m(world.model(), binding, known);
    if (apart > kCalibrationBound_m) {
      throw ScenarioError(where, "robots",
                          "the description file " + known.source_file + " puts the flange up to " +
                              Mm(apart) + " from simulated_as " + simulated.source_file +
                              ": it describes another arm, not a calibration of this one (a calibration "
                              "exported with a tracker not registered to the cell carries the "
                              "tracker's placement error in its base:)");
    }
    return simulated;
  }
  if (!models::IsBundledRobot(robot)) {
    // The user's own robot: its description is all there is.
    const models::RobotDescription& own = scenario.Robot(robot);
    const double off = sim::FlangeDisagreement_m(world.model(), binding, own);
    if (off > kAgreement_m) {
      throw ScenarioError(where, "robots",
                          "the model's " + robot + " does not fit its description file " +
                              own.source_file + " (flange up to " + Mm(off) +
                              " off): a robot of your own is simulated as its description "
                              "says, so give the description its MJCF is built from (for a "
                              "calibration of it, add simulated_as: that file)");
    }
    return own;
  }
  const models::RobotDescription& bundled = models::RobotByName(robot);
  const double off_bundled = sim::FlangeDisagreement_m(world.model(), binding, bundled);
  const auto loaded_it = scenario.loaded_descriptions.find(robot);
  if (loaded_it == scenario.loaded_descriptions.end()) {
    if (off_bundled > kAgreement_m) {
      throw ScenarioError(where, "robots",
                          "the model's " + robot + " does not fit the bundled " + robot +
                              " table (flange up to " + Mm(off_bundled) +
                              " off): give the arm's own description file "
                              "(robots: [{name, description}])");
    }
    return bundled;
  }
  const models::RobotDescription& loaded = *loaded_it->second;
  const double off_loaded = sim::FlangeDisagreement_m(world.model(), binding, loaded);
  if (off_loaded <= kAgreement_m) return loaded;
  if (off_bundled <= kAgreement_m) {
    if (off_loaded <= kCalibrationBound_m) return bundled;  // a calibration of this arm
    throw ScenarioError(where, "robots",
                        "the description file " + loaded.source_file +
                            " puts the flange up to " + Mm(off_loaded) + " from the model's " +
                            robot + " (which fits the bundled table): it describes another arm, "
                            "not a calibration of this one");
  }
  throw ScenarioError(where, "robots",
                      "the model's " + robot + " fits neither the description file " +
                          loaded.source_file + " (flange up to " + Mm(off_loaded) +
                          " off) nor the bundled table (" + Mm(off_bundled) + ")");
}

}  // namespace testbed::runner
