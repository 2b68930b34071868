#pragma once
// Named tolerances and an Eigen comparison that prints the mismatch, shared by
// every test binary.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace testbed::testing {

/// Agreement of two exact implementations of the same kinematics (ours vs
/// MuJoCo): both compose ~10 double-precision transforms, so 1e-9 leaves six
/// orders of margin over rounding while catching any wrong parameter.
inline constexpr double kKinematicsAgreementTol = 1e-9;

/// Central differences with step h ≈ ∛ε ≈ 6e-6 have truncation error O(h²)·|f'''|
/// ~ 1e-11 and rounding error O(ε/h) ~ 4e-11 for unit-scale functions; 1e-8
/// is safely above both.
inline constexpr double kCentralDifferenceStep = 6e-6;
inline constexpr double kCentralDifferenceTol = 1e-8;

/// Compares two matrices entry-wise; on failure prints both and the largest
/// difference with its position.
::testing::AssertionResult MatricesNear(const Eigen::MatrixXd& expected,
                                        const Eigen::MatrixXd& actual, double tolerance);

/// A URDF <origin>: translation xyz, rotation R = Rz(yaw)·Ry(pitch)·Rx(roll)
/// for rpy = (roll, pitch, yaw), about fixed axes.
inline Eigen::Isometry3d UrdfPose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

}  // namespace testbed::testing
