// Events on the time plots: a series records instants and intervals, writes
// them beside its CSV, and the report page hands them to every plot over
// time_s (not to others); follow_head marks its trips, mode changes and the
// sensor's loss where they happen; the tracking steps mark their segment
// boundaries (waypoints, the motion's end) and the closest approach.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "runner/report/report_page.h"
#include "runner/report/series.h"
#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

// Runs a bundled scenario without rendering and returns the files of one
// series: `<stem>.events.csv` and, if asked, `<stem>.csv`.
std::string EventsOf(const std::string& scenario, const std::string& stem,
                     std::string* csv = nullptr) {
  const fs::path out = testbed::testing::FreshTempDir("series_events");
  const auto r = testbed::testing::RunCli("run --no-render --out " + out.string() + " " +
                                          testbed::testing::BundledScenario(scenario));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string events =
      testbed::testing::ReadTextFile(out / "series" / (stem + ".events.csv"));
  if (csv) *csv = testbed::testing::ReadTextFile(out / "series" / (stem + ".csv"));
  fs::remove_all(out);
  return events;
}

TEST(SeriesEventsTest, InstantsAndIntervalsAreWrittenBesideTheSeries) {
  Series s("safety_follow", {"time_s", "error_mm", "index"});
  s.Mark(2.0, "sensor lost");
  s.MarkSpan(2.5, 2.75, "contact, light");
  EXPECT_EQ(s.EventsCsv(), "start_s,end_s,event\n2,2,sensor lost\n2.5,2.75,contact; light\n");
  Series disabled("x_y", {"time_s"}, false);
  disabled.Mark(1.0, "trip");
  EXPECT_TRUE(disabled.events().empty());
}

TEST(SeriesEventsTest, EveryPlotOverTimeCarriesTheEventsAndNoOther) {
  Series s("safety_follow", {"time_s", "error_mm", "index"});
  for (int i = 0; i < 5; ++i) s.Append({0.5 * i, 1.0 * i, 1.0 * i});
  s.Plot({"Error (mm)", "time_s", {"error_mm"}});
  s.Plot({"Error by index (mm)", "index", {"error_mm"}});
  s.Mark(1.0, "trip: sensor_lost");
  PageContent content;
  content.series = {&s};
  const std::string html = ReportPageHtml(Report{}, content);
  const size_t first = html.find("\"title\":\"Error (mm)\"");
  const size_t second = html.find("\"title\":\"Error by index (mm)\"");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  const size_t events = html.find("\"events\":[[1.0,1.0,\"trip: sensor_lost\"]]");
  ASSERT_NE(events, std::string::npos) << html;
  EXPECT_GT(events, first);
  EXPECT_LT(events, second);
  EXPECT_EQ(html.find("\"events\"", second), std::string::npos);
}

TEST(SeriesEventsTest, FollowHeadMarksTheSensorLossAndItsTrip) {
  const std::string events = EventsOf("yumi_sensor_loss.yaml", "safety_follow");
  EXPECT_NE(events.find("\n2,2,sensor lost\n"), std::string::npos) << events;
  EXPECT_NE(events.find(",trip: sensor_lost\n"), std::string::npos) << events;
  EXPECT_NE(events.find(",mode: stopped\n"), std::string::npos) << events;
  EXPECT_LT(events.find("sensor lost"), events.find("trip: sensor_lost"));
}

// smoke_panda: three 1.5 s segments, then 0.25 s of settling.
TEST(SeriesEventsTest, TrackJointTrajectoryMarksEachWaypoint) {
  const std::string events = EventsOf("smoke_panda.yaml", "track_tracking");
  EXPECT_EQ(events,
            "start_s,end_s,event\n1.5,1.5,waypoint 2\n3,3,waypoint 3\n4.5,4.5,waypoint 4; "
            "settling\n");
}

// panda_planning: the executed motion's end and its closest approach, at
// the time the trajectory series holds its smallest true clearance.
TEST(SeriesEventsTest, ExecuteTrajectoryMarksTheMotionsEndAndTheClosestApproach) {
  std::string csv;
  const std::string events = EventsOf("panda_planning.yaml", "control_tracking", &csv);
  EXPECT_NE(events.find(",motion ends; settling\n"), std::string::npos) << events;
  const size_t closest = events.find(",closest approach\n");
  ASSERT_NE(closest, std::string::npos) << events;
  const size_t line = events.rfind('\n', closest) + 1;
  const double at_s = std::stod(events.substr(line));
  // The row of the smallest clearance_mm (the column before the last).
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  double smallest = 1e300, at_marked = -1.0;
  while (std::getline(rows, row)) {
    const size_t last = row.rfind(','), before = row.rfind(',', last - 1);
    const double clearance = std::stod(row.substr(before + 1, last - before - 1));
    smallest = std::min(smallest, clearance);
    if (std::abs(std::stod(row) - at_s) < 1e-9) at_marked = clearance;
  }
  ASSERT_GT(smallest, 0.0);
  EXPECT_NEAR(at_marked, smallest, 1e-6 * smallest) << events;
}

}  // namespace
}  // namespace testbed::runner
