// The index of a multi-scenario run says for each scenario what it missed
// (value against bound) and its headline numbers, not only a verdict.

#include "runner/report/run_index.h"

#include <gtest/gtest.h>

namespace testbed::runner {
namespace {

TEST(RunIndexTest, EachScenarioShowsWhatItMissedAndItsHeadline) {
  Report r;
  r.scenario = "pipeline";
  r.metrics = {{"go.joint_rms_rad", 0.004},
               {"go.joint_rms_gravity_only_rad", 0.005},
               {"go.goal_error_mm", 0.3}};
  r.expectations = {{"go.goal_error_mm", "go.goal_error_mm", std::nullopt, 0.1, 0.3, false},
                    {"go.joint_rms_rad", "go.joint_rms_rad", std::nullopt, 0.01, 0.004, true}};
  const IndexEntry e = IndexEntryOf(r, "pipeline", {{"go", "execute_trajectory"}});
  EXPECT_EQ(e.expectations, 2);
  EXPECT_EQ(e.missed, 1);
  EXPECT_EQ(e.missed_expectations, std::vector<std::string>{"go.goal_error_mm = 0.3 (<= 0.1)"});
  // In the type's headline order; what was not produced is left out.
  EXPECT_EQ(e.headlines, (std::vector<std::string>{"go.joint_rms_gravity_only_rad = 0.005 rad",
                                                   "go.joint_rms_rad = 0.004 rad",
                                                   "go.goal_error_mm = 0.3 mm"}));
  const std::string html = RunIndexHtml({e});
  EXPECT_NE(html.find("1 of 2<br>go.goal_error_mm = 0.3 (&lt;= 0.1)</td>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>go.joint_rms_gravity_only_rad = 0.005 rad<br>"), std::string::npos);
}

}  // namespace
}  // namespace testbed::runner
