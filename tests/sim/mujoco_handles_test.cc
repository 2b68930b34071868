// MuJoCo's warnings are caught, counted and kept (the report and the test
// fixture rely on it), and its fatal errors become exceptions instead of a
// prompt that waits on stdin.

#include "mujoco_adapter/mujoco_handles.h"

#include <cmath>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace testbed::sim {
namespace {

const std::string kPanda = std::string(TESTBED_MODELS_DIR) + "/panda.xml";

TEST(MujocoHandlesTest, AnUnstableStateIsAWarningWithItsText) {
  MjModelPtr model = LoadModel(kPanda);
  MjDataPtr data(mj_makeData(model.get()));
  ResetMujocoWarnings();
  data->qpos[0] = std::nan("");  // MuJoCo resets the state and warns
  mj_step(model.get(), data.get());
  EXPECT_EQ(MujocoWarningCount(), 1);
  ASSERT_EQ(MujocoWarnings().size(), 1u);
  EXPECT_NE(MujocoWarnings()[0].find("QPOS"), std::string::npos) << MujocoWarnings()[0];
  EXPECT_EQ(LastMujocoWarning(), MujocoWarnings()[0]);
  ResetMujocoWarnings();
  EXPECT_EQ(MujocoWarningCount(), 0);
  EXPECT_TRUE(MujocoWarnings().empty());
}

// Makes an unstable step on `n` data of a model of its own (MuJoCo warns
// once per data); returns what this thread's capture saw.
int WarnOnThisThread(int n) {
  const MujocoWarningCapture capture;
  MjModelPtr model = LoadModel(kPanda);
  for (int i = 0; i < n; ++i) {
    MjDataPtr data(mj_makeData(model.get()));
    data->qpos[0] = std::nan("");
    mj_step(model.get(), data.get());
  }
  return capture.count();
}

TEST(MujocoHandlesTest, EachThreadCapturesItsOwnWarnings) {
  ResetMujocoWarnings();
  int seen[2] = {-1, -1};
  std::thread a([&] { seen[0] = WarnOnThisThread(1); });
  std::thread b([&] { seen[1] = WarnOnThisThread(3); });
  a.join();
  b.join();
  EXPECT_EQ(seen[0], 1);
  EXPECT_EQ(seen[1], 3);
  EXPECT_EQ(MujocoWarningCount(), 4);  // the process-wide count sees them all
  ResetMujocoWarnings();
}

TEST(MujocoHandlesTest, TheInnermostCaptureReceivesAWarning) {
  const MujocoWarningCapture outer;
  {
    const MujocoWarningCapture inner;
    EXPECT_EQ(WarnOnThisThread(2), 2);
    EXPECT_EQ(inner.count(), 0);
  }
  mju_warning("direct");
  EXPECT_EQ(outer.count(), 1);
  ASSERT_EQ(outer.warnings().size(), 1u);
  EXPECT_EQ(outer.warnings()[0], "direct");
  ResetMujocoWarnings();
}

TEST(MujocoHandlesTest, AFatalErrorThrows) {
  MjModelPtr model = LoadModel(kPanda);
  EXPECT_THROW(mju_error("deliberate"), MujocoError);
}

}  // namespace
}  // namespace testbed::sim
