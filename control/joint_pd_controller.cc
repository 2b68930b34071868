#include "control/joint_pd_controller.h"

#include <stdexcept>

namespace testbed::control {

bool JointPdController::Options::IsValid(std::string* why) const {
  const Eigen::Index n = kp_Nm_per_rad.size();
  if (n == 0 || kd_Nms_per_rad.size() != n || tau_max_Nm.size() != n) {
    *why = "kp, kd and tau_max must have one entry per joint (got " + std::to_string(n) + ", " +
           std::to_string(kd_Nms_per_rad.size()) + ", " + std::to_string(tau_max_Nm.size()) + ")";
    return false;
  }
  if ((kp_Nm_per_rad.array() < 0).any() || (kd_Nms_per_rad.array() < 0).any() ||
      (tau_max_Nm.array() <= 0).any()) {
    *why = "gains must be >= 0 and tau_max > 0";
    return false;
  }
  return true;
}

JointPdController::JointPdController(Options options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("JointPdController: " + why);
}

void JointPdController::Compute(const JointReference& reference, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& dq, const Eigen::VectorXd& tau_ff,
                                Eigen::VectorXd* tau) const {
  tau->noalias() = options_.kp_Nm_per_rad.cwiseProduct(reference.q - q) +
                   options_.kd_Nms_per_rad.cwiseProduct(reference.dq - dq);
  if (tau_ff.size() == tau->size()) *tau += tau_ff;
  *tau = tau->cwiseMax(-options_.tau_max_Nm).cwiseMin(options_.tau_max_Nm);
}

}  // namespace testbed::control
