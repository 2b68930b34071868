// The headline metrics are documented metrics of their step types (so the
// report page's summary cannot name a metric no step produces), and a metric
// name, plain or a Monte Carlo summary, finds its step's unit and definition.

#include "runner/report/metric_meanings.h"

#include <gtest/gtest.h>

#include "runner/steps/step_types.h"

namespace testbed::runner {
namespace {

TEST(MetricMeaningsTest, EveryHeadlineIsADocumentedMetricOfItsType) {
  int with_headlines = 0;
  for (const StepTypeInfo& info : StepTypes()) {
    const std::vector<std::string>& headlines = HeadlineMetrics(info.type);
    if (!headlines.empty()) ++with_headlines;
    for (const std::string& metric : headlines) {
      EXPECT_NE(FindMetricDoc(info, metric), nullptr) << info.type << ": " << metric;
    }
  }
  // Every step type but summarize_metrics (which has no metrics of its own).
  EXPECT_EQ(with_headlines, static_cast<int>(StepTypes().size()) - 1);
}

TEST(MetricMeaningsTest, PlainAndSummaryNamesFindTheirStepsDefinition) {
  const std::vector<PageStep> steps = {{"plan", "plan_joint_path"}, {"go", "execute_trajectory"}};
  const std::optional<MetricMeaning> plain = MeaningOf(steps, "go.goal_error_mm");
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->step, &steps[1]);
  EXPECT_EQ(plain->metric, "goal_error_mm");
  EXPECT_EQ(plain->summary, "");
  EXPECT_EQ(plain->unit, "mm");
  EXPECT_FALSE(plain->definition.empty());

  const std::optional<MetricMeaning> p95 = MeaningOf(steps, "plan.min_clearance_mm.p95");
  ASSERT_TRUE(p95);
  EXPECT_EQ(p95->step, &steps[0]);
  EXPECT_EQ(p95->metric, "min_clearance_mm");
  EXPECT_EQ(p95->summary, "p95");
  EXPECT_EQ(p95->unit, "mm");

  EXPECT_FALSE(MeaningOf(steps, "plan.no_such_metric"));
  EXPECT_FALSE(MeaningOf(steps, "elsewhere.goal_error_mm"));
  EXPECT_FALSE(MeaningOf(steps, "nodot"));
}

}  // namespace
}  // namespace testbed::runner
