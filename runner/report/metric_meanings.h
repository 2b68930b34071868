#pragma once
// What a report's metric names mean, for the page a person reads: each
// metric's step, unit and definition from its step type's metric table (the
// table `testbed describe` prints), and the few metrics per step type that
// answer the step's question (its headline), shown first.

#include <optional>
#include <string>
#include <vector>

namespace testbed::runner {

/// A step of the scenario the report is of.
struct PageStep {
  std::string name;  ///< its metrics are <name>.<metric>
  std::string type;  ///< a step type (step_types.h)
};

/// The metrics (without the "<step>." prefix) of `step_type` that answer
/// its question, in the order the page shows them: the result next to its
/// honest baseline (before calibration, the nominal model, gravity
/// compensation, a platform that stands still). Empty for a type without.
const std::vector<std::string>& HeadlineMetrics(const std::string& step_type);

struct MetricMeaning {
  const PageStep* step = nullptr;
  std::string metric;      ///< without the step prefix and summary suffix
  std::string summary;     ///< a Monte Carlo summary's suffix ("mean", "p95", …) or ""
  std::string unit;        ///< "" for a count or a ratio
  std::string definition;  ///< one line
};

/// The meaning of `name` ("<step>.<metric>", or under Monte Carlo
/// "<step>.<metric>.<summary>"), or nullopt for a name no step documents.
std::optional<MetricMeaning> MeaningOf(const std::vector<PageStep>& steps, const std::string& name);

}  // namespace testbed::runner
