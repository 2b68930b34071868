#pragma once
// Named tolerances and an Eigen comparison that prints the mismatch, shared by
// every test binary.

#include <string>

#include <Eigen/Core>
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

}  // namespace testbed::testing
