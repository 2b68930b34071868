#pragma once
// The controller's own dynamic model of the whole scene: one MuJoCo model
// loaded from the nominal MJCF (no injected errors), used only for inverse
// dynamics. It never reads the simulated world. Every arm writes the motion
// whose torques it wants into the one mjData, then a single inverse pass
// serves them all: the arms are separate kinematic trees (contacts are
// disabled), so each arm's rows depend on its own joints only.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/robot_description.h"
#include "sim/mujoco_handles.h"

namespace testbed::control {

class NominalDynamics {
 public:
  /// Loads `mjcf_path`; throws on failure.
  explicit NominalDynamics(const std::string& mjcf_path);

  /// Binds `robot`'s joints and returns the arm's index; throws if the model
  /// lacks one of them.
  int AddArm(const models::RobotDescription& robot);
  int num_arms() const { return static_cast<int>(arms_.size()); }
  int num_joints(int arm) const;

  /// The motion whose torques arm `arm` wants from the next Solve(); the
  /// other arms' entries are left as they are.
  void SetMotion(int arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                 const Eigen::VectorXd& ddq);
  /// One inverse-dynamics pass for every arm: τ = M(q)·ddq + c(q, dq) +
  /// g(q) − passive, as mj_inverse gives it without constraint forces.
  void Solve();
  /// Arm `arm`'s rows of the last Solve() (into `tau`, sized num_joints).
  void Torques(int arm, Eigen::VectorXd* tau) const;

  /// SetMotion, Solve and Torques for one arm.
  void InverseDynamics(int arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                       const Eigen::VectorXd& ddq, Eigen::VectorXd* tau);

 private:
  struct Arm {
    std::vector<int> qpos_address;
    std::vector<int> dof_address;
  };
  const Arm& arm(int index) const;

  std::string mjcf_path_;
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  std::vector<Arm> arms_;
  bool rigid_body_only_ = false;  ///< Solve() may skip mj_inverse's unused stages
};

}  // namespace testbed::control
