#include "runner/world/world_feature.h"

#include "runner/world/joint_eccentricity_errors.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/world/robot_geometry_errors.h"

namespace testbed::runner {

const std::vector<WorldFeatureType>& ErrorTypes() {
  // One line per injected-error type.
  static const std::vector<WorldFeatureType> types = {
      RobotGeometryErrorsType(),
      JointEccentricityErrorsType(),
  };
  return types;
}

const std::vector<WorldFeatureType>& SensorTypes() {
  // One line per sensor type.
  static const std::vector<WorldFeatureType> types = {
      LaserTrackerSensorType(),
  };
  return types;
}

std::vector<std::shared_ptr<const WorldFeature>> ParseWorldFeatures(
    const YamlValue& list, const std::vector<WorldFeatureType>& types, const Scenario& scenario) {
  std::vector<std::shared_ptr<const WorldFeature>> features;
  for (const YamlValue& entry : list.AsSequence()) {
    MapReader r(entry);
    const YamlValue type = r.Required("type");
    const std::string name = type.AsString();
    const WorldFeatureType* info = nullptr;
    std::string known;
    for (const WorldFeatureType& t : types) {
      if (t.type == name) info = &t;
      known += (known.empty() ? "" : ", ") + t.type;
    }
    if (info == nullptr) type.Fail("unknown type '" + name + "' (expected one of: " + known + ")");
    features.push_back(info->parse(r, scenario));
    r.Finish();
  }
  return features;
}

}  // namespace testbed::runner
