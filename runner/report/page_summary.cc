#include "runner/report/page_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runner/report/html.h"

namespace testbed::runner {
namespace {

// "2.5 (25%)": the margin, and its share of the bound when the bound is not 0.
std::string MarginText(const ExpectationResult& e) {
  const double margin = ExpectationMargin(e);
  if (std::isnan(margin)) return "-";
  const double bound = e.max ? *e.max : *e.min;
  std::string text = FormatValue(margin);
  if (bound != 0.0) {
    char share[32];
    std::snprintf(share, sizeof(share), " (%.0f%%)", 100.0 * margin / std::abs(bound));
    text += share;
  }
  return text;
}

std::string Verdict(const ExpectationResult& e) {
  if (e.not_applicable) return "n/a";
  if (!e.value) return "MISSED (not produced)";
  return e.passed ? "ok" : "MISSED";
}

std::string UnitOf(const std::vector<PageStep>& steps, const std::string& metric) {
  const std::optional<MetricMeaning> m = MeaningOf(steps, metric);
  return m ? m->unit : "";
}

void ExpectationsTable(const Report& report, const std::vector<PageStep>& steps,
                       std::ostringstream& os) {
  std::vector<std::vector<std::string>> rows;
  for (const ExpectationResult& e : report.expectations) {
    const std::string& judged = e.judged.empty() ? e.metric : e.judged;
    rows.push_back({judged, e.value ? FormatValue(*e.value) : "-", UnitOf(steps, judged), Bound(e),
                    MarginText(e), Verdict(e)});
  }
  HtmlTable({"expectation", "value", "unit", "bound", "margin", "verdict"}, rows, os,
            "expectations");
}

// The headline metrics each step produced: one value, or under Monte Carlo
// the mean with the p05 – p95 range of the trials.
void HeadlinesTable(const Report& report, const std::vector<PageStep>& steps,
                    std::ostringstream& os) {
  const bool monte_carlo = report.trials > 1;
  std::vector<std::vector<std::string>> rows;
  for (const PageStep& step : steps) {
    for (const std::string& metric : HeadlineMetrics(step.type)) {
      const std::string name = step.name + "." + metric;
      const auto value = report.metrics.find(monte_carlo ? name + ".mean" : name);
      if (value == report.metrics.end()) continue;  // not produced (e.g. no truth)
      const std::optional<MetricMeaning> m = MeaningOf(steps, name);
      std::vector<std::string> row = {step.name, metric, FormatValue(value->second)};
      if (monte_carlo) {
        const auto p05 = report.metrics.find(name + ".p05");
        const auto p95 = report.metrics.find(name + ".p95");
        row.push_back(p05 != report.metrics.end() && p95 != report.metrics.end()
                          ? FormatValue(p05->second) + " – " + FormatValue(p95->second)
                          : "");
      }
      row.push_back(m ? m->unit : "");
      row.push_back(m ? m->definition : "");
      rows.push_back(row);
    }
  }
  if (rows.empty()) return;
  os << "<h2>Headline</h2>\n";
  std::vector<std::string> columns = {"step", "metric", monte_carlo ? "mean" : "value"};
  if (monte_carlo) columns.push_back("p05 – p95");
  columns.push_back("unit");
  columns.push_back("meaning");
  HtmlTable(columns, rows, os, "headlines");
}

// A study: each expectation over the sweep points, with how many met it and
// its worst point (the smallest margin; a point that did not produce the
// metric is the worst).
void StudyExpectationsTable(const Report& report, const std::vector<PageStep>& steps,
                            std::ostringstream& os) {
  const std::vector<ExpectationResult>& first = report.points.front().expectations;
  std::vector<std::vector<std::string>> rows;
  for (size_t e = 0; e < first.size(); ++e) {
    int met = 0, counted = 0;
    const PointReport* worst = nullptr;
    const ExpectationResult* worst_e = nullptr;
    double worst_margin = std::numeric_limits<double>::infinity();
    for (const PointReport& p : report.points) {
      if (e >= p.expectations.size()) continue;
      const ExpectationResult& x = p.expectations[e];
      ++counted;
      met += x.passed ? 1 : 0;
      const double margin = std::isnan(ExpectationMargin(x))
                                ? -std::numeric_limits<double>::infinity()
                                : ExpectationMargin(x);
      if (worst_e == nullptr || margin < worst_margin) {
        worst = &p;
        worst_e = &x;
        worst_margin = margin;
      }
    }
    if (worst_e == nullptr) continue;
    std::string label;
    for (size_t k = 0; k < report.sweep_keys.size() && k < worst->values.size(); ++k)
      label += (k == 0 ? "" : ", ") + report.sweep_keys[k] + " = " + worst->values[k];
    const std::string& judged = worst_e->judged.empty() ? worst_e->metric : worst_e->judged;
    rows.push_back({judged, std::to_string(met) + " of " + std::to_string(counted), label,
                    worst_e->value ? FormatValue(*worst_e->value) : "-", UnitOf(steps, judged),
                    Bound(*worst_e), MarginText(*worst_e)});
  }
  if (rows.empty()) return;
  os << "<h2>Expectations over the sweep points</h2>\n";
  HtmlTable({"expectation", "points met", "worst point", "value", "unit", "bound", "margin"}, rows,
            os, "expectations");
}

}  // namespace

double ExpectationMargin(const ExpectationResult& e) {
  if (!e.value) return std::numeric_limits<double>::quiet_NaN();
  double margin = std::numeric_limits<double>::infinity();
  if (e.max) margin = std::min(margin, *e.max - *e.value);
  if (e.min) margin = std::min(margin, *e.value - *e.min);
  return margin;
}

void SummaryBlockHtml(const Report& report, const std::vector<PageStep>& steps,
                      std::ostringstream& os) {
  os << "<section class=\"summary\" id=\"summary\">\n";
  const auto met = std::count_if(report.expectations.begin(), report.expectations.end(),
                                 [](const ExpectationResult& e) { return e.passed; });
  os << "<p><span class=\"verdict " << (report.passed ? "passed\">PASSED" : "failed\">FAILED")
     << "</span> ";
  if (!report.points.empty()) {
    const auto passed = std::count_if(report.points.begin(), report.points.end(),
                                      [](const PointReport& p) { return p.passed; });
    os << passed << " of " << report.points.size() << " sweep points met every expectation";
  } else {
    os << met << " of " << report.expectations.size() << " expectations met";
  }
  if (report.trials > 1) os << " over " << report.trials << " Monte Carlo trials";
  os << "</p>\n";
  if (report.points.empty()) {
    if (!report.expectations.empty()) {
      os << "<h2>Expectations</h2>\n";
      ExpectationsTable(report, steps, os);
    }
    HeadlinesTable(report, steps, os);
  } else {
    StudyExpectationsTable(report, steps, os);
  }
  os << "</section>\n";
}

void GroupedMetricTablesHtml(const std::map<std::string, double>& metrics,
                             const std::vector<ExpectationResult>& expectations,
                             const std::vector<PageStep>& steps, std::ostringstream& os) {
  // Rows in step order, then those of no documented step.
  std::vector<std::vector<std::vector<std::string>>> groups(steps.size() + 1);
  std::vector<std::string> last_metric(groups.size());
  for (const MetricRow& r : MetricTableRows(metrics, expectations)) {
    const std::optional<MetricMeaning> m = MeaningOf(steps, r.metric);
    const size_t group = m ? static_cast<size_t>(m->step - steps.data()) : steps.size();
    const std::string shown = m ? r.metric.substr(m->step->name.size() + 1) : r.metric;
    // A metric's Monte Carlo summaries are consecutive rows: one meaning.
    const bool repeated = m && last_metric[group] == m->metric;
    if (m) last_metric[group] = m->metric;
    groups[group].push_back({shown, r.value, m ? m->unit : "", r.expected, r.verdict,
                             m && !repeated ? m->definition : ""});
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty()) continue;
    os << "<h3>"
       << (g < steps.size() ? HtmlEscape(steps[g].name) + " <span class=\"note\">(" +
                                  HtmlEscape(steps[g].type) + ")</span>"
                            : std::string("other metrics"))
       << "</h3>\n";
    HtmlTable({"metric", "value", "unit", "expected", "verdict", "meaning"}, groups[g], os,
              "metrics");
  }
}

}  // namespace testbed::runner
