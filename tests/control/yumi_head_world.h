#pragma once
// The YuMi head scene with the right arm at the follow scenarios' start
// pose (the platform framing the head), for the ToF geometry tests.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "sim/world.h"

namespace testbed::testing {

inline Eigen::VectorXd YumiFollowStartQ() {
  Eigen::VectorXd q(7);
  q << 0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913;
  return q;
}

inline std::unique_ptr<sim::World> YumiHeadWorldAtStart() {
  sim::World::Options o;
  o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/yumi_head.xml";
  auto world = std::make_unique<sim::World>(o);
  world->SetJointState(world->Robot("yumi_right"), YumiFollowStartQ(), Eigen::VectorXd::Zero(7));
  return world;
}

}  // namespace testbed::testing
