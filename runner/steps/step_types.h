#pragma once
// The step types a scenario may use: how each is parsed and which metrics it
// produces (so that `expect:` can be checked before anything runs).

#include <string>
#include <vector>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

struct StepTypeInfo {
  std::string type;
  std::string summary;
  std::vector<std::string> metrics;  ///< names without the "<step>." prefix
  /// Reads the step's keys (other than name and type) from `reader`.
  StepConfig (*parse)(MapReader& reader, const Scenario& scenario);
};

const std::vector<StepTypeInfo>& StepTypes();
/// nullptr if unknown.
const StepTypeInfo* FindStepType(const std::string& type);

}  // namespace testbed::runner
