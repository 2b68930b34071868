// MuJoCo's warnings are caught, counted and kept (the report and the test
// fixture rely on it), and its fatal errors become exceptions instead of a
// prompt that waits on stdin.

#include "sim/mujoco_handles.h"

#include <cmath>
#include <string>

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

TEST(MujocoHandlesTest, AFatalErrorThrows) {
  MjModelPtr model = LoadModel(kPanda);
  EXPECT_THROW(mju_error("deliberate"), MujocoError);
}

}  // namespace
}  // namespace testbed::sim
