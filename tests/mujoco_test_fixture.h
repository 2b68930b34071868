#pragma once
// A test fixture that fails any test during which MuJoCo warned (unstable
// simulation, full contact or constraint buffers, singular inertia): such a
// test would be asserting on numbers MuJoCo itself distrusts.

#include <gtest/gtest.h>

#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim::InstallMujocoErrorHandlers();
    sim::ResetMujocoWarnings();
  }
  void TearDown() override {
    EXPECT_EQ(sim::MujocoWarningCount(), 0)
        << "MuJoCo warned during the test; the last warning: " << sim::LastMujocoWarning();
  }
};

}  // namespace testbed::testing
