// Inverse velocity kinematics under joint bounds (control/saturated_resolver.h)
// and the damped least squares under it (control/damped_least_squares.h), on
// random 7-joint Jacobians scaled like an arm's (columns of a few decimetres
// for the linear rows, unit for the angular ones).

#include "control/saturated_resolver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/damped_least_squares.h"

namespace testbed::control {
namespace {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

Jacobian RandomArmJacobian(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Jacobian J(6, 7);
  for (int c = 0; c < 7; ++c) {
    for (int r = 0; r < 3; ++r) J(r, c) = 0.3 * n(*rng);
    J.block<3, 1>(3, c) = Eigen::Vector3d(n(*rng), n(*rng), n(*rng)).normalized();
  }
  return J;
}

Eigen::VectorXd Filled(double value) { return Eigen::VectorXd::Constant(7, value); }

// With no bound in the way, both priorities are met exactly: 7 joints, 6 rows.
TEST(SaturatedResolverTest, FreeJointsMeetBothPrioritiesExactly) {
  std::mt19937_64 rng(3);
  const SaturatedResolver resolver(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Jacobian J = RandomArmJacobian(&rng);
    const Eigen::Vector3d v(0.03, -0.02, 0.01), w(0.1, 0.0, -0.2);
    Eigen::VectorXd dq;
    EXPECT_EQ(resolver.Solve(J, v, w, Filled(-100.0), Filled(100.0), &dq), 0);
    EXPECT_LT((J.topRows<3>() * dq - v).norm(), 1e-9);
    EXPECT_LT((J.bottomRows<3>() * dq - w).norm(), 1e-9);
  }
}

// A joint at its limit (no room either way) is left out and the six others
// still give the whole motion, where J⁺ clamped at that joint loses part of
// the translation: the retreat the guard asks for.
TEST(SaturatedResolverTest, AJointAtItsLimitIsLeftOutAndTheOthersCarryTheMotion) {
  std::mt19937_64 rng(8);
  const SaturatedResolver resolver(7);
  double clamped_miss = 0.0;
  int rotation_exact = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Jacobian J = RandomArmJacobian(&rng);
    const Eigen::Vector3d v(0.0, 0.04, -0.01), w = Eigen::Vector3d::Zero();
    Eigen::VectorXd lower = Filled(-100.0), upper = Filled(100.0);
    lower[2] = upper[2] = 0.0;
    Eigen::VectorXd dq;
    EXPECT_EQ(resolver.Solve(J, v, w, lower, upper, &dq), 1);
    EXPECT_EQ(dq[2], 0.0);
    EXPECT_LT((J.topRows<3>() * dq - v).norm(), 1e-9);
    // The rotation is exact unless the six joints left are nearly singular
    // for it (then damped).
    if ((J.bottomRows<3>() * dq - w).norm() < 1e-9) ++rotation_exact;
    // The plain solution, clamped at the limit.
    Eigen::Matrix<double, 6, 1> xi;
    xi << v, w;
    Eigen::VectorXd plain = J.transpose() * (J * J.transpose()).ldlt().solve(xi);
    plain[2] = 0.0;
    clamped_miss = std::max(clamped_miss, (J.topRows<3>() * plain - v).norm() / v.norm());
  }
  EXPECT_GE(rotation_exact, 15);
  EXPECT_GT(clamped_miss, 0.2) << "the clamped J⁺ solution should lose a real part of v";
}

// Translation comes first: with four joints free it is still met, the
// rotation only as far as the rest allows; every joint stays in its bounds.
TEST(SaturatedResolverTest, TranslationHasPriorityAndBoundsHold) {
  std::mt19937_64 rng(13);
  const SaturatedResolver resolver(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Jacobian J = RandomArmJacobian(&rng);
    const Eigen::Vector3d v(0.02, 0.01, 0.03), w(0.5, -0.3, 0.2);
    Eigen::VectorXd lower = Filled(-100.0), upper = Filled(100.0);
    for (int i : {0, 3, 5}) lower[i] = upper[i] = 0.0;
    Eigen::VectorXd dq;
    resolver.Solve(J, v, w, lower, upper, &dq);
    EXPECT_LT((J.topRows<3>() * dq - v).norm(), 1e-9);
    for (int i : {0, 3, 5}) EXPECT_EQ(dq[i], 0.0);
  }
  // Tight bounds everywhere: whatever is asked, the answer is in them.
  std::uniform_real_distribution<double> u(0.0, 0.05);
  for (int trial = 0; trial < 50; ++trial) {
    const Jacobian J = RandomArmJacobian(&rng);
    Eigen::VectorXd lower(7), upper(7);
    for (int i = 0; i < 7; ++i) {
      lower[i] = -u(rng);
      upper[i] = u(rng);
    }
    Eigen::VectorXd dq;
    resolver.Solve(J, Eigen::Vector3d(0.5, -0.4, 0.3), Eigen::Vector3d(1.0, 1.0, -1.0), lower,
                   upper, &dq);
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(dq[i], lower[i] - 1e-12);
      EXPECT_LE(dq[i], upper[i] + 1e-12);
    }
  }
}

// Exact when well conditioned (σ_min ≥ ε); bounded by |r|/(2·λ_max) along a
// direction the matrix nearly loses, where the plain solution is 1/σ_min.
TEST(DampedLeastSquaresTest, ExactWhenWellConditionedBoundedNearARankLoss) {
  const DampingOptions options{0.02, 0.02};
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3) * 0.1;
  const Eigen::Vector3d r(1.0, -2.0, 0.5);
  EXPECT_LT((DampedLeastSquares(A, r, options) - r / 0.1).norm(), 1e-12);
  A(2, 2) = 1e-6;  // nearly singular third direction
  const Eigen::VectorXd x = DampedLeastSquares(A, r, options);
  // The plain solve would give 0.5 / 1e-6 = 5e5.
  EXPECT_LE(std::abs(x[2]), 0.5 / (2.0 * 0.02) + 1e-9);
  // The damping biases the well-conditioned directions by at most
  // λ²/(σ² + λ²) = 4 % at σ = 0.1.
  EXPECT_NEAR(x[0], 10.0, 10.0 * 0.04);
}

}  // namespace
}  // namespace testbed::control
