#include "control/quaternion_error.h"

#include <cmath>

namespace testbed::control {

Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  if (n == 0.0) return Eigen::Vector3d::Zero();
  // arccos(q_r) = atan2(|v|, q_r) for a unit quaternion, but stable near 0.
  return v / n * std::atan2(n, q.w());
}

Eigen::Vector3d QuaternionLogError(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_r) {
  Eigen::Quaterniond dq = q * q_r.conjugate();
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  return QuaternionLog(dq);
}

Eigen::Quaterniond QuaternionFromAngles(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()));
}

}  // namespace testbed::control
