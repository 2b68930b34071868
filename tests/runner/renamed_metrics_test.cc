// A metric renamed since a scenario file was written: the expectation is
// judged on its current name (with any summary suffix kept), and only for
// the step type that had it.

#include "runner/scenario/renamed_metrics.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "runner/scenario/scenario_loader.h"

namespace testbed::runner {
namespace {

TEST(RenamedMetricsTest, OldNamesMapToTheCurrentOnesForTheirStepTypeOnly) {
  EXPECT_EQ(CurrentMetricName("calibrate_geometry", "rms_ratio_random_vs_optimal_predicted"),
            "predicted_rms_ratio_random_vs_optimal");
  EXPECT_EQ(CurrentMetricName("calibrate_geometry", "rms_ratio_test_pose_vs_optimal_predicted.p05"),
            "predicted_rms_ratio_test_pose_vs_optimal.p05");
  EXPECT_EQ(CurrentMetricName("calibrate_geometry", "predicted_rms_ratio_random_vs_optimal"), "");
  EXPECT_EQ(CurrentMetricName("calibrate_geometry", "rms_ratio_random_vs_optimal_predictedX"), "");
  EXPECT_EQ(CurrentMetricName("plan_joint_path", "rms_ratio_random_vs_optimal_predicted"), "");
}

TEST(RenamedMetricsTest, AFileOfAnEarlierVersionIsJudgedOnTheCurrentName) {
  const Scenario s =
      LoadScenario(std::string(TESTBED_TEST_DATA_DIR) +
                   "/../../compat/2026-12-17_57fc221/scenarios/panda_calibration.yaml");
  const auto named = [&](const std::string& metric) {
    return std::any_of(s.expectations.begin(), s.expectations.end(),
                       [&](const Expectation& e) { return e.metric == metric; });
  };
  EXPECT_TRUE(named("calibration.predicted_rms_ratio_random_vs_optimal"));
  EXPECT_FALSE(named("calibration.rms_ratio_random_vs_optimal_predicted"));
}

}  // namespace
}  // namespace testbed::runner
