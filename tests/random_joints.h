#pragma once
// A uniformly random joint vector inside a description's limits, written
// into a MuJoCo model's qpos by the description's hinge names: what the
// model-export tests (URDF, MJCF) compare the chain against.

#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "models/kinematics/robot_description.h"

namespace testbed::testing {

inline Eigen::VectorXd SetRandomJoints(const models::RobotDescription& robot,
                                       const mjModel* model, mjData* data,
                                       std::mt19937_64* rng) {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(*rng);
    const std::string& name = robot.joint_names[static_cast<size_t>(i)];
    const int j = mj_name2id(model, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::invalid_argument("the model has no joint '" + name + "'");
    data->qpos[model->jnt_qposadr[j]] = q[i];
  }
  return q;
}

}  // namespace testbed::testing
