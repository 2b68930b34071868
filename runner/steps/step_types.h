#pragma once
// The registry of step types a scenario may use.

#include <string>
#include <vector>

#include "runner/steps/step.h"

namespace testbed::runner {

const std::vector<StepTypeInfo>& StepTypes();
/// The keys every step has (name, type), read by the scenario loader.
const KeyTable& StepCommonKeys();
/// nullptr if unknown.
const StepTypeInfo* FindStepType(const std::string& type);
/// True if `metric` (without the step prefix) is one `info` produces.
bool StepProducesMetric(const StepTypeInfo& info, const std::string& metric);
/// The documentation of `metric` (without the step prefix), or nullptr.
const MetricDoc* FindMetricDoc(const StepTypeInfo& info, const std::string& metric);

}  // namespace testbed::runner
