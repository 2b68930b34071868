// `testbed describe`: the key and metric reference, the cameras of a model,
// and the README tables generated from them.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "runner/report/describe.h"
#include "runner/report/describe_cameras.h"
#include "runner/report/generated_docs.h"
#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

using testing::RunCli;

const std::string kReadme =
    (std::filesystem::path(TESTBED_SCENARIOS_DIR).parent_path() / "README.md").string();

TEST(DescribeTest, ATypeListsItsKeysWithDefaultsAndItsMetrics) {
  const std::string text = DescribeType("calibrate_geometry", false);
  EXPECT_NE(text.find("  poses  integer, default 50, in [1, 10000]; <= candidates\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  robot  string, default required"), std::string::npos);
  EXPECT_NE(text.find("  position_rms_after_true_mm [mm]\n"), std::string::npos);
  // A map with its own table points to it.
  EXPECT_NE(DescribeType("track_joint_trajectory", false).find("testbed describe render"),
            std::string::npos);
  const std::string render = DescribeType("render", false);
  EXPECT_NE(render.find("  quality  enum{report|fast}, default report"), std::string::npos);
}

// The file's own keys: its top level, pointing to the world: map's table.
TEST(DescribeTest, TheTopLevelAndTheWorldMapAreDescribed) {
  const std::string top = DescribeType("scenario", false);
  EXPECT_NE(top.find("  seed  integer, default 0, in [0, 9.0072e+15]"), std::string::npos) << top;
  EXPECT_NE(top.find("(its keys: testbed describe world)"), std::string::npos) << top;
  EXPECT_NE(top.find("  expect.*  map"), std::string::npos) << top;
  const std::string world = DescribeType("world", true);
  EXPECT_NE(world.find("| `integrator` | enum{euler\\|rk4\\|implicit} |"), std::string::npos)
      << world;
  EXPECT_NE(world.find("| `timestep_s` | number | s | 0.001 | in [1e-05, 0.01] |"),
            std::string::npos)
      << world;
  EXPECT_NE(DescribeType("scenario", true).find("[world](#world-map-of-the-top-level)"),
            std::string::npos);
}

TEST(DescribeTest, MarkdownHasOneRowPerKey) {
  const std::string md = DescribeType("laser_tracker", true);
  EXPECT_NE(md.find("| `distance_sigma_ppm` | number | ppm | 1.5 | in [0, 1000] |"),
            std::string::npos)
      << md;
}

TEST(DescribeTest, AnUnknownTypeNamesTheKnownOnes) {
  try {
    DescribeType("teleport", false);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("unknown type 'teleport' (expected one of: "
                                   "scenario, world, track_joint_trajectory, plan_joint_path"),
        std::string::npos)
        << e.what();
  }
  const testing::CommandResult r = RunCli("describe teleport");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("describe: unknown type 'teleport'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("laser_tracker"), std::string::npos);
}

TEST(DescribeTest, TheOverviewListsEveryType) {
  const testing::CommandResult r = RunCli("describe");
  EXPECT_EQ(r.exit_code, 0);
  for (const std::string& type : DescribableTypes()) {
    EXPECT_NE(r.output.find("  " + type + " "), std::string::npos) << type;
  }
}

TEST(DescribeTest, CamerasOfTheBundledSceneIncludeTheOnesScenariosUse) {
  const std::string text = DescribeCameras("scene", false);
  EXPECT_NE(text.find("  panda_view  world\n"), std::string::npos) << text;
  // The camera the head-following scenarios render from.
  EXPECT_NE(DescribeCameras("yumi_head", false).find("head_view"), std::string::npos);
  const testing::CommandResult r = RunCli("describe cameras scene");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("panda_view"), std::string::npos);
  const testing::CommandResult missing = RunCli("describe cameras no_such_model.xml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("model file not found: no_such_model.xml (an MJCF path, or a "
                                "bundled model: kr5, panda"),
            std::string::npos)
      << missing.output;
}

// README.md's generated blocks and docs/scenario_keys.md are what the key
// tables give today.
TEST(DescribeTest, TheReadmeTablesAreUpToDate) {
  const std::vector<std::string> stale = StaleGeneratedDocs(kReadme);
  EXPECT_TRUE(stale.empty()) << stale.front() << " differs from the key tables; regenerate with: "
                             << kRegenerateDocsCommand;
}

// The command CI could run: exit 1 naming the stale file and the fix, and
// --update-readme makes it pass.
TEST(DescribeTest, CheckReadmeFailsOnAStaleCopyUntilUpdated) {
  const std::filesystem::path dir = testing::FreshTempDir("describe_readme");
  std::filesystem::create_directories(dir);
  const std::filesystem::path readme = dir / "README.md";
  std::ofstream(readme) << testing::ReadTextFile(kReadme);  // no docs/ beside it
  const testing::CommandResult stale = RunCli("describe --check-readme " + readme.string());
  EXPECT_EQ(stale.exit_code, 1);
  EXPECT_NE(stale.output.find(
                (dir / "docs" / "scenario_keys.md").string() +
                ": out of date with the key tables; regenerate with: " + kRegenerateDocsCommand),
            std::string::npos)
      << stale.output;
  EXPECT_EQ(RunCli("describe --update-readme " + readme.string()).exit_code, 0);
  EXPECT_EQ(RunCli("describe --check-readme " + readme.string()).exit_code, 0);
  std::filesystem::remove_all(dir);
}

TEST(DescribeTest, AReadmeWithoutTheMarkersIsRefused) {
  EXPECT_THROW(WithGeneratedBlocks("# no blocks\n"), std::runtime_error);
}

}  // namespace
}  // namespace testbed::runner
