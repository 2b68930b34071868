#include "control/pseudo_inverse.h"

#include <cmath>
#include <stdexcept>

namespace testbed::control {

RedundancyResolver::RedundancyResolver(int num_joints)
    : X_(6, num_joints), J_pinv_(num_joints, 6), N_(num_joints, num_joints) {
  if (num_joints < 6) {
    throw std::invalid_argument("RedundancyResolver: needs >= 6 joints, got " +
                                std::to_string(num_joints));
  }
  JJt_.setIdentity();
  lu_.compute(JJt_);
  J_pinv_.setZero();
  N_.setIdentity();
}

bool RedundancyResolver::Compute(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  JJt_.noalias() = J * J.transpose();
  lu_.compute(JJt_);
  rcond_ = lu_.rcond();
  if (!(rcond_ > 1e-12)) return false;
  X_.noalias() = lu_.solve(J);  // column by column: P·A·x_i = P·b_i (eq. 2.6)
  J_pinv_ = X_.transpose();
  N_.setIdentity();
  N_.noalias() -= J_pinv_ * J;
  return true;
}

void RedundancyResolver::Solve(const Eigen::Matrix<double, 6, 1>& xi, const Eigen::VectorXd& b,
                               Eigen::VectorXd* dq) const {
  dq->noalias() = J_pinv_ * xi;
  dq->noalias() += N_ * b;
}

}  // namespace testbed::control
