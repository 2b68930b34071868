// What `testbed describe summarize_metrics` prints; the parser is checked
// against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> SummarizeMetricsKeys() {
  return {
      {"copy", "map", "", "", "", "new metric name → an earlier step's metric <step>.<metric>"},
      {"copy.*", "string", "", "", "<step>.<metric> of an earlier step",
       "the metric copied under this key's name"},
      {"ratio", "map", "", "", "", "new metric name → [numerator, denominator]"},
      {"ratio.*", "list of 2 strings", "", "", "<step>.<metric> of earlier steps",
       "numerator / denominator (a zero denominator stops the run)"},
  };
}

std::vector<MetricDoc> SummarizeMetricsMetrics() {
  return {
      {"*", "(the source's)", "one metric per copy or ratio entry, named by its key"},
  };
}

}  // namespace testbed::runner
