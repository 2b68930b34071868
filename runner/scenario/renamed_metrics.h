#pragma once
// Metrics that were renamed, so that an expectation written for an earlier
// version keeps working: the loader judges it on the current name and warns
// (tests/compat/ holds scenario files of earlier versions that must run).

#include <string>

namespace testbed::runner {

/// The current name of `name` (a metric of a step of type `step_type`
/// without the "<step>." prefix, with or without a Monte Carlo summary
/// suffix), or "" when it was never renamed.
std::string CurrentMetricName(const std::string& step_type, const std::string& name);

}  // namespace testbed::runner
