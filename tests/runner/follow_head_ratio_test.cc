// A ratio to the standing-still baseline is only a ratio when the baseline
// moved: on yumi_sensor_loss the head translates but does not turn, so the
// position ratio is reported and the orientation ratio (once 1.9e20, a
// division by round-off) is not.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/runner/cli_runner.h"

namespace {

TEST(FollowHeadRatioTest, ARatioToABaselineThatDidNotMoveIsNotProduced) {
  const std::filesystem::path out = testbed::testing::FreshTempDir("follow_ratio");
  const testbed::testing::CommandResult r =
      testbed::testing::RunCli("run --no-render -q --out " + out.string() + " " +
                               testbed::testing::BundledScenario("yumi_sensor_loss.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json metrics =
      nlohmann::json::parse(testbed::testing::ReadTextFile(out / "report.json"))["metrics"];
  ASSERT_TRUE(metrics.contains("safety.position_rms_vs_static_ratio"));
  EXPECT_LT(metrics["safety.position_rms_vs_static_ratio"].get<double>(), 10.0);
  EXPECT_LT(metrics["safety.orientation_rms_static_deg"].get<double>(), 1e-4);
  EXPECT_FALSE(metrics.contains("safety.orientation_rms_vs_static_ratio"));
  std::filesystem::remove_all(out);
}

}  // namespace
