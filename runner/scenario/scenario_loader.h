#pragma once
// Scenario files → Scenario: strict validation with one precise message.

#include <string>
#include <vector>

#include "runner/scenario/scenario.h"

namespace testbed::runner {

/// Loads and validates a scenario file, with the files it extends and the
/// `overrides` ("key.path=value", see scenario_document.h). Throws
/// ScenarioError (file:line:column, key path, what was expected) on the
/// first problem found. `point` are overrides of one point of a sweep,
/// applied after `overrides` and named "sweep key.path=value" in messages.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {},
                      const std::vector<std::string>& point = {});

}  // namespace testbed::runner
