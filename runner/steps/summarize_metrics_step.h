#pragma once
// `type: summarize_metrics`: names results of earlier steps for a report —
// copies (`copy: {new_name: step.metric}`) and ratios (`ratio: {new_name:
// [step.numerator, step.denominator]}`) — e.g. a pipeline comparing the
// nominal and the calibrated model. Checks at load time that the sources are
// metrics of earlier steps.

#include "runner/steps/step.h"

namespace testbed::runner {

StepTypeInfo SummarizeMetricsStepType();

}  // namespace testbed::runner
