#include "runner/scenario/scenario_robots.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "models/description/robot_catalog.h"
#include "models/description/robot_file.h"
#include "models/description/text_file.h"
#include "runner/scenario/scenario_fields.h"

namespace testbed::runner {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The loaded description stands in for the bundled one only to the
// estimators: the world binds the bundled robot's MJCF names, so a file
// naming other bodies, joints or motors would describe another robot.
void CheckFitsBundled(const YamlValue& where, const models::RobotDescription& loaded,
                      const models::RobotDescription& bundled) {
  const std::string file = " (" + loaded.source_file + ")";
  if (loaded.name != bundled.name) {
    where.Fail("the file describes robot '" + loaded.name + "', expected '" + bundled.name + "'" +
               file);
  }
  if (loaded.num_joints() != bundled.num_joints()) {
    where.Fail("the file's chain has " + std::to_string(loaded.num_joints()) + " joints, the " +
               bundled.name + " in the model has " + std::to_string(bundled.num_joints()) + file);
  }
  auto same = [&](const std::string& key, const auto& a, const auto& b, const std::string& got,
                  const std::string& want) {
    if (a != b) {
      where.Fail("the file's mjcf." + key + " [" + got + "] do not bind to the model's " +
                 bundled.name + " [" + want + "]" + file);
    }
  };
  same("base_body", loaded.base_body, bundled.base_body, loaded.base_body, bundled.base_body);
  same("flange_site", loaded.flange_site, bundled.flange_site, loaded.flange_site,
       bundled.flange_site);
  same("joints", loaded.joint_names, bundled.joint_names, Join(loaded.joint_names),
       Join(bundled.joint_names));
  same("actuators", loaded.actuator_names, bundled.actuator_names, Join(loaded.actuator_names),
       Join(bundled.actuator_names));
  same("link_bodies", loaded.link_bodies, bundled.link_bodies, Join(loaded.link_bodies),
       Join(bundled.link_bodies));
}

std::shared_ptr<const models::RobotDescription> LoadDescription(
    const YamlValue& value, const models::RobotDescription* bundled, const std::string& name) {
  // Relative to the file that names it, like world.model; the resolved
  // document names it absolutely so that a dump validates anywhere.
  const std::string file = ResolvePath(value);
  if (!models::IsRegularFile(file)) value.Fail("description file not found: " + file);
  auto loaded =
      std::make_shared<const models::RobotDescription>(models::LoadRobotDescription(file));
  if (bundled) {
    CheckFitsBundled(value, *loaded, *bundled);
  } else if (loaded->name != name) {
    value.Fail("the file describes robot '" + loaded->name + "', expected '" + name + "' (" +
               loaded->source_file + ")");
  }
  YAML::Node(value.node()) = file;
  return loaded;
}

}  // namespace

void ParseRobots(const YamlValue& robots, Scenario* s) {
  for (const YamlValue& entry : robots.AsSequence()) {
    // (YamlValue is not reassigned: assigning a YAML::Node writes through.)
    std::optional<MapReader> map;
    if (entry.IsMap()) map.emplace(entry);
    const YamlValue name_value = map ? map->Required("name") : entry;
    const std::optional<YamlValue> description = map ? map->Optional("description") : std::nullopt;
    const std::optional<YamlValue> simulated_as =
        map ? map->Optional("simulated_as") : std::nullopt;
    if (map) map->Finish();
    const std::string name = name_value.AsString();
    // A name the catalog does not know is a robot of the user's own: its
    // description file says everything about it.
    const models::RobotDescription* bundled = nullptr;
    if (models::IsBundledRobot(name)) {
      bundled = &models::RobotByName(name);
    } else if (!description && !simulated_as) {
      try {
        models::RobotByName(name);
      } catch (const std::invalid_argument& e) {
        name_value.Fail(std::string(e.what()) +
                        "; a robot of your own needs its description file: robots: [{name: " +
                        name + ", description: FILE}]");
      }
    }
    if (std::find(s->robots.begin(), s->robots.end(), name) != s->robots.end()) {
      name_value.Fail("robot '" + name + "' is listed twice");
    }
    s->robots.push_back(name);
    s->robot_where[name] = name_value.where();
    if (description) s->loaded_descriptions[name] = LoadDescription(*description, bundled, name);
    if (simulated_as) {
      s->simulated_descriptions[name] = LoadDescription(*simulated_as, bundled, name);
      // Only the simulated arm given: the estimators know it as it is.
      if (!description) s->loaded_descriptions[name] = s->simulated_descriptions[name];
    }
  }
  if (s->robots.empty()) robots.Fail("expected at least one robot");
}

const models::RobotDescription& Scenario::Robot(std::string_view robot) const {
  const auto it = loaded_descriptions.find(std::string(robot));
  if (it != loaded_descriptions.end()) return *it->second;
  return models::RobotByName(robot);
}

const models::RobotDescription& Scenario::ModelRobot(std::string_view robot) const {
  const auto simulated = simulated_descriptions.find(std::string(robot));
  if (simulated != simulated_descriptions.end()) return *simulated->second;
  if (models::IsBundledRobot(robot)) return models::RobotByName(robot);
  return Robot(robot);
}

std::vector<const models::RobotDescription*> Scenario::OwnRobots() const {
  std::vector<const models::RobotDescription*> own;
  for (const std::string& robot : robots) {
    if (!models::IsBundledRobot(robot)) own.push_back(&ModelRobot(robot));
  }
  return own;
}

}  // namespace testbed::runner
