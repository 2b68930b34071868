// The report page's content: the metric table with verdicts (an expectation
// on a metric never produced shows as such), escaped text, the report's
// tables, one canvas per plot with its data embedded, and a note instead of
// plots when Chart.js is missing. The page in a browser: tests/browser/.

#include "runner/report/report_page.h"

#include <gtest/gtest.h>

namespace testbed::runner {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Report SmallReport() {
  Report r;
  r.scenario = "tiny";
  r.description = "a <b>bold</b> & \"quoted\" run";
  r.seed = 7;
  r.metrics = {{"track.joint_rms_rad", 0.002}, {"track.ee_max_error_mm", 30.0}};
  r.expectations = {
      {"track.joint_rms_rad", "track.joint_rms_rad", std::nullopt, 0.01, 0.002, true},
      {"track.ee_max_error_mm", "track.ee_max_error_mm", std::nullopt, 20.0, 30.0, false},
      {"track.nothing", "track.nothing", 1.0, std::nullopt, std::nullopt, false}};
  r.tables = {{"Table 3 layout </script>", {"parameter", "value"}, {{"a1", "0.1"}}}};
  return r;
}

TEST(ReportPageTest, ShowsVerdictsTablesAndEscapedText) {
  const std::string html = ReportPageHtml(SmallReport(), {});
  EXPECT_NE(html.find("a &lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot; run"), std::string::npos);
  EXPECT_NE(html.find("<td>track.joint_rms_rad</td><td>0.002</td><td>&lt;= 0.01</td><td "
                      "class=\"ok\">ok</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td class=\"missed\">MISSED</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"missed\">MISSED (not produced)</td>"), std::string::npos);
  EXPECT_NE(html.find("<h3>Table 3 layout &lt;/script&gt;</h3>"), std::string::npos);
  EXPECT_NE(html.find("<script src=\"chart.min.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("<pre id=\"status\">"), std::string::npos);
}

TEST(ReportPageTest, OneCanvasPerPlotWithItsDataEmbedded) {
  Series s("track_tracking", {"time_s", "q1_rad", "q_planned1_rad"});
  for (int i = 0; i < 5; ++i) s.Append({0.1 * i, 0.5 * i, 0.5 * i + 0.01});
  s.Plot({"Joint paths </script> (rad)", "time_s", {"q_planned1_rad", "q1_rad"}});
  s.Plot({"Joint 1 (rad)", "time_s", {"q1_rad"}, SeriesPlot::Kind::kScatter});
  PageContent content;
  content.series = {&s};
  content.frames = {"frames/frame_00000.png", "frames/frame_00001.png"};
  const std::string html = ReportPageHtml(SmallReport(), content);
  EXPECT_EQ(Count(html, "<canvas "), 2u);
  EXPECT_NE(html.find("\"label\":\"q_planned1_rad\",\"dashed\":true"), std::string::npos);
  EXPECT_NE(html.find("[0.1,0.5]"), std::string::npos);  // (time, q1) of row 1
  EXPECT_NE(html.find("Joint paths <\\/script> (rad)"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"series/track_tracking.csv\">"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"frames/frame_00001.png\""), std::string::npos);
  // Only the page's own script elements, none from the data.
  EXPECT_EQ(Count(html, "</script>"), 4u);
}

TEST(ReportPageTest, WithoutChartJsThePageSaysSo) {
  PageContent content;
  content.chart_js = false;
  const std::string html = ReportPageHtml(SmallReport(), content);
  EXPECT_EQ(html.find("chart.min.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("libjs-chart.js"), std::string::npos);
}

TEST(ReportPageTest, ASweepPlotsEachExpectedMetricOverItsPoints) {
  Report r;
  r.scenario = "sweep";
  r.sweep_keys = {"steps.calibration.poses"};
  for (const char* poses : {"10", "20", "40"}) {
    PointReport p;
    p.values = {poses};
    p.metrics = {{"calibration.position_rms_after_mm", 1.0 / std::stod(poses)}};
    p.expectations = {{"calibration.position_rms_after_mm", "calibration.position_rms_after_mm",
                       std::nullopt, 0.2, p.metrics.begin()->second, true}};
    r.points.push_back(p);
  }
  const std::string html = ReportPageHtml(r, {});
  EXPECT_EQ(Count(html, "<canvas "), 1u);
  EXPECT_NE(html.find("\"labels\":[\"10\",\"20\",\"40\"]"), std::string::npos) << html;
  EXPECT_NE(html.find("\"values\":[0.1,0.05,0.025]"), std::string::npos);
  EXPECT_NE(html.find("{\"label\":\"max\",\"values\":[0.2,0.2,0.2],\"dashed\":true}"),
            std::string::npos);
}

}  // namespace
}  // namespace testbed::runner
