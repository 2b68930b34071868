// Degenerate input is refused with a message that says what is wrong and by
// how much: a noiseless tracker (its covariance would be singular) and a
// design with too few poses to identify every parameter.

#include <string>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

using testing::BundledScenario;

TEST(DegenerateInputTest, ANoiselessTrackerIsRefused) {
  const testing::CommandResult distance =
      testing::RunCli("validate " + BundledScenario("kr5_circle_point_test2.yaml") +
                      " --set world.sensors.tracker.distance_sigma_ppm=0");
  EXPECT_EQ(distance.exit_code, 2) << distance.output;
  EXPECT_NE(distance.output.find("tracker 'tracker' has no distance noise"), std::string::npos)
      << distance.output;
  const testing::CommandResult angle =
      testing::RunCli("validate " + BundledScenario("panda_calibration.yaml") +
                      " --set world.sensors.tracker.elevation_sigma_urad=0");
  EXPECT_EQ(angle.exit_code, 2) << angle.output;
  EXPECT_NE(angle.output.find("has no angle noise"), std::string::npos) << angle.output;
}

TEST(DegenerateInputTest, TooFewDOptimalPosesAreCounted) {
  const testing::CommandResult r = testing::RunCli(
      "run --no-render " + BundledScenario("panda_calibration.yaml") + " --out " +
      ::testing::TempDir() +
      "/too_few_poses --set steps.calibration.poses=4 --set "
      "steps.calibration.candidates=100 --set steps.calibration.compare_designs=false --set "
      "steps.calibration.validation_poses=10");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the 4 selected poses (12 equations) identify 12 of the 37 parameters"),
            std::string::npos)
      << r.output;
}

// A 400-byte file of 10^9 values through nested YAML aliases: refused at
// once (it hung the duplicate-key check), also as a --set value.
TEST(DegenerateInputTest, ADocumentThatExpandsWithoutEndIsRefused) {
  const std::string file =
      std::string(TESTBED_SCENARIOS_DIR) + "/../tests/fuzz/regressions/billion_laughs.yaml";
  const testing::CommandResult r = testing::RunCli("validate " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("billion_laughs.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the document expands to more than 200000 values"), std::string::npos)
      << r.output;
  std::string value = "[&a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";  // then &ai [*a(i-1) × 10]
  for (int i = 1; i <= 6; ++i) {
    value += ", &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) value += (k ? ", *a" : "*a") + std::to_string(i - 1);
    value += "]";
  }
  value += "]";
  const testing::CommandResult set = testing::RunCli(
      "validate " + BundledScenario("smoke_panda.yaml") + " --set 'description=" + value + "'");
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_NE(set.output.find("--set description="), std::string::npos) << set.output;

  // An alias inside its own anchor is a cycle (found by the fuzzer: a stack
  // overflow).
  const testing::CommandResult cycle =
      testing::RunCli("validate " + std::string(TESTBED_SCENARIOS_DIR) +
                      "/../tests/fuzz/regressions/alias_inside_its_anchor.yaml");
  EXPECT_EQ(cycle.exit_code, 2) << cycle.output;
  EXPECT_NE(cycle.output.find("the document nests deeper than 64 levels"), std::string::npos)
      << cycle.output;
}

// --seed takes any 64-bit seed (trials.csv's), nothing else.
TEST(DegenerateInputTest, CommandLineSeedsAreRangeChecked) {
  for (const std::string bad :
       {"-1", "18446744073709551616", "99999999999999999999", "1e3", "184467440737095516150"}) {
    const testing::CommandResult r =
        testing::RunCli("run --no-render " + BundledScenario("smoke_kr5.yaml") + " --seed " + bad +
                        " --out " + ::testing::TempDir() + "/seed_range");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--seed: expected an integer in [0, 18446744073709551615], got '" +
                            bad + "'"),
              std::string::npos)
        << r.output;
  }
}

// Names the model must have are checked by `validate`, before anything runs
// (they used to fail only after minutes of simulation, or never under
// --no-render).
TEST(DegenerateInputTest, NamesTheModelLacksFailValidation) {
  const struct {
    std::string scenario, set, expected;
  } cases[] = {
      {"smoke_panda.yaml", "steps.track.render.camera=nowhere",
       "steps[0].render.camera: the model has no camera 'nowhere' (its cameras: overview,"},
      {"panda_pipeline.yaml", "steps.control_nominal.trajectory=plan_calibrated",
       "steps[2].trajectory: no earlier plan_joint_path step named 'plan_calibrated'"},
      {"yumi_sensor_loss.yaml", "'steps.safety.sensors.disconnect={sensor: 0, time_s: 500}'",
       "sensors.disconnect.time_s (500 s) must come before the step's end at 4.5 s"},
      {"kr5_circle_point_test2.yaml", "steps.circle_point.target_site=kr5_nothing",
       "steps[0].target_site: the model has no target site 'kr5_nothing'"},
      {"kr5_circle_point_test2.yaml",
       "'steps.circle_point.base_nests.sites=[kr5_base_nest1, kr5_base_nest2, nest9]'",
       "steps[0].base_nests.sites: the model has no base nest site 'nest9'"},
  };
  for (const auto& c : cases) {
    const testing::CommandResult r =
        testing::RunCli("validate " + BundledScenario(c.scenario) + " --set " + c.set);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace testbed::runner
