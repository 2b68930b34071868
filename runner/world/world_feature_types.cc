#include "runner/world/world_feature.h"

#include <map>
#include <set>

#include "runner/world/joint_eccentricity_errors.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/world/robot_dynamics_errors.h"
#include "runner/world/robot_geometry_errors.h"
#include "runner/world/thermal_drift_errors.h"

namespace testbed::runner {

namespace {

WorldFeatureType Registered(WorldFeatureType info, const std::string& list) {
  info.keys.owner = list + " type " + info.type;
  info.keys.common = &WorldFeatureCommonKeys();
  return info;
}

}  // namespace

const KeyTable& WorldFeatureCommonKeys() {
  static const KeyTable keys{
      "every world.errors / world.sensors entry",
      {{"type", "string", "", kRequired, "a type of the list", "what the entry injects or adds"},
       {"name", "string", "", "", "unique in the list",
        "lets an extending scenario change or remove the entry by name (sensors need one: steps "
        "name their sensor)"},
       {"seed", "integer", "", "", "in [0, 2^53]",
        "the entry's draws come from this seed instead of the run's: the same entry whatever "
        "--seed or Monte Carlo trial"}}};
  return keys;
}

const std::vector<WorldFeatureType>& ErrorTypes() {
  // One line per injected-error type.
  static const std::vector<WorldFeatureType> types = {
      Registered(RobotGeometryErrorsType(), "error"),
      Registered(JointEccentricityErrorsType(), "error"),
      Registered(RobotDynamicsErrorsType(), "error"),
      Registered(ThermalDriftErrorsType(), "error"),
  };
  return types;
}

const std::vector<WorldFeatureType>& SensorTypes() {
  // One line per sensor type.
  static const std::vector<WorldFeatureType> types = {
      Registered(LaserTrackerSensorType(), "sensor"),
  };
  return types;
}

std::vector<WorldFeatureEntry> ParseWorldFeatures(const YamlValue& list,
                                                  const std::string& list_name,
                                                  const std::vector<WorldFeatureType>& types,
                                                  const Scenario& scenario) {
  std::vector<WorldFeatureEntry> features;
  std::map<std::string, int> uses;  // a stream name taken twice gets "#2", "#3", ...
  std::set<std::string> names;
  for (const YamlValue& entry : list.AsSequence()) {
    MapReader r(entry, &WorldFeatureCommonKeys());
    // Every entry may carry a `name` (sensors need one): it lets a scenario
    // that extends this one change or remove the entry by name.
    if (auto name = r.Optional("name")) {
      if (!names.insert(name->AsString()).second) {
        name->Fail("duplicate name '" + name->AsString() + "' in world." + list_name);
      }
    }
    const YamlValue type = r.Required("type");
    const std::string name = type.AsString();
    const WorldFeatureType* info = nullptr;
    std::string known;
    for (const WorldFeatureType& t : types) {
      if (t.type == name) info = &t;
      known += (known.empty() ? "" : ", ") + t.type;
    }
    if (info == nullptr) type.Fail("unknown type '" + name + "' (expected one of: " + known + ")");
    // What the entry is about (its robot or its name) keeps the stream
    // independent of the entry's position in the list.
    std::string stream = "world.";
    stream.append(list_name).append(".").append(name);
    for (const char* key : {"robot", "name"}) {
      if (entry.node()[key] && entry.node()[key].IsScalar()) {
        stream.append(".").append(entry.node()[key].Scalar());
        break;
      }
    }
    const int uses_of_stream = ++uses[stream];
    if (uses_of_stream > 1) stream.append("#").append(std::to_string(uses_of_stream));
    std::optional<std::uint64_t> fixed_seed;
    if (auto seed = r.Optional("seed")) {
      fixed_seed =
          static_cast<std::uint64_t>(seed->AsInteger(Range::Between(0, 9.007199254740992e15)));
    }
    r.UseKeys(&info->keys);
    features.push_back({stream, fixed_seed, info->parse(r, scenario)});
    // A robot's geometry is rebuilt whole from one entry: a second entry
    // would silently replace the first.
    if (name == "robot_geometry" && uses_of_stream > 1) {
      const YamlValue robot = r.Required("robot");
      robot.Fail("a second robot_geometry entry for robot '" + robot.AsString() +
                 "': its errors would replace the first entry's; give all of a robot's "
                 "geometry errors in one entry");
    }
    r.Finish();
  }
  return features;
}

}  // namespace testbed::runner
