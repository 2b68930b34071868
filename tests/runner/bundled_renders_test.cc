// Every bundled scenario whose robot moves renders by default: of its steps
// that run the physics over time (follow_head, execute_trajectory,
// track_joint_trajectory, circle_point_calibration not fed from a readings
// file) one at least has a render block, so `testbed run` without
// --no-render gives its frames, page strip and video.

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "runner/scenario/scenario_loader.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

TEST(BundledRendersTest, EveryStepThatMovesTheRobotRenders) {
  const std::set<std::string> moving = {"follow_head", "execute_trajectory",
                                        "track_joint_trajectory", "circle_point_calibration"};
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(TESTBED_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const YAML::Node document = YAML::Load(LoadScenario(entry.path().string()).resolved_document);
    bool moves = false, renders = false;
    for (const YAML::Node& step : document["steps"]) {
      if (moving.count(step["type"].as<std::string>()) == 0 || step["readings"]) continue;
      moves = true;
      renders = renders || step["render"];
    }
    checked += moves;
    EXPECT_EQ(renders, moves) << entry.path().filename() << " moves its robot and renders nothing";
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace testbed::runner
