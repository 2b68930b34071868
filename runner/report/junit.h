#pragma once
// JUnit XML for CI servers (GitLab, Jenkins, GitHub test reporters): one
// test case per expectation, so a CI page shows which metric missed which
// bound, and one per scenario that could not run. No timestamps or host
// names: the same results give the same bytes.

#include <string>
#include <vector>

#include "runner/report/report.h"

namespace testbed::runner {

struct JUnitCase {
  std::string name;
  std::string failure;  ///< non-empty: the case failed (a missed bound, a regression)
  std::string error;    ///< non-empty: the case could not be judged (bad input, a crash)
};

/// One scenario file (or one baseline comparison): a <testsuite>.
struct JUnitSuite {
  std::string name;  ///< the scenario's name
  std::string file;  ///< the scenario file, as given
  std::vector<JUnitCase> cases;
};

/// The report's expectations as cases named "<metric> <bound>" (under a sweep,
/// prefixed "point P (key=value, …): "). A scenario without expectations
/// still gets one case, "ran", so that it shows up.
JUnitSuite SuiteFromReport(const Report& report, const std::string& file);

/// A scenario that could not run (or be compared): one erroring case.
JUnitSuite SuiteForError(const std::string& name, const std::string& file,
                         const std::string& message);

/// <testsuites> over every suite.
std::string JUnitXml(const std::vector<JUnitSuite>& suites);

}  // namespace testbed::runner
