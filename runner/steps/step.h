#pragma once
// A step of a scenario: parsed from its YAML map, validated, then run against
// the world. Each step type lives in its own file and is listed once in
// step_types.cc.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

class RunContext;
struct Scenario;

class Step {
 public:
  virtual ~Step() = default;
  /// Runs the step; metrics are recorded as `<name>.<metric>` through
  /// context.SetMetric. Throws on a run that cannot complete.
  virtual void Run(const std::string& name, RunContext& context) const = 0;
  /// Checks the names the step gives the model (sites, cameras) against the
  /// compiled model, so that `validate` catches them before anything runs.
  /// Throws ScenarioError at the key that named what is missing.
  virtual void CheckModel(const mjModel& /*model*/) const {}
};

struct StepTypeInfo {
  std::string type;
  std::string summary;
  /// Metric names without the "<step>." prefix (a trailing '*' stands for
  /// any suffix, for per-parameter metrics), with their units and meanings.
  std::vector<MetricDoc> metrics;
  /// Reads the step's keys (other than name and type) from `reader`; the
  /// scenario's robots and world are already parsed. Throws ScenarioError.
  std::unique_ptr<Step> (*parse)(MapReader& reader, const Scenario& scenario);
  /// The keys `parse` reads; the reader checks every one against this table
  /// (owner and the shared name/type are filled in by StepTypes()).
  KeyTable keys;
};

}  // namespace testbed::runner
