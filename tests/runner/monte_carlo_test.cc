// The Monte Carlo summary: percentiles, the whitened efficiency and the
// pooled ratio with its interval, on inputs whose answers are known.

#include "runner/run/monte_carlo.h"

#include <cmath>

#include <gtest/gtest.h>

#include "runner/run/study.h"
#include "runner/run/study_runner.h"
#include "runner/scenario/scenario.h"

namespace testbed::runner {
namespace {

RunContext::EstimationRecord Record(std::initializer_list<double> errors,
                                    std::initializer_list<double> variances) {
  RunContext::EstimationRecord r;
  r.errors = Eigen::Map<const Eigen::VectorXd>(errors.begin(), static_cast<int>(errors.size()));
  r.crlb_variances =
      Eigen::Map<const Eigen::VectorXd>(variances.begin(), static_cast<int>(variances.size()));
  return r;
}

TEST(MonteCarloSummaryTest, PercentilesInterpolateBetweenOrderStatistics) {
  MonteCarloSummary s;
  for (double v : {4.0, 1.0, 3.0, 2.0, 5.0}) s.AddTrial({{"a.x", v}}, {});
  const auto m = s.Metrics();
  EXPECT_DOUBLE_EQ(m.at("a.x.mean"), 3.0);
  EXPECT_DOUBLE_EQ(m.at("a.x.p50"), 3.0);
  EXPECT_DOUBLE_EQ(m.at("a.x.p05"), 1.2);  // type 7: 1 + 0.05·4·(2 − 1)
  EXPECT_DOUBLE_EQ(m.at("a.x.p95"), 4.8);
  EXPECT_DOUBLE_EQ(m.at("a.x.max"), 5.0);
  EXPECT_DOUBLE_EQ(m.at("a.x.min"), 1.0);
}

// Under --trials a clearance is judged on the worst trial, an accuracy on the
// mean: the case of issue 26, a mean clearance of 10.7 mm with one trial
// through the obstacle, fails; the same summaries on the goal error pass.
TEST(MonteCarloSummaryTest, SafetyMetricsAreJudgedOnTheWorstTrial) {
  Scenario scenario;
  scenario.steps.push_back({"control", "execute_trajectory", nullptr, {}});
  scenario.expectations.push_back({"control.min_clearance_mm", 0.0, std::nullopt, {}});
  scenario.expectations.push_back({"control.goal_error_mm", std::nullopt, 1.0, {}});
  MonteCarloSummary s;
  for (double clearance : {12.0, 11.5, -0.4, 14.0, 16.4}) {
    s.AddTrial({{"control.min_clearance_mm", clearance},
                {"control.goal_error_mm", clearance > 0 ? 0.2 : 1.6}},
               {});
  }
  const std::map<std::string, double> m = s.Metrics();
  ASSERT_NEAR(m.at("control.min_clearance_mm.mean"), 10.7, 1e-12);
  EXPECT_TRUE(IsWorstCaseMetric(scenario, "control.min_clearance_mm"));
  EXPECT_FALSE(IsWorstCaseMetric(scenario, "control.goal_error_mm"));
  const std::vector<ExpectationResult> r = EvaluateExpectations(scenario, m);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].judged, "control.min_clearance_mm.min");
  EXPECT_DOUBLE_EQ(*r[0].value, -0.4);
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[1].judged, "control.goal_error_mm.mean");
  EXPECT_NEAR(*r[1].value, 0.48, 1e-12);
  EXPECT_TRUE(r[1].passed);
}

// Errors of exactly one σ on parameters of very different units (a metre
// with σ 1 µm, a radian with σ 1 rad): an efficiency of 1, where the
// unwhitened trace(CRLB)/MSE would be dominated by the radian.
TEST(MonteCarloSummaryTest, EfficiencyIsOneForErrorsOfOneSigmaWhateverTheirUnits) {
  MonteCarloSummary s;
  s.AddTrial({}, {{"cal", Record({1e-6, -1.0}, {1e-12, 1.0})}});
  s.AddTrial({}, {{"cal", Record({-1e-6, 1.0}, {1e-12, 1.0})}});
  const auto m = s.Metrics();
  EXPECT_NEAR(m.at("cal.efficiency"), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.at("cal.trials"), 2.0);
  // No spread between the two trials' sums: the interval collapses.
  EXPECT_NEAR(m.at("cal.efficiency_ci95_low"), 1.0, 1e-12);
  EXPECT_NEAR(m.at("cal.efficiency_ci95_high"), 1.0, 1e-12);
}

TEST(MonteCarloSummaryTest, ErrorsTwiceTheBoundGiveAQuarter) {
  MonteCarloSummary s;
  s.AddTrial({}, {{"cal", Record({2e-3, 2.0}, {1e-6, 1.0})}});
  EXPECT_NEAR(s.Metrics().at("cal.efficiency"), 0.25, 1e-12);
  // One trial: the interval of an efficient estimator's χ²_2 sum.
  EXPECT_LT(s.Metrics().at("cal.efficiency_ci95_low"), 0.25);
  EXPECT_GT(s.Metrics().at("cal.efficiency_ci95_high"), 0.25);
}

TEST(MonteCarloSummaryTest, PooledRatioIsTheRatioOfPooledRmsWithAnInterval) {
  MonteCarloSummary s;
  // RMS 2 vs 1 and 4 vs 4: pooled √((4 + 16) / (1 + 16)), not the mean of 2 and 1.
  s.AddTrial({}, {}, {{"cal.pooled_r", {4.0, 1.0}}});
  s.AddTrial({}, {}, {{"cal.pooled_r", {16.0, 16.0}}});
  const auto m = s.Metrics();
  EXPECT_DOUBLE_EQ(m.at("cal.pooled_r"), std::sqrt(20.0 / 17.0));
  EXPECT_LT(m.at("cal.pooled_r_ci95_low"), m.at("cal.pooled_r"));
  EXPECT_GT(m.at("cal.pooled_r_ci95_high"), m.at("cal.pooled_r"));
  // A constant ratio in every trial is known exactly.
  MonteCarloSummary c;
  c.AddTrial({}, {}, {{"cal.pooled_r", {4.0, 1.0}}});
  c.AddTrial({}, {}, {{"cal.pooled_r", {8.0, 2.0}}});
  EXPECT_NEAR(c.Metrics().at("cal.pooled_r_ci95_low"), 2.0, 1e-12);
  EXPECT_NEAR(c.Metrics().at("cal.pooled_r_ci95_high"), 2.0, 1e-12);
}

TEST(StudyOptionsTest, ShardsAreNumberedFromZero) {
  EXPECT_EQ(ParseShard("0/4").index, 0);
  EXPECT_EQ(ParseShard("3/4").count, 4);
  for (const char* bad : {"4/4", "1/0", "-1/4", "1", "1/", "/4", "a/b", "1/4/2"}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
}

TEST(StudyOptionsTest, SweepValuesAreScalarsSeparatedByCommas) {
  const SweepAxis axis = ParseSweepOption("steps.calibration.design=d_optimal,random");
  EXPECT_EQ(axis.key, "steps.calibration.design");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"d_optimal", "random"}));
  for (const char* bad : {"poses", "=1,2", "poses=", "poses=1,,2", "poses=[1"}) {
    EXPECT_THROW(ParseSweepOption(bad), std::invalid_argument) << bad;
  }
}

// "key=first,first+1,…" with `count` integer values.
std::string IntegerSweep(const std::string& key, int first, int count) {
  std::string option = key + "=";
  for (int i = 0; i < count; ++i) {
    if (i > 0) option += ",";
    option += std::to_string(first + i);
  }
  return option;
}

TEST(StudyOptionsTest, AGridOverTheBoundIsRefusedBeforeAnyPointIsLoaded) {
  // 101 x 100 = 10,100 points: refused at once (loading them would take
  // minutes), naming the axes' sizes.
  StudyRequest request;
  request.file = TESTBED_SCENARIOS_DIR "/smoke_panda.yaml";
  request.sweeps = {IntegerSweep("steps.track.settle_s", 0, 101), IntegerSweep("seed", 1, 100)};
  try {
    PlanStudy(request);
    FAIL() << "a 10,100-point grid was planned";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than 10000 points (101 x 100 values)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace testbed::runner
