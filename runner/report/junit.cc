#include "runner/report/junit.h"

#include "runner/report/html.h"

#include <sstream>

namespace testbed::runner {
namespace {

// The page's escaping, plus what XML needs beyond it: &apos;, and no control
// characters other than tab and newline (XML 1.0 allows none).
std::string Escape(const std::string& text) {
  std::string plain = text;
  for (char& c : plain) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') c = '?';
  }
  std::string out;
  for (const char c : HtmlEscape(plain))
    out += c == '\'' ? std::string("&apos;") : std::string(1, c);
  return out;
}

void AddExpectations(const std::vector<ExpectationResult>& expectations, const std::string& prefix,
                     JUnitSuite* suite) {
  for (const ExpectationResult& e : expectations) {
    JUnitCase c;
    const std::string judged = e.judged.empty() ? e.metric : e.judged;
    c.name = prefix + judged + " " + Bound(e);
    if (!e.value && !e.not_applicable) {
      c.failure = "metric " + judged + " was not produced";
    } else if (!e.passed) {
      c.failure = judged + " = " + FormatValue(*e.value) + ", expected " + Bound(e);
    }
    suite->cases.push_back(c);
  }
}

}  // namespace

JUnitSuite SuiteFromReport(const Report& report, const std::string& file) {
  JUnitSuite suite{report.scenario, file, {}};
  if (report.points.empty()) AddExpectations(report.expectations, "", &suite);
  for (size_t p = 0; p < report.points.size(); ++p) {
    std::string prefix = "point " + std::to_string(p) + " (";
    for (size_t k = 0; k < report.sweep_keys.size(); ++k)
      prefix += (k == 0 ? "" : ", ") + report.sweep_keys[k] + "=" + report.points[p].values[k];
    AddExpectations(report.points[p].expectations, prefix + "): ", &suite);
  }
  if (suite.cases.empty()) suite.cases.push_back({"ran", "", ""});
  return suite;
}

JUnitSuite SuiteForError(const std::string& name, const std::string& file,
                         const std::string& message) {
  return {name, file, {{"run", "", message}}};
}

std::string JUnitXml(const std::vector<JUnitSuite>& suites) {
  int tests = 0, failures = 0, errors = 0;
  for (const JUnitSuite& s : suites) {
    for (const JUnitCase& c : s.cases) {
      ++tests;
      failures += c.failure.empty() ? 0 : 1;
      errors += c.error.empty() ? 0 : 1;
    }
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<testsuites name=\"testbed\" tests=\"" << tests << "\" failures=\"" << failures
     << "\" errors=\"" << errors << "\">\n";
  for (const JUnitSuite& s : suites) {
    int f = 0, e = 0;
    for (const JUnitCase& c : s.cases) {
      f += c.failure.empty() ? 0 : 1;
      e += c.error.empty() ? 0 : 1;
    }
    os << "  <testsuite name=\"" << Escape(s.name) << "\" file=\"" << Escape(s.file)
       << "\" tests=\"" << s.cases.size() << "\" failures=\"" << f << "\" errors=\"" << e
       << "\">\n";
    for (const JUnitCase& c : s.cases) {
      os << "    <testcase classname=\"" << Escape(s.name) << "\" name=\"" << Escape(c.name)
         << "\"";
      if (c.failure.empty() && c.error.empty()) {
        os << "/>\n";
        continue;
      }
      os << ">\n";
      if (!c.failure.empty()) os << "      <failure message=\"" << Escape(c.failure) << "\"/>\n";
      if (!c.error.empty()) os << "      <error message=\"" << Escape(c.error) << "\"/>\n";
      os << "    </testcase>\n";
    }
    os << "  </testsuite>\n";
  }
  os << "</testsuites>\n";
  return os.str();
}

}  // namespace testbed::runner
