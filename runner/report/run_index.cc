#include "runner/report/run_index.h"

#include <sstream>

#include "runner/report/html.h"

namespace testbed::runner {

IndexEntry IndexEntryOf(const Report& report, const std::string& folder,
                        const std::vector<PageStep>& steps) {
  IndexEntry e;
  e.scenario = report.scenario;
  e.description = report.description;
  e.folder = folder;
  e.verdict = report.passed ? "PASSED" : "FAILED";
  auto count = [&e](const std::vector<ExpectationResult>& expectations, const std::string& at) {
    for (const ExpectationResult& x : expectations) {
      ++e.expectations;
      if (x.passed) continue;
      ++e.missed;
      std::string line = at;
      line += x.judged.empty() ? x.metric : x.judged;
      line += " = ";
      line += x.value ? FormatValue(*x.value) : "not produced";
      line += " (" + Bound(x) + ")";
      e.missed_expectations.push_back(line);
    }
  };
  count(report.expectations, "");
  for (size_t p = 0; p < report.points.size(); ++p) {
    count(report.points[p].expectations, "point " + std::to_string(p) + ": ");
  }
  for (const PageStep& step : steps) {
    for (const std::string& metric : HeadlineMetrics(step.type)) {
      const std::string name = step.name + "." + metric;
      const auto value = report.metrics.find(report.trials > 1 ? name + ".mean" : name);
      if (value == report.metrics.end()) continue;
      const std::optional<MetricMeaning> m = MeaningOf(steps, name);
      std::string line = name;
      line += report.trials > 1 ? " (mean) = " : " = ";
      line += FormatValue(value->second);
      if (m && !m->unit.empty()) line += " " + m->unit;
      e.headlines.push_back(line);
    }
  }
  return e;
}

std::string RunIndexHtml(const std::vector<IndexEntry>& entries) {
  std::ostringstream os;
  int passed = 0;
  for (const IndexEntry& e : entries) passed += e.verdict == "PASSED";
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
     << "<title>testbed run: " << entries.size() << " scenarios</title>\n"
     << HtmlStyle() << "</head><body>\n<h1>" << entries.size() << " scenarios, " << passed
     << " passed</h1>\n<table class=\"index\"><tr><th>scenario</th><th>verdict</th>"
        "<th>expectations missed</th><th>headline</th><th>description</th></tr>\n";
  for (const IndexEntry& e : entries) {
    const bool ok = e.verdict == "PASSED";
    const bool complete = ok || e.verdict == "FAILED";
    os << "<tr><td>";
    if (complete) os << "<a href=\"" << HtmlEscape(e.folder) << "/index.html\">";
    os << HtmlEscape(e.scenario) << (complete ? "</a>" : "") << "</td><td class=\""
       << (ok ? "ok" : "missed") << "\">" << HtmlEscape(e.verdict) << "</td><td>";
    if (complete) os << e.missed << " of " << e.expectations;
    for (const std::string& m : e.missed_expectations) os << "<br>" << HtmlEscape(m);
    os << "</td><td>";
    for (size_t h = 0; h < e.headlines.size(); ++h) {
      os << (h ? "<br>" : "") << HtmlEscape(e.headlines[h]);
    }
    os << "</td><td>" << HtmlEscape(e.description) << "</td></tr>\n";
  }
  os << "</table>\n</body></html>\n";
  return os.str();
}

void WriteRunIndex(const std::string& dir, const std::vector<IndexEntry>& entries) {
  WriteFileAtomically(dir + "/index.html", RunIndexHtml(entries));
}

}  // namespace testbed::runner
