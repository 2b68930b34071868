#pragma once
// Quaternion logarithm and orientation error (seed 004 §2.2, eq. 2.9–2.11,
// after Ude et al. 2014).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace testbed::control {

/// log(q) of a unit quaternion as a 3-vector (eq. 2.11): v/|v|·arccos(q_r),
/// zero when |v| = 0. Uses atan2 for accuracy near the identity.
Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q);

/// log(q·q̄_r) (eq. 2.18's error), with q·q̄_r taken in the hemisphere
/// q_r ≥ 0 so the result is the shortest rotation: |result| = angle/2 ≤ π/2.
/// 2·result is the rotation vector taking q_r to q (eq. 2.10).
Eigen::Vector3d QuaternionLogError(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_r);

/// The rotation R = Rz(φ)·Ry(ψ)·Rx(θ) of the thesis's angles θ, ψ, φ about
/// x, y, z (§4: θ, ψ, φ are the rotations about x, y, z) as a quaternion.
Eigen::Quaterniond QuaternionFromAngles(const Eigen::Vector3d& theta_psi_phi);

}  // namespace testbed::control
