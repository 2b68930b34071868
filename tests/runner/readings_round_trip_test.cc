// Real measurements in (calibrate_geometry's `readings: FILE`): a run writes
// the readings its estimator saw to DIR/readings/<step>.csv; a scenario that
// calibrates from that file alone, with no simulated errors and nothing
// measured, exports the same calibrated model to the last digit, reports a
// cross-validated accuracy and no truth-scored metric. A malformed file
// stops the run before anything is written.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::CommandResult;
using testbed::testing::RunCli;

// The file without its header comments (which name the scenario and step).
std::string WithoutComments(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line)) {
    if (!line.starts_with("#")) out += line + "\n";
  }
  return out;
}

class ReadingsRoundTripTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testbed::testing::FreshTempDir("readings");
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  // The bundled from-readings scenario on another file.
  fs::path FromReadings(const std::string& readings,
                        const std::string& scenario = "panda_calibration_from_readings",
                        const std::string& step = "calibration") {
    const fs::path file = root_ / "from_readings.yaml";
    std::ofstream(file) << "extends: " << TESTBED_SCENARIOS_DIR << "/" << scenario
                        << ".yaml\nsteps:\n  - name: " << step << "\n    readings: " << readings
                        << "\n";
    return file;
  }
  fs::path root_;
};

TEST_F(ReadingsRoundTripTest, ARunsOwnReadingsGiveTheSameModel) {
  const CommandResult measured =
      RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
             "/panda_calibration.yaml --out " + (root_ / "measured").string() +
             " --set steps.calibration.candidates=300 --set steps.calibration.poses=30 --set "
             "steps.calibration.compare_designs=false --set steps.calibration.validation_poses=20");
  // Exit 1 is fine: the smaller run misses the bundled expectations.
  ASSERT_TRUE(measured.exit_code == 0 || measured.exit_code == 1) << measured.output;
  const fs::path readings = root_ / "measured" / "readings" / "calibration.csv";
  ASSERT_TRUE(fs::is_regular_file(readings));
  const CommandResult fed = RunCli("run --no-render " + FromReadings(readings.string()).string() +
                                   " --out " + (root_ / "fed").string());
  ASSERT_TRUE(fed.exit_code == 0 || fed.exit_code == 1) << fed.output;
  const std::string a = WithoutComments(root_ / "measured" / "models" / "calibration_panda.yaml");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, WithoutComments(root_ / "fed" / "models" / "calibration_panda.yaml"));
  std::ifstream in(root_ / "fed" / "report.json");
  const nlohmann::json metrics = nlohmann::json::parse(in)["metrics"];
  EXPECT_TRUE(metrics.contains("calibration.position_rms_after_mm"));
  EXPECT_EQ(static_cast<double>(metrics["calibration.cross_validation_folds"]), 5.0);
  // No truth here: its metrics are absent, not zero.
  EXPECT_FALSE(metrics.contains("calibration.position_rms_after_true_mm"));
  EXPECT_FALSE(metrics.contains("calibration.parameter_error_max_sigma"));
}

// The circle point protocol's readings (nests, sweeps, hold-out sweeps,
// workspace poses) fed back: the same table, the same eccentricities and
// every metric that needs no truth equal to the last digit; the truth's
// metrics absent.
TEST_F(ReadingsRoundTripTest, CirclePointReadingsGiveTheSameTableAndEccentricities) {
  const std::string smaller =
      " --set steps.circle_point.runs=1 --set steps.circle_point.workspace_validation.poses=20"
      " --set steps.circle_point.monte_carlo_trials=3";
  const CommandResult measured =
      RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
             "/kr5_circle_point_test2.yaml --out " + (root_ / "measured").string() + smaller);
  ASSERT_TRUE(measured.exit_code == 0 || measured.exit_code == 1) << measured.output;
  const fs::path readings = root_ / "measured" / "readings" / "circle_point.csv";
  ASSERT_TRUE(fs::is_regular_file(readings));
  const CommandResult fed = RunCli(
      "run --no-render " +
      FromReadings(readings.string(), "kr5_circle_point_from_readings", "circle_point").string() +
      " --out " + (root_ / "fed").string() + " --set steps.circle_point.monte_carlo_trials=3");
  ASSERT_TRUE(fed.exit_code == 0 || fed.exit_code == 1) << fed.output;
  const std::string a = WithoutComments(root_ / "measured" / "models" / "circle_point_kr5.yaml");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, WithoutComments(root_ / "fed" / "models" / "circle_point_kr5.yaml"));
  const auto metrics = [&](const char* run) {
    std::ifstream in(root_ / run / "report.json");
    return nlohmann::json::parse(in)["metrics"];
  };
  const nlohmann::json m = metrics("measured"), f = metrics("fed");
  int compared = 0;
  for (const auto& [key, value] : f.items()) {
    ASSERT_TRUE(m.contains(key)) << key;
    EXPECT_EQ(value, m[key]) << key;
    ++compared;
  }
  EXPECT_GE(compared, 50);
  for (const char* truth :
       {"circle_point.dh_max_abs_error_mm", "circle_point.workspace_position_rms_mm",
        "eccentricity.function_error_rms_j1_dx_um", "eccentricity.workspace_position_rms_mm"}) {
    EXPECT_TRUE(m.contains(truth)) << truth;
    EXPECT_FALSE(f.contains(truth)) << truth;
  }
}

// The readings under known payloads fed back: the same compliances and
// validation figures to the last digit; the stiffness errors absent.
TEST_F(ReadingsRoundTripTest, ComplianceReadingsGiveTheSameModel) {
  const CommandResult measured =
      RunCli("run --no-render " + std::string(TESTBED_SCENARIOS_DIR) +
             "/panda_elastostatic.yaml --out " + (root_ / "measured").string() +
             " --set steps.compliance.candidates=120 --set steps.compliance.poses=20"
             " --set steps.compliance.validation_poses=15");
  ASSERT_TRUE(measured.exit_code == 0 || measured.exit_code == 1) << measured.output;
  const fs::path readings = root_ / "measured" / "readings" / "compliance.csv";
  ASSERT_TRUE(fs::is_regular_file(readings));
  const CommandResult fed = RunCli(
      "run --no-render " +
      FromReadings(readings.string(), "panda_elastostatic_from_readings", "compliance").string() +
      " --out " + (root_ / "fed").string());
  ASSERT_TRUE(fed.exit_code == 0 || fed.exit_code == 1) << fed.output;
  const auto metrics = [&](const char* run) {
    std::ifstream in(root_ / run / "report.json");
    return nlohmann::json::parse(in)["metrics"];
  };
  const nlohmann::json m = metrics("measured"), f = metrics("fed");
  for (const char* key :
       {"compliance.position_rms_payload_before_mm", "compliance.position_rms_payload_after_mm",
        "compliance.position_rms_fit_mm", "compliance.condition_number", "compliance.measurements",
        "compliance.compliances"}) {
    ASSERT_TRUE(f.contains(key)) << key;
    EXPECT_EQ(f[key], m[key]) << key;
  }
  EXPECT_TRUE(m.contains("compliance.stiffness_error_max_pct"));
  EXPECT_FALSE(f.contains("compliance.stiffness_error_max_pct"));
}

TEST_F(ReadingsRoundTripTest, AMalformedFileStopsTheRunBeforeAnythingIsWritten) {
  std::ofstream(root_ / "bad.csv") << "pose,reflector,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,"
                                      "q7_rad,x_m,y_m,z_m\n0,0,0,0,0,-1.5,0,1.5,0,1,0.1,0.2\n"
                                      "0,0,0,0,0,-1.5,0,1.5,0,1,0.1,zero\n";
  const CommandResult r = RunCli("run --no-render " + FromReadings("bad.csv").string() + " --out " +
                                 (root_ / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("from_readings.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.csv:3: z_m: expected a finite number, got 'zero'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

}  // namespace
