// Thermal drift in a scenario: refused without its source or a magnitude,
// and after it a joint_eccentricity entry of the same robot (whose hook
// would undo it); in a run, the flange moves away from the nominal chain.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

TEST(ThermalDriftTest, ASourceAndAMagnitudeAreRequired) {
  const std::string file = RunnerData("thermal_drift.yaml");
  const auto no_source = RunCli("validate " + file + " --set world.errors.warm_up.source=~");
  EXPECT_EQ(no_source.exit_code, 2);
  EXPECT_NE(no_source.output.find("missing required key 'source'"), std::string::npos)
      << no_source.output;
  const auto none = RunCli("validate " + file + " --set world.errors.warm_up.delta_K=0");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("a thermal drift without a magnitude"), std::string::npos)
      << none.output;
}

TEST(ThermalDriftTest, AnEccentricityListedAfterItIsRefused) {
  const fs::path root = FreshTempDir("thermal_drift_order");
  fs::create_directories(root);
  const fs::path file = root / "late_eccentricity.yaml";
  std::ofstream(file)
      << "extends: " << RunnerData("thermal_drift.yaml") << "\n"
      << "name: late_eccentricity\n"
      << "world:\n  errors:\n"
      << "    - {name: late, type: joint_eccentricity, robot: kr5, preset: seed_002}\n";
  const auto r = RunCli("run --no-render " + file.string() + " --out " + (root / "out").string());
  fs::remove_all(root);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("joint_eccentricity entry must come before its thermal_drift"),
            std::string::npos)
      << r.output;
}

double Metric(const fs::path& dir, const std::string& name) {
  return nlohmann::json::parse(ReadTextFile(dir / "report.json"))["metrics"][name].get<double>();
}

// The entry reaches the simulated robot: the flange error against the
// nominal chain grows (the exact growth is sim/thermal_drift_test.cc's).
TEST(ThermalDriftTest, TheFlangeDriftsByTheLinksGrowth) {
  const fs::path root = FreshTempDir("thermal_drift");
  const auto cold =
      RunCli("run --no-render " + testbed::testing::BundledScenario("smoke_kr5.yaml") + " --out " +
             (root / "cold").string());
  const auto warm = RunCli("run --no-render " + RunnerData("thermal_drift.yaml") + " --out " +
                           (root / "warm").string());
  ASSERT_EQ(cold.exit_code, 0) << cold.output;
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  const double before = Metric(root / "cold", "track.ee_rms_error_mm");
  const double after = Metric(root / "warm", "track.ee_rms_error_mm");
  fs::remove_all(root);
  EXPECT_GT(after - before, 1e-3) << before << " -> " << after;
}

}  // namespace
