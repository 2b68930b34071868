#pragma once
// Poses out of MuJoCo's arrays (pos + quat, or pos + row-major 3×3 matrix).

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace testbed::sim {

/// Pose from MuJoCo's pos[3] and unit quaternion quat[4] = (w, x, y, z).
inline Eigen::Isometry3d PoseFromPosQuat(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return X;
}

/// Pose from MuJoCo's pos[3] and row-major rotation matrix mat[9].
inline Eigen::Isometry3d PoseFromPosMat(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
  return X;
}

}  // namespace testbed::sim
