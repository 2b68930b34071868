#pragma once
// Things a scenario adds to the simulated world beyond static objects:
// injected errors (`world.errors`) and sensors (`world.sensors`). Each entry
// has a `type`; each type lives in its own file and is listed once in
// world_feature_types.cc, like step types.
//
// An injection rewrites the simulated robot (sim/) and records what it did in
// the run's Truth, for scoring only; a sensor publishes what an estimator may
// know of it as an artifact ("sensor:<name>") and its true pose in the Truth.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "runner/scenario/yaml_reader.h"

namespace testbed::sim {
class World;
}

namespace testbed::runner {

class RunContext;
class Truth;
struct Scenario;

class WorldFeature {
 public:
  virtual ~WorldFeature() = default;
  /// Applied once, in file order (errors first, then sensors), after the
  /// world is loaded and before any step runs; draws its randomness from
  /// `rng`, the entry's own named stream, and records what it injects in
  /// `truth`.
  virtual void Apply(RunContext& context, std::mt19937_64& rng, Truth& truth) const = 0;
  /// What `validate` can check against the loaded (unmodified) world before
  /// anything runs: that the model has what the entry needs. Throws
  /// ScenarioError naming the entry's key.
  virtual void CheckWorld(const sim::World& /*world*/) const {}
};

/// A parsed `world.errors` / `world.sensors` entry and the name of its random
/// stream: "world.<list>.<type>.<robot or name>", so that adding or moving
/// another entry leaves its draws unchanged.
struct WorldFeatureEntry {
  std::string stream;
  /// `seed: N` on the entry: its draws come from seed N instead of the run's
  /// seed, so the entry is the same (the same physical robot, the same
  /// tracker placement) whatever --seed or Monte Carlo trial is run.
  std::optional<std::uint64_t> fixed_seed;
  std::shared_ptr<const WorldFeature> feature;
};

struct WorldFeatureType {
  std::string type;
  std::string summary;
  /// Reads the entry's keys (other than type); robots and objects are known.
  std::unique_ptr<WorldFeature> (*parse)(MapReader& reader, const Scenario& scenario);
  /// The keys `parse` reads (see StepTypeInfo::keys).
  KeyTable keys;
};

const std::vector<WorldFeatureType>& ErrorTypes();
/// The keys every entry has (type, name, seed), read by ParseWorldFeatures.
const KeyTable& WorldFeatureCommonKeys();
const std::vector<WorldFeatureType>& SensorTypes();

/// Parses the `world.<list_name>` list (errors or sensors); unknown types
/// fail with the list of known ones.
std::vector<WorldFeatureEntry> ParseWorldFeatures(const YamlValue& list,
                                                  const std::string& list_name,
                                                  const std::vector<WorldFeatureType>& types,
                                                  const Scenario& scenario);

}  // namespace testbed::runner
