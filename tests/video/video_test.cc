// `run --video` encodes every frame the run wrote into DIR/video.mp4, and the
// report page embeds it. Needs ffmpeg and ffprobe (ctest label video): skipped
// when they are not installed.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "runner/run/video_encoder.h"
#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;

std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

TEST(VideoTest, VideoHasEveryFrame) {
  const std::string ffmpeg = testbed::runner::FindOnPath("ffmpeg");
  const std::string ffprobe = testbed::runner::FindOnPath("ffprobe");
  if (ffmpeg.empty() || ffprobe.empty()) GTEST_SKIP() << "ffmpeg or ffprobe is not on PATH";

  const fs::path out = FreshTempDir("video");
  const std::string scenario =
      std::string(TESTBED_SCENARIOS_DIR) + "/../tests/runner/data/valid_panda.yaml";
  const auto result = RunCli("run " + scenario + " --video --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;

  int frames = 0;
  for (const auto& entry : fs::directory_iterator(out / "frames"))
    frames += entry.path().extension() == ".png";
  ASSERT_EQ(frames, 3);  // the fixture's render.frames
  ASSERT_TRUE(fs::is_regular_file(out / "video.mp4"));
  const std::string counted = Capture(ffprobe +
                                      " -v error -count_frames -select_streams v:0 -show_entries "
                                      "stream=nb_read_frames,pix_fmt,r_frame_rate -of csv=p=0 " +
                                      (out / "video.mp4").string());
  // codec-independent facts: every frame, yuv420p, the render block's 6 fps.
  EXPECT_NE(counted.find("yuv420p"), std::string::npos) << counted;
  EXPECT_NE(counted.find("6/1"), std::string::npos) << counted;
  std::string count = ",";
  count += std::to_string(frames);  // (not "," + …: GCC 12's -Wrestrict false positive)
  EXPECT_NE(counted.find(count), std::string::npos) << counted;
  // Nothing of the encoding is left beside it.
  EXPECT_FALSE(fs::exists(out / ".video.log"));
  EXPECT_FALSE(fs::exists(out / ".video.partial.mp4"));
  EXPECT_NE(ReadTextFile(out / "index.html")
                .find("<video controls preload=\"metadata\" src=\"video.mp4\">"),
            std::string::npos);

  // A run without --video into the same folder removes the stale video.
  const auto again = RunCli("run " + scenario + " --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_EQ(ReadTextFile(out / "index.html").find("<video"), std::string::npos);
  fs::remove_all(out);
}

// --video on a scenario that renders nothing: the run passes, says why
// there is no video, and writes none (it used to stay silent).
TEST(VideoTest, NoFramesMeansAWarningAndNoVideo) {
  if (testbed::runner::FindOnPath("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const fs::path out = FreshTempDir("video_none");
  const std::string scenario =
      std::string(TESTBED_SCENARIOS_DIR) + "/../tests/runner/data/no_render.yaml";
  const auto result = RunCli("run " + scenario + " --video --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("warning: --video: tiny_panda_no_render rendered no frames (no "
                               "step has a render: block), so no video.mp4 is written"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  fs::remove_all(out);
}

}  // namespace
