#pragma once
// A scenario file as one YAML document, before it is read into a Scenario:
// the files it `extends:` merged under it, then `--set key.path=value`
// overrides applied on top, every node still knowing its source.
//
// Merge rules (the extending file wins):
// - maps merge key by key, recursively;
// - a list whose items all have a `name` (steps, world.objects,
//   world.sensors) merges item by item: an item with a known name merges into
//   that item, a new name is appended;
// - any other value (scalars, other lists such as world.errors or a sweep
//   list) replaces the base's value as a whole.
// Override paths address map keys with '.', list items by index
// (`steps[0].poses` or `steps.0.poses`) or, in named lists, by name
// (`steps.calibration.poses`). The value is YAML (`--set seed=3`,
// `--set 'steps.track.segment_durations_s=[1, 2]'`).

#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "runner/scenario/source_map.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

struct ScenarioDocument {
  std::string file;  ///< the scenario file as given
  YAML::Node root;
  std::shared_ptr<SourceMap> sources;

  YamlValue Root() const { return YamlValue(root, "", sources); }
};

/// Reads `file` and what it extends, then applies `overrides`
/// ("key.path=value"). Throws ScenarioError naming the file (or the option),
/// line, key and what was expected. `point` are further overrides, one sweep
/// point's values, labelled "sweep key.path=value" in messages.
ScenarioDocument LoadScenarioDocument(const std::string& file,
                                      const std::vector<std::string>& overrides = {},
                                      const std::vector<std::string>& point = {});

/// The document as YAML text (block style where the file had it); the same
/// document always gives the same bytes.
std::string DumpDocument(const YAML::Node& root);

}  // namespace testbed::runner
