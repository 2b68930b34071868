#pragma once
// Joint-space PD with an optional feedforward torque, saturated to the
// actuator limits: τ = τ_ff + Kp·(q_ref − q) + Kd·(dq_ref − dq).

#include <string>

#include <Eigen/Core>

#include "control/joint_trajectory.h"

namespace testbed::control {

class JointPdController {
 public:
  struct Options {
    Eigen::VectorXd kp_Nm_per_rad;   ///< proportional gains, one per joint
    Eigen::VectorXd kd_Nms_per_rad;  ///< derivative gains, one per joint
    Eigen::VectorXd tau_max_Nm;      ///< symmetric saturation, one per joint

    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument with the reason if the options are invalid.
  explicit JointPdController(Options options);

  int num_joints() const { return static_cast<int>(options_.kp_Nm_per_rad.size()); }

  /// Torque command for the measured (q, dq); `tau_ff` may be zero-sized
  /// (no feedforward). Writes into `tau` (sized num_joints()).
  void Compute(const JointReference& reference, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
               const Eigen::VectorXd& tau_ff, Eigen::VectorXd* tau) const;

 private:
  Options options_;
};

}  // namespace testbed::control
