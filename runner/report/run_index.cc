#include "runner/report/run_index.h"

#include <sstream>

#include "runner/report/html.h"

namespace testbed::runner {

IndexEntry IndexEntryOf(const Report& report, const std::string& folder) {
  IndexEntry e{report.scenario, report.description, folder, report.passed ? "PASSED" : "FAILED"};
  auto count = [&e](const std::vector<ExpectationResult>& expectations) {
    for (const ExpectationResult& x : expectations) {
      ++e.expectations;
      e.missed += !x.passed;
    }
  };
  count(report.expectations);
  for (const PointReport& p : report.points) count(p.expectations);
  return e;
}

std::string RunIndexHtml(const std::vector<IndexEntry>& entries) {
  std::ostringstream os;
  int passed = 0;
  for (const IndexEntry& e : entries) passed += e.verdict == "PASSED";
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
     << "<title>testbed run: " << entries.size() << " scenarios</title>\n"
     << HtmlStyle() << "</head><body>\n<h1>" << entries.size() << " scenarios, " << passed
     << " passed</h1>\n<table><tr><th>scenario</th><th>verdict</th><th>expectations "
        "missed</th><th>description</th></tr>\n";
  for (const IndexEntry& e : entries) {
    const bool ok = e.verdict == "PASSED";
    const bool complete = ok || e.verdict == "FAILED";
    os << "<tr><td>";
    if (complete) os << "<a href=\"" << HtmlEscape(e.folder) << "/index.html\">";
    os << HtmlEscape(e.scenario) << (complete ? "</a>" : "") << "</td><td class=\""
       << (ok ? "ok" : "missed") << "\">" << HtmlEscape(e.verdict) << "</td><td>";
    if (complete) os << e.missed << " of " << e.expectations;
    os << "</td><td>" << HtmlEscape(e.description) << "</td></tr>\n";
  }
  os << "</table>\n</body></html>\n";
  return os.str();
}

void WriteRunIndex(const std::string& dir, const std::vector<IndexEntry>& entries) {
  WriteFileAtomically(dir + "/index.html", RunIndexHtml(entries));
}

}  // namespace testbed::runner
