#pragma once
// The top of a report page, what a person reads first: the verdict, each
// expectation with its value, bound and margin, and the headline metrics of
// each step (metric_meanings.h) with units and one-line meanings. Then the
// full metric table, one table per step, with units and meanings.

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runner/report/metric_meanings.h"
#include "runner/report/report.h"

namespace testbed::runner {

/// How far a value is inside its bound (negative: outside), in the metric's
/// unit: bound − value for a max, value − bound for a min, the smaller of the
/// two for a range. NaN when the metric was not produced.
double ExpectationMargin(const ExpectationResult& e);

/// <section class="summary">: verdict line, expectations, headlines.
void SummaryBlockHtml(const Report& report, const std::vector<PageStep>& steps,
                      std::ostringstream& os);

/// The metric table of one run (or one sweep point), grouped by step, with
/// units and meanings; metrics no step documents come last.
void GroupedMetricTablesHtml(const std::map<std::string, double>& metrics,
                             const std::vector<ExpectationResult>& expectations,
                             const std::vector<PageStep>& steps, std::ostringstream& os);

}  // namespace testbed::runner
