// The CLI's scenario-document features end to end: `dump` prints a resolved
// scenario that validates, `--set` overrides reach the run and may come
// before or after the files, and a bad override is one located message.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

TEST(CliOverridesTest, DumpPrintsAResolvedScenarioThatValidates) {
  const auto r = RunCli("dump " + RunnerData("valid_panda.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("name: tiny_panda"), std::string::npos) << r.output;
  // A default the file left out, filled in; the model path made absolute.
  EXPECT_NE(r.output.find("control_rate_hz: 1000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("model: /"), std::string::npos) << r.output;
  const fs::path dumped = fs::temp_directory_path() / "testbed_cli_dump.yaml";
  std::ofstream(dumped) << r.output;
  const auto again = RunCli("dump " + dumped.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, r.output);
}

// The README's round-trip promise for every bundled scenario, through the
// CLI: its dump validates and dumps to the same text (panda_dynamics_errors'
// dump filled in stiffness_random_relative: 0 and was then refused on its
// rigid model).
TEST(CliOverridesTest, EveryBundledScenarioDumpValidatesAndRoundTrips) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(TESTBED_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const auto r = RunCli("dump " + entry.path().string());
    ASSERT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    const fs::path dumped =
        fs::temp_directory_path() / ("testbed_cli_dump_" + entry.path().filename().string());
    std::ofstream(dumped) << r.output;
    const auto again = RunCli("dump " + dumped.string());
    EXPECT_EQ(again.exit_code, 0) << entry.path() << "\n" << again.output;
    EXPECT_EQ(again.output, r.output) << entry.path();
    fs::remove(dumped);
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(CliOverridesTest, SetReachesTheRunBeforeOrAfterTheFiles) {
  const fs::path out = fs::temp_directory_path() / "testbed_cli_set";
  const auto r = RunCli("run --no-render --set seed=43 " + RunnerData("valid_panda.yaml") +
                        " --set steps.track.segment_durations_s=[0.6] --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "report.json");
  std::stringstream report;
  report << in.rdbuf();
  EXPECT_NE(report.str().find("\"seed\": 43"), std::string::npos) << report.str();
  EXPECT_NE(report.str().find("\"track.duration_s\": 0.6"), std::string::npos) << report.str();
}

TEST(CliOverridesTest, ABadOverrideIsOneLocatedMessage) {
  const auto r =
      RunCli("validate " + RunnerData("valid_panda.yaml") + " --set steps.track.setle_s=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("error: --set steps.track.setle_s=1: steps[0].setle_s: unknown key "
                           "'setle_s' (expected one of: ",
                           0),
            0u)
      << r.output;
}

}  // namespace

// world.integrator overrides the model file's: the same scenario then steps
// with another integrator (different numbers), and an unknown one is one
// located message.
TEST(CliOverridesTest, TheIntegratorIsTheScenariosChoice) {
  auto run = [](const std::string& extra, const std::string& dir) {
    const fs::path out = fs::temp_directory_path() / dir;
    const auto r = RunCli("run --no-render " + RunnerData("valid_panda.yaml") + extra + " --out " +
                          out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out / "report.json");
    std::stringstream report;
    report << in.rdbuf();
    return report.str();
  };
  const std::string file_default = run("", "testbed_integrator_file");
  const std::string implicit = run(" --set world.integrator=implicit", "testbed_integrator_impl");
  const std::string euler = run(" --set world.integrator=euler", "testbed_integrator_euler");
  ASSERT_FALSE(file_default.empty());
  // The bundled models are implicit: naming it changes nothing but the
  // resolved scenario's text; Euler changes the simulated motion.
  const auto metrics = [](const std::string& report) {
    return report.substr(report.find("\"metrics\""),
                         report.find("\"expectations\"") - report.find("\"metrics\""));
  };
  EXPECT_EQ(metrics(implicit), metrics(file_default));
  EXPECT_NE(metrics(euler), metrics(file_default));
  const auto bad =
      RunCli("validate " + RunnerData("valid_panda.yaml") + " --set world.integrator=verlet");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(
      bad.output.find("world.integrator: expected one of: euler, rk4, implicit; got 'verlet'"),
      std::string::npos)
      << bad.output;
}
