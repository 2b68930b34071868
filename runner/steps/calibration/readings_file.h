#pragma once
// `readings: FILE` for every estimating step: the file (relative to the
// scenario) is read and parsed whole at load, so that a malformed one stops
// the run before anything is written, and the resolved document names it
// absolutely, so that a dump validates anywhere (as world.model does). A
// measuring run writes what its estimator saw to DIR/readings/<step>.csv.

#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "models/description/text_file.h"
#include "runner/scenario/scenario_fields.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

class RunContext;

/// Writes `text` as DIR/readings/<step>.csv (nothing without an output
/// folder); returns the path, or "".
std::string WriteStepReadingsFile(RunContext& context, const std::string& step,
                                  const std::string& text);

/// Reads the file `key` names into `*path` (resolved) and returns
/// parse(text, path); a missing or unreadable file, or the parser's
/// std::runtime_error ("file:line: what"), fails at `key`.
template <class Parse>
auto ReadReadingsFile(const YamlValue& key, std::string* path, const Parse& parse) {
  *path = ResolvePath(key);
  std::string text, why;
  if (!models::IsRegularFile(*path)) key.Fail("no readings file '" + *path + "'");
  if (!models::ReadSmallTextFile(*path, &text, &why)) key.Fail(why);
  try {
    auto readings = parse(text, *path);
    YAML::Node(key.node()) = *path;
    return readings;
  } catch (const std::runtime_error& e) {
    key.Fail(e.what());
  }
}

}  // namespace testbed::runner
