// Named random streams: a stream depends on the run seed and its name only,
// so adding, removing or reordering another consumer leaves its draws as they
// were, for streams alone and for the world features of a real scenario.

#include "runner/run/random_streams.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "runner/run/run_context.h"
#include "runner/scenario/scenario_loader.h"
#include "runner/world/laser_tracker_sensor.h"
#include "sim/actual_geometry.h"
#include "tests/test_helpers.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::runner {
namespace {

// Fails the test on any MuJoCo warning.
class RandomStreamsTest : public testbed::testing::MujocoTest {};

TEST_F(RandomStreamsTest, StreamDependsOnSeedAndNameOnly) {
  RandomStreams a(7), b(7);
  // b touches other streams first and in another order: no effect on "x".
  b.Stream("y")();
  b.Stream("z")();
  b.Stream("y")();
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Stream("x")(), b.Stream("x")());
  EXPECT_NE(RandomStreams(7).Stream("x")(), RandomStreams(8).Stream("x")());
  EXPECT_NE(RandomStreams(7).Stream("x")(), RandomStreams(7).Stream("x2")());
}

TEST_F(RandomStreamsTest, StreamSeedIsStable) {
  // Pinned to an independent evaluation of the documented formula
  // (SplitMix64(SplitMix64(seed) ^ FNV-1a-64(name)), computed in Python): a
  // report's numbers depend on these seeds, so a change must be deliberate.
  EXPECT_EQ(StreamSeed(42, "steps.calibration"), 0x09ba7c30b2474869ULL);
  EXPECT_NE(StreamSeed(1, "steps.a"), StreamSeed(1, "steps.b"));
}

// A scenario with the given world.errors / world.sensors entries (YAML text).
std::string WriteScenario(const std::string& name, const std::string& features, int seed = 11) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("random_streams_" + name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nseed: " << seed
                      << "\nrobots: [panda]\nworld:\n  model: " << TESTBED_SCENARIOS_DIR
                      << "/../models/panda.xml\n"
                      << features
                      << "steps:\n  - {name: hold, type: track_joint_trajectory, robot: panda,\n"
                         "     waypoints_rad: [[0, -0.785, 0, -2.356, 0, 1.571, 0.785],\n"
                         "                     [0, -0.785, 0, -2.356, 0, 1.571, 0.785]],\n"
                         "     segment_durations_s: [0.1]}\n";
  return path.string();
}

const char* kGeometry =
    "    - type: robot_geometry\n      robot: panda\n"
    "      random: {translation_m: 0.001, rotation_rad: 0.001}\n";
const char* kTracker = "    - {type: laser_tracker, name: tracker, position_m: [2, 1, 0.7]}\n";
const char* kSecondTracker = "    - {type: laser_tracker, name: other, position_m: [-2, 1, 0.7]}\n";

struct Draws {
  Eigen::Isometry3d X_WS_true;
  Eigen::Isometry3d X_WT_actual;  ///< the actual robot's flange at home
};

Draws Apply(const std::string& file) {
  const Scenario scenario = LoadScenario(file);
  RunContext context(scenario, scenario.seed, nullptr);
  Draws d;
  d.X_WS_true = context.TruthForScoring().TrackerStation("tracker");
  const sim::ActualGeometry* geometry = context.TruthForScoring().Geometry("panda");
  d.X_WT_actual =
      geometry ? geometry->chain.ToolPose(Eigen::VectorXd::Zero(7)) : Eigen::Isometry3d::Identity();
  return d;
}

TEST_F(RandomStreamsTest, WorldFeaturesKeepTheirDrawsWhenOthersChange) {
  const Draws both = Apply(
      WriteScenario("both", std::string("  errors:\n") + kGeometry + "  sensors:\n" + kTracker));
  const Draws tracker_only =
      Apply(WriteScenario("tracker_only", std::string("  sensors:\n") + kTracker));
  const Draws extra_sensor_first =
      Apply(WriteScenario("extra_first", std::string("  errors:\n") + kGeometry + "  sensors:\n" +
                                             kSecondTracker + kTracker));
  using testing::MatricesNear;
  EXPECT_TRUE(MatricesNear(both.X_WS_true.matrix(), tracker_only.X_WS_true.matrix(), 0.0));
  EXPECT_TRUE(MatricesNear(both.X_WS_true.matrix(), extra_sensor_first.X_WS_true.matrix(), 0.0));
  EXPECT_TRUE(
      MatricesNear(both.X_WT_actual.matrix(), extra_sensor_first.X_WT_actual.matrix(), 0.0));
  // And the draws are real: the placement error moved the station.
  EXPECT_GT((both.X_WS_true.translation() - Eigen::Vector3d(2, 1, 0.7)).norm(), 1e-4);
}

TEST_F(RandomStreamsTest, AnEntrysOwnSeedFixesItsDrawsAcrossRunSeeds) {
  // `seed: 5` on the entry, run seed 11: the draws of a run seeded with 5.
  const std::string fixed =
      "    - type: robot_geometry\n      robot: panda\n      seed: 5\n"
      "      random: {translation_m: 0.001, rotation_rad: 0.001}\n";
  const Draws pinned = Apply(
      WriteScenario("pinned", std::string("  errors:\n") + fixed + "  sensors:\n" + kTracker));
  const Draws run5 = Apply(
      WriteScenario("run5", std::string("  errors:\n") + kGeometry + "  sensors:\n" + kTracker, 5));
  const Draws run11 = Apply(WriteScenario(
      "run11", std::string("  errors:\n") + kGeometry + "  sensors:\n" + kTracker, 11));
  using testing::MatricesNear;
  EXPECT_TRUE(MatricesNear(pinned.X_WT_actual.matrix(), run5.X_WT_actual.matrix(), 0.0));
  EXPECT_GT((pinned.X_WT_actual.translation() - run11.X_WT_actual.translation()).norm(), 1e-6);
  // The entry without its own seed still follows the run: the tracker.
  EXPECT_TRUE(MatricesNear(pinned.X_WS_true.matrix(), run11.X_WS_true.matrix(), 0.0));
}

}  // namespace
}  // namespace testbed::runner
