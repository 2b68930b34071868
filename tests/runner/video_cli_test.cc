// `run --video` is refused before anything runs when it cannot be honoured:
// with --no-render (no frames to encode) or without ffmpeg on PATH. Encoding
// itself is tested in tests/video/ (label video, needs ffmpeg).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::RunCli;
using testbed::testing::RunnerData;

TEST(VideoCliTest, RefusedWithNoRender) {
  const fs::path out = FreshTempDir("video_no_render");
  const auto result = RunCli("run " + RunnerData("valid_panda.yaml") +
                             " --video --no-render --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("error: --video encodes the frames: it cannot go with --no-render"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(VideoCliTest, RefusedWithoutFfmpegBeforeAnythingRuns) {
  const fs::path out = FreshTempDir("video_no_ffmpeg");
  const fs::path empty = FreshTempDir("video_empty_path");
  fs::create_directories(empty);
  // The shell popen starts is /bin/sh by its full path, and so is the CLI:
  // only the CLI's own search for ffmpeg sees this PATH.
  const char* saved = std::getenv("PATH");
  const std::string old_path = saved != nullptr ? saved : "";
  setenv("PATH", empty.c_str(), 1);
  const auto result =
      RunCli("run " + RunnerData("valid_panda.yaml") + " --video --out " + out.string());
  setenv("PATH", old_path.c_str(), 1);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("error: --video needs ffmpeg on PATH"), std::string::npos)
      << result.output;
  // Nothing ran: not even the output folder exists.
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(empty);
}

}  // namespace
