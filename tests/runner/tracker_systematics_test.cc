// A laser tracker's systematic errors in a scenario: switched on only with
// a magnitude and the source it comes from, and then in every reading (the
// readings file of a run differs from the ideal instrument's, the same seed
// gives the same bytes).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

std::string WithSystematic(const std::string& block) {
  return RunnerData("calibration_render.yaml") + " --set 'world.sensors[0].systematic=" + block +
         "'";
}

TEST(TrackerSystematicsTest, ASourceAndAMagnitudeAreRequired) {
  const auto no_source = RunCli("validate " + WithSystematic("{distance_offset_um: 5}"));
  EXPECT_EQ(no_source.exit_code, 2);
  EXPECT_NE(no_source.output.find("world.sensors[0].systematic: missing required key 'source'"),
            std::string::npos)
      << no_source.output;
  const auto no_magnitude = RunCli("validate " + WithSystematic("{source: \"AT960 datasheet\"}"));
  EXPECT_EQ(no_magnitude.exit_code, 2);
  EXPECT_NE(no_magnitude.output.find("switches the tracker's systematic errors on without a "
                                     "magnitude"),
            std::string::npos)
      << no_magnitude.output;
}

TEST(TrackerSystematicsTest, TheReadingsCarryThemDeterministically) {
  const fs::path root = FreshTempDir("tracker_systematics");
  auto run = [&](const std::string& file_and_options, const std::string& out) {
    const auto r =
        RunCli("run --no-render " + file_and_options + " --out " + (root / out).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ReadTextFile(root / out / "readings" / "calibration.csv");
  };
  const std::string ideal = run(RunnerData("calibration_render.yaml"), "ideal");
  const std::string real = run(RunnerData("tracker_systematics.yaml"), "real");
  const std::string again = run(RunnerData("tracker_systematics.yaml"), "again");
  fs::remove_all(root);
  ASSERT_FALSE(ideal.empty());
  EXPECT_NE(real, ideal);
  EXPECT_EQ(real, again);
}

}  // namespace
