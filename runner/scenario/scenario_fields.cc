#include "runner/scenario/scenario_fields.h"

#include <algorithm>

namespace testbed::runner {

std::string ReadScenarioRobot(MapReader& reader, const Scenario& scenario, const std::string& key) {
  const YamlValue value = reader.Required(key);
  const std::string robot = value.AsString();
  if (std::find(scenario.robots.begin(), scenario.robots.end(), robot) == scenario.robots.end()) {
    value.Fail("robot '" + robot + "' is not listed under the scenario's 'robots'");
  }
  return robot;
}

std::string ReadSensorName(MapReader& reader, const Scenario& scenario, const std::string& key) {
  const YamlValue value = reader.Required(key);
  const std::string name = value.AsString();
  const auto& names = scenario.world.sensor_names;
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    value.Fail("no sensor named '" + name + "' under world.sensors");
  }
  return name;
}

}  // namespace testbed::runner
