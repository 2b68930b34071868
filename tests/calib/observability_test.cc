// The observability analysis (truncated SVD of a column-scaled Jacobian) on
// Jacobians whose null directions are known by construction.

#include "calib/observability.h"

#include <cmath>
#include <random>

#include <Eigen/QR>
#include <gtest/gtest.h>

namespace testbed::calib {
namespace {

Eigen::MatrixXd Gram(const Eigen::MatrixXd& J, const Eigen::VectorXd& scales) {
  const Eigen::MatrixXd Js = J * scales.asDiagonal();
  return Js.transpose() * Js;
}

Eigen::MatrixXd RandomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < cols; ++k) M(i, k) = n(rng);
  return M;
}

TEST(ObservabilityTest, FindsTheCombinationTwoEqualColumnsLeaveOut) {
  Eigen::MatrixXd J = RandomMatrix(40, 4, 1);
  J.col(2) = J.col(0);  // parameters 0 and 2 act the same way
  const Observability o =
      AnalyseObservability(Gram(J, Eigen::Vector4d::Ones()), Eigen::Vector4d::Ones());
  EXPECT_EQ(o.rank, 3);
  EXPECT_EQ(o.num_parameters(), 4);
  // The dropped direction is (1, 0, −1, 0)/√2, up to sign.
  const Eigen::Vector4d expected = Eigen::Vector4d(1, 0, -1, 0) / std::sqrt(2.0);
  EXPECT_NEAR(std::abs(o.directions.col(3).dot(expected)), 1.0, 1e-9);
  EXPECT_EQ(o.DescribeDropped(0, {"a", "b", "c", "d"}, 2), "+0.71 a -0.71 c");
  EXPECT_EQ(o.condition_number(), 1e16);
  EXPECT_LT(o.identified_condition_number(), 1e2);
}

TEST(ObservabilityTest, ScalesDecideWhatCountsAsWeak) {
  // Column 1 is 1e-4 of column 0 in raw units; scaled by 1e4 they are alike.
  Eigen::MatrixXd J = RandomMatrix(30, 2, 2);
  J.col(1) *= 1e-4;
  const Eigen::Vector2d unit(1.0, 1.0), scaled(1.0, 1e4);
  EXPECT_EQ(AnalyseObservability(Gram(J, unit), unit).rank, 1);
  const Observability o = AnalyseObservability(Gram(J, scaled), scaled);
  EXPECT_EQ(o.rank, 2);
  // The basis maps scaled coordinates back to parameter units.
  const Eigen::MatrixXd B = o.ObservableBasis();
  EXPECT_TRUE(B.isApprox(scaled.asDiagonal() * o.directions, 1e-12));
}

TEST(ObservabilityTest, ThresholdIsRelativeToTheLargestSingularValue) {
  // Singular values 1, 1e-2, 1e-4 by construction (orthonormal U, V).
  const Eigen::MatrixXd U =
      Eigen::HouseholderQR<Eigen::MatrixXd>(RandomMatrix(10, 3, 3)).householderQ() *
      Eigen::MatrixXd::Identity(10, 3);
  const Eigen::MatrixXd V =
      Eigen::HouseholderQR<Eigen::MatrixXd>(RandomMatrix(3, 3, 4)).householderQ();
  const Eigen::MatrixXd J = U * Eigen::Vector3d(1.0, 1e-2, 1e-4).asDiagonal() * V.transpose();
  const Eigen::Vector3d ones = Eigen::Vector3d::Ones();
  ObservabilityOptions options;
  options.min_relative_singular_value = 1e-3;
  const Observability o = AnalyseObservability(Gram(J, ones), ones, options);
  EXPECT_EQ(o.rank, 2);
  EXPECT_NEAR(o.singular_values[1], 1e-2, 1e-12);
  EXPECT_NEAR(o.identified_condition_number(), 100.0, 1e-6);
  EXPECT_NEAR(o.condition_number(), 1e4, 1e-2);
  options.min_relative_singular_value = 1e-5;
  EXPECT_EQ(AnalyseObservability(Gram(J, ones), ones, options).rank, 3);
}

TEST(ObservabilityTest, BadInputIsRejected) {
  EXPECT_THROW(AnalyseObservability(Eigen::MatrixXd::Identity(2, 3), Eigen::Vector2d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(AnalyseObservability(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector3d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(AnalyseObservability(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1.0, 0.0)),
               std::invalid_argument);
  ObservabilityOptions bad;
  bad.min_relative_singular_value = 0.0;
  EXPECT_THROW(AnalyseObservability(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d::Ones(), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::calib
