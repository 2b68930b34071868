// A calibration step with `render:` captures stills of its measurement poses
// with the tracker's beam drawn, and rendering changes no metric: the report
// of a rendered run is byte for byte the report of a --no-render run.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/render/png_writer.h"
#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

// Pixels of the beam's colour (kBeamRgba, unlit): strong red, little else.
int BeamPixels(const testbed::sim::Image& image) {
  int n = 0;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    if (image.rgb[i] > 200 && image.rgb[i + 1] < 80 && image.rgb[i + 2] < 80) ++n;
  }
  return n;
}

TEST(CalibrationFramesTest, StillsWithBeamAndTheSameReport) {
  const fs::path root = FreshTempDir("calibration_frames");
  const std::string file = RunnerData("calibration_render.yaml");
  const auto rendered = RunCli("run " + file + " --out " + (root / "rendered").string());
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  const auto headless =
      RunCli("run " + file + " --no-render --out " + (root / "headless").string());
  ASSERT_EQ(headless.exit_code, 0) << headless.output;

  const std::string report = ReadTextFile(root / "rendered" / "report.json");
  ASSERT_FALSE(report.empty());
  EXPECT_EQ(report, ReadTextFile(root / "headless" / "report.json"));
  EXPECT_FALSE(fs::exists(root / "headless" / "frames"));

  // frames: 5 of the 26 poses, numbered from 0.
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", i);
    const fs::path png = root / "rendered" / "frames" / name;
    ASSERT_TRUE(fs::exists(png)) << png;
    // The beams to the reflectors read at the pose: a few dozen pixels at
    // least (2 px wide, hundreds of pixels long from the station).
    EXPECT_GT(BeamPixels(testbed::sim::ReadPng(png.string())), 40) << name;
  }
  EXPECT_FALSE(fs::exists(root / "rendered" / "frames" / "frame_00005.png"));
  fs::remove_all(root);
}

// `camera: auto` frames the robot and the tracker's station (a yellow
// marker the explicit view of the file leaves small): both in the frame.
TEST(CalibrationFramesTest, TheAutoFramedCameraShowsTheStationAndTheBeams) {
  const fs::path root = FreshTempDir("calibration_frames_auto");
  const auto run = RunCli("run " + RunnerData("calibration_render.yaml") +
                          " --set steps.calibration.render.camera=auto"
                          " --set steps.calibration.render.frames=1 --out " +
                          root.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const testbed::sim::Image image =
      testbed::sim::ReadPng((root / "frames/frame_00000.png").string());
  fs::remove_all(root);
  int station = 0;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    if (image.rgb[i] > 150 && image.rgb[i + 1] > 150 && image.rgb[i + 2] < 90) ++station;
  }
  EXPECT_GT(station, 20);
  EXPECT_GT(BeamPixels(image), 40);
}

TEST(CalibrationFramesTest, UnknownCameraIsRefusedAtItsKey) {
  const auto result = RunCli("validate " + RunnerData("calibration_render.yaml") +
                             " --set steps.calibration.render.camera=no_such_camera");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("steps[0].render.camera: the model has no camera 'no_such_camera'"),
            std::string::npos)
      << result.output;
}

}  // namespace
