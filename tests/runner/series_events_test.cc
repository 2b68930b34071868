// Events on the time plots: a series records instants and intervals, writes
// them beside its CSV, and the report page hands them to every plot over
// time_s (not to others); follow_head marks its trips, mode changes and the
// sensor's loss where they happen.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "runner/report/report_page.h"
#include "runner/report/series.h"
#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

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
  const fs::path out = testbed::testing::FreshTempDir("series_events");
  const auto r =
      testbed::testing::RunCli("run --no-render --out " + out.string() + " " +
                               testbed::testing::BundledScenario("yumi_sensor_loss.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string events =
      testbed::testing::ReadTextFile(out / "series" / "safety_follow.events.csv");
  fs::remove_all(out);
  EXPECT_NE(events.find("\n2,2,sensor lost\n"), std::string::npos) << events;
  EXPECT_NE(events.find(",trip: sensor_lost\n"), std::string::npos) << events;
  EXPECT_NE(events.find(",mode: stopped\n"), std::string::npos) << events;
  EXPECT_LT(events.find("sensor lost"), events.find("trip: sensor_lost"));
}

}  // namespace
}  // namespace testbed::runner
