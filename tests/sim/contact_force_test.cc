// ContactForceMonitor (sim/contact_force.h): the normal force MuJoCo's solver
// resolves between a mocap plate and a ball resting on it is the ball's
// weight; contacts with bodies outside the set do not count.

#include "sim/contact_force.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "mujoco_adapter/mujoco_handles.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

class ContactForceTest : public testbed::testing::MujocoTest {};

TEST_F(ContactForceTest, RestingBallPressesWithItsWeight) {
  MjModelPtr model = LoadModel(std::string(TESTBED_TEST_DATA_DIR) + "/contact_pair.xml");
  MjDataPtr data(mj_makeData(model.get()));
  const int robot = mj_name2id(model.get(), mjOBJ_BODY, "robot");
  const int qadr = model->jnt_qposadr[model->body_jntadr[robot]];
  data->qpos[qadr + 2] = 0.14;  // touching the plate's top face (0.11) from above
  const ContactForceMonitor plate(model.get(), "plate", {"robot"});
  const ContactForceMonitor floor_only(model.get(), "plate", {"bystander"});
  mj_forward(model.get(), data.get());
  EXPECT_EQ(floor_only.NormalForce(model.get(), data.get()), 0.0);
  for (int k = 0; k < 2000; ++k) mj_step(model.get(), data.get());
  // At rest the contact carries m·g; 1 % for the soft contact's residual
  // velocity after 2 s of settling.
  EXPECT_NEAR(plate.NormalForce(model.get(), data.get()), 2.0 * 9.81, 0.2);
  // The bystander rests on the floor, not on the plate.
  EXPECT_EQ(floor_only.NormalForce(model.get(), data.get()), 0.0);
  // The same set given as the subtree rooted at the ball's body.
  const ContactForceMonitor by_root =
      ContactForceMonitor::WithSubtree(model.get(), "plate", "robot");
  EXPECT_NEAR(by_root.NormalForce(model.get(), data.get()), 2.0 * 9.81, 0.2);
  EXPECT_THROW(ContactForceMonitor(model.get(), "plate", {"nobody"}), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sim
