#pragma once
// `testbed describe`: what a scenario file may contain, printed from the key
// and metric tables the parsers are checked against (so it cannot drift).

#include <string>
#include <vector>

namespace testbed::runner {

/// Every type `DescribeType` knows: "scenario" (a file's top level), "world"
/// (its world: map), the step types, the world.errors and world.sensors
/// types, and "render" (a step's render: map).
std::vector<std::string> DescribableTypes();

/// The step types, error and sensor types with their summaries.
std::string DescribeOverview(bool markdown);

/// Every key (type, unit, default, range, meaning) and every metric (unit,
/// definition) of `type`. Throws std::invalid_argument naming the known
/// types when `type` is not one.
std::string DescribeType(const std::string& type, bool markdown);

/// The Markdown reference of every type (docs/scenario_keys.md).
std::string DescribeAllMarkdown();

/// The Markdown table of step types and their metrics (a README block).
std::string StepTypesMarkdownTable();
/// The Markdown table of world.errors / world.sensors types and their keys.
std::string WorldFeaturesMarkdownTable();

}  // namespace testbed::runner
