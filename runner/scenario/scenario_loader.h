#pragma once
// Scenario files → Scenario: strict validation with one precise message.

#include <string>

#include "runner/scenario/scenario.h"

namespace testbed::runner {

/// Loads and validates a scenario file. Throws ScenarioError (file:line:column,
/// key path, what was expected) on the first problem found.
Scenario LoadScenario(const std::string& path);

}  // namespace testbed::runner
