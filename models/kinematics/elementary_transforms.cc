#include "models/kinematics/elementary_transforms.h"

#include <algorithm>
#include <cmath>

namespace testbed::models {
namespace {

Eigen::Isometry3d Rotation(double angle_rad, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
  return X;
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

}  // namespace

Eigen::Isometry3d RotX(double a) { return Rotation(a, Eigen::Vector3d::UnitX()); }
Eigen::Isometry3d RotY(double a) { return Rotation(a, Eigen::Vector3d::UnitY()); }
Eigen::Isometry3d RotZ(double a) { return Rotation(a, Eigen::Vector3d::UnitZ()); }
Eigen::Isometry3d TransX(double d) { return Translation(d * Eigen::Vector3d::UnitX()); }
Eigen::Isometry3d TransY(double d) { return Translation(d * Eigen::Vector3d::UnitY()); }
Eigen::Isometry3d TransZ(double d) { return Translation(d * Eigen::Vector3d::UnitZ()); }

Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& p_m, const Eigen::Vector3d& rpy_rad) {
  return Translation(p_m) * RotX(rpy_rad.x()) * RotY(rpy_rad.y()) * RotZ(rpy_rad.z());
}

double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // atan2 of the axis-angle form keeps full precision near zero, where
  // acos((tr - 1) / 2) loses half the digits.
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  const Eigen::Vector3d w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * w.norm(), 0.5 * (R.trace() - 1.0));
}

}  // namespace testbed::models
