#pragma once
// Elementary homogeneous transforms used by every kinematic convention here
// (seed 002 eq. 1 and 4, seed 004 eq. 2.27, seed 001's complete model).

#include <Eigen/Geometry>

namespace testbed::models {

/// Rotation by `angle_rad` about the x, y or z axis of the current frame.
Eigen::Isometry3d RotX(double angle_rad);
Eigen::Isometry3d RotY(double angle_rad);
Eigen::Isometry3d RotZ(double angle_rad);

/// Translation by `distance_m` along the x, y or z axis of the current frame.
Eigen::Isometry3d TransX(double distance_m);
Eigen::Isometry3d TransY(double distance_m);
Eigen::Isometry3d TransZ(double distance_m);

/// Pose from a translation (m) and a rotation given as roll-pitch-yaw (rad),
/// applied as Rx(roll)·Ry(pitch)·Rz(yaw), the order of seed 001's base and
/// tool terms [Tx Ty Tz Rx Ry Rz].
Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& p_m, const Eigen::Vector3d& rpy_rad);

/// Angle (rad) of the rotation that takes R_a onto R_b.
double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace testbed::models
