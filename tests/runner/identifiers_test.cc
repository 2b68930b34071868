// Names are checked without recursion, so a runaway name is a clear error
// instead of a stack overflow, and the message does not echo it whole.

#include "runner/scenario/identifiers.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "runner/scenario/scenario_loader.h"

namespace testbed::runner {
namespace {

TEST(IdentifiersTest, PlainAndMetricNames) {
  EXPECT_TRUE(IsPlainName("kr5_circle-point2"));
  EXPECT_FALSE(IsPlainName("2fast"));
  EXPECT_FALSE(IsPlainName("has space"));
  EXPECT_FALSE(IsPlainName(""));
  EXPECT_TRUE(IsPlainName(std::string(kMaxNameLength, 'a')));
  EXPECT_FALSE(IsPlainName(std::string(kMaxNameLength + 1, 'a')));
  EXPECT_TRUE(IsMetricName("goal_error_ratio"));
  EXPECT_FALSE(IsMetricName("Goal"));
  EXPECT_FALSE(IsMetricName("goal-ratio"));
}

TEST(IdentifiersTest, AHugeNameIsAClearErrorNotACrash) {
  // Once a segfault: std::regex_match recursed per character.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "testbed_huge_name.yaml";
  std::ofstream(file) << "name: " << std::string(30000, 'a') << "\nrobots: [panda]\nsteps: []\n";
  try {
    LoadScenario(file.string());
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(":1:7: name: expected a scenario name of at most 128 letters"),
              std::string::npos)
        << message.substr(0, 300);
    EXPECT_NE(message.find("(30000 characters)"), std::string::npos) << message.substr(0, 300);
    EXPECT_LT(message.size(), 400u);
  }
}

}  // namespace
}  // namespace testbed::runner
