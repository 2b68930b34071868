// What `reflectors: N` reads at a pose, and the choice between reading every
// predicted-visible reflector and only the best-facing one: with an active
// target all three of the Panda's reflectors are read at each pose (but
// where the arm hides one), with `reflector_reading: best` one, and
// readings_per_pose says so.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;
using testbed::testing::BundledScenario;
using testbed::testing::FreshTempDir;
using testbed::testing::RunCli;

double ReadingsPerPose(const std::string& reading) {
  const fs::path out = FreshTempDir("reflector_reading_" + reading);
  const auto r = RunCli("run --no-render --out " + out.string() + " " +
                        BundledScenario("panda_calibration.yaml") +
                        " --set steps.calibration.reflectors=3"
                        " --set world.sensors.tracker.reflector=active"
                        " --set steps.calibration.reflector_reading=" +
                        reading +
                        " --set steps.calibration.compare_designs=false"
                        " --set steps.calibration.candidates=200"
                        " --set steps.calibration.poses=30"
                        " --set steps.calibration.validation_poses=20");
  EXPECT_NE(r.exit_code, 2) << r.output;
  std::ifstream in(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  fs::remove_all(out);
  if (!report.is_object() || !report["metrics"].contains("calibration.readings_per_pose")) {
    ADD_FAILURE() << "no calibration.readings_per_pose in report.json:\n" << r.output;
    return -1.0;
  }
  return report["metrics"]["calibration.readings_per_pose"].get<double>();
}

TEST(ReflectorReadingTest, AllVisibleReadsEveryReflectorAndBestReadsOne) {
  // All three but where the arm hides one from the tracker (about 1 in 30).
  const double all = ReadingsPerPose("all_visible");
  EXPECT_GT(all, 2.5);
  EXPECT_LE(all, 3.0);
  EXPECT_EQ(ReadingsPerPose("best"), 1.0);
}

TEST(ReflectorReadingTest, AnUnknownChoiceIsRefusedAtItsKey) {
  const auto r = RunCli("validate " + BundledScenario("panda_calibration.yaml") +
                        " --set steps.calibration.reflector_reading=most");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("reflector_reading: expected one of: all_visible, best; got 'most'"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace testbed::runner
