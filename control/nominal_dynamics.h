#pragma once
// The controller's own dynamic model: a MuJoCo model loaded from the nominal
// MJCF (no injected errors), used only for inverse dynamics. It never reads
// the simulated world.

#include <string>

#include <Eigen/Core>

#include "models/kinematics/robot_description.h"
#include "sim/mujoco_handles.h"

namespace testbed::control {

class NominalDynamics {
 public:
  /// Loads `mjcf_path` and binds `robot`'s joints; throws on failure.
  NominalDynamics(const std::string& mjcf_path, const models::RobotDescription& robot);

  int num_joints() const { return static_cast<int>(dof_address_.size()); }

  /// Joint torques τ = M(q)·ddq + c(q, dq) + g(q) (mj_inverse), with all other
  /// bodies of the model at rest. Writes into `tau` (sized num_joints()).
  void InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                       const Eigen::VectorXd& ddq, Eigen::VectorXd* tau);
  /// Gravity and velocity-product torques only (ddq = 0).
  void BiasTorques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::VectorXd* tau);

 private:
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  std::vector<int> qpos_address_;
  std::vector<int> dof_address_;
};

}  // namespace testbed::control
