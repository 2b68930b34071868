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
  EXPECT_NE(html.find("<td>track.joint_rms_rad</td><td>0.002</td><td></td><td>&lt;= 0.01</td><td "
                      "class=\"ok\">ok</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td class=\"missed\">MISSED</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"missed\">MISSED (not produced)</td>"), std::string::npos);
  EXPECT_NE(html.find("<h3>Table 3 layout &lt;/script&gt;</h3>"), std::string::npos);
  EXPECT_NE(html.find("<script src=\"chart.min.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("<pre id=\"status\">"), std::string::npos);
}

// What a person reads first: the verdict, each expectation with its value,
// unit, bound and margin, then the step's headline metrics with units and
// meanings from its metric table; the full table below, by step.
TEST(ReportPageTest, TheSummaryComesFirstWithUnitsMarginsAndHeadlines) {
  PageContent content;
  content.steps = {{"track", "track_joint_trajectory"}};
  const std::string html = ReportPageHtml(SmallReport(), content);
  const size_t summary = html.find("<section class=\"summary\" id=\"summary\">");
  const size_t metrics = html.find("<h2>Metrics</h2>");
  ASSERT_NE(summary, std::string::npos);
  ASSERT_NE(metrics, std::string::npos);
  EXPECT_LT(summary, metrics);
  EXPECT_NE(html.find("FAILED</span> 1 of 3 expectations met"), std::string::npos) << html;
  // Value, unit, bound, margin (its share of the bound), verdict.
  EXPECT_NE(html.find("<td>track.joint_rms_rad</td><td>0.002</td><td>rad</td><td>&lt;= 0.01</td>"
                      "<td>0.008 (80%)</td><td class=\"ok\">ok</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>track.ee_max_error_mm</td><td>30</td><td>mm</td><td>&lt;= 20</td>"
                      "<td>-10 (-50%)</td><td class=\"missed\">MISSED</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>track.nothing</td><td>-</td><td></td><td>&gt;= 1</td><td>-</td>"
                      "<td class=\"missed\">MISSED (not produced)</td>"),
            std::string::npos);
  // The headline rows carry the metric table's unit and definition.
  const size_t headline = html.find("<table class=\"headlines\">");
  ASSERT_NE(headline, std::string::npos);
  EXPECT_LT(headline, metrics);
  EXPECT_NE(
      html.find("<td>track</td><td>joint_rms_rad</td><td>0.002</td><td>rad</td><td>RMS", headline),
      std::string::npos);
  // The full table, under the step's name and type.
  EXPECT_NE(
      html.find("<h3>track <span class=\"note\">(track_joint_trajectory)</span></h3>", metrics),
      std::string::npos);
  EXPECT_NE(html.find("<td>joint_rms_rad</td><td>0.002</td><td>rad</td>", metrics),
            std::string::npos);
}

TEST(ReportPageTest, TheVideoComesRightAfterTheSummary) {
  PageContent content;
  content.frames = {"frames/frame_00000.png"};
  content.video = true;
  const std::string html = ReportPageHtml(SmallReport(), content);
  const size_t video = html.find("<video controls");
  ASSERT_NE(video, std::string::npos);
  EXPECT_LT(html.find("</section>"), video);
  EXPECT_LT(video, html.find("<h2>Metrics</h2>"));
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

// A two-key Monte Carlo study: one panel per value of the second key, the
// first key on the x axis, the p05 – p95 band of the trials, every trial on
// demand, and each point's verdict.
TEST(ReportPageTest, AStudyPlotsBandsPerPanelWithVerdicts) {
  Report r;
  r.scenario = "study";
  r.trials = 10;
  r.sweep_keys = {"steps.calibration.poses", "steps.calibration.design"};
  for (const char* design : {"d_optimal", "random"}) {
    for (const char* poses : {"10", "40"}) {
      PointReport p;
      p.values = {poses, design};
      const double mean = std::string(design) == "random" ? 0.3 : 0.1;
      p.metrics = {
          {"cal.rms_mm.mean", mean}, {"cal.rms_mm.p05", mean / 2}, {"cal.rms_mm.p95", 2 * mean}};
      p.expectations = {{"cal.rms_mm", "cal.rms_mm.mean", std::nullopt, 0.2, mean, mean <= 0.2}};
      p.passed = mean <= 0.2;
      r.points.push_back(p);
    }
  }
  PageContent content;
  for (size_t p = 0; p < r.points.size(); ++p)
    content.trials.push_back({{"cal.rms_mm", {0.01 * static_cast<double>(p + 1), 0.5}}});
  const std::string html = ReportPageHtml(r, content);
  EXPECT_EQ(Count(html, "<canvas "), 2u);
  // Every trial as a point of its category, drawn when asked for.
  EXPECT_NE(html.find("{\"label\":\"cal.rms_mm per trial\",\"trials\":[[\"10\",0.03],[\"10\",0.5],"
                      "[\"40\",0.04],[\"40\",0.5]]}"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("hidden: true"), std::string::npos);
  EXPECT_NE(html.find("cal.rms_mm.mean over steps.calibration.poses (steps.calibration.design = "
                      "random)"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("\"labels\":[\"10\",\"40\"]"), std::string::npos);
  EXPECT_NE(html.find("{\"label\":\"cal.rms_mm.mean\",\"values\":[0.3,0.3],\"verdicts\":[false,"
                      "false]}"),
            std::string::npos);
  EXPECT_NE(html.find("{\"label\":\"cal.rms_mm p05\",\"values\":[0.05,0.05],\"band\":\"low\"}"),
            std::string::npos);
  EXPECT_NE(html.find("{\"label\":\"cal.rms_mm p95\",\"values\":[0.6,0.6],\"band\":\"high\"}"),
            std::string::npos);
  EXPECT_NE(html.find("2 of 4 sweep points met every expectation"), std::string::npos);
  // The summary names each expectation's worst point, before the plots.
  const size_t summary = html.find("<h2>Expectations over the sweep points</h2>");
  ASSERT_NE(summary, std::string::npos) << html;
  EXPECT_LT(summary, html.find("<h2>Sweep</h2>"));
  EXPECT_NE(html.find("<td>cal.rms_mm.mean</td><td>2 of 4</td><td>steps.calibration.poses = 10, "
                      "steps.calibration.design = random</td><td>0.3</td>",
                      summary),
            std::string::npos)
      << html.substr(summary, 1200);
}

}  // namespace
}  // namespace testbed::runner
