// Damped-least-squares IK on the Panda's nominal chain: random round trips
// q → X_WT(q) → IK → X_WT recover the pose within the limits, and targets out
// of reach fail with a clear message instead of a wrong answer.

#include <random>

#include <gtest/gtest.h>

#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "planning/inverse_kinematics.h"

namespace testbed::planning {
namespace {

const models::RobotDescription& P() { return models::Panda(); }

Eigen::VectorXd RandomInLimits(std::mt19937_64& rng, double margin) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) {
    const double lo = P().q_min_rad[i] + margin, hi = P().q_max_rad[i] - margin;
    q[i] = lo + u(rng) * (hi - lo);
  }
  return q;
}

TEST(InverseKinematicsTest, RoundTripsRecoverRandomPoses) {
  std::mt19937_64 rng(7);
  int solved = 0;
  constexpr int kTrials = 40;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd q_true = RandomInLimits(rng, 0.1);
    const Eigen::Isometry3d X = P().chain.ToolPose(q_true);
    // Seed far from the answer: the home pose.
    const IkResult r = SolveIk(P().chain, P().q_min_rad, P().q_max_rad, X, P().q_home_rad, rng);
    if (!r.success) continue;
    ++solved;
    const Eigen::Isometry3d X_sol = P().chain.ToolPose(r.q);
    // Converged to the solver's tolerances (1e-6 m, 1e-5 rad), checked
    // independently of the solver's own residual.
    EXPECT_LT((X_sol.translation() - X.translation()).norm(), 1e-6);
    EXPECT_LT(models::RotationAngleBetween(X_sol.linear(), X.linear()), 1e-5);
    EXPECT_TRUE((r.q.array() >= P().q_min_rad.array()).all());
    EXPECT_TRUE((r.q.array() <= P().q_max_rad.array()).all());
  }
  // Every pose comes from a configuration inside the limits, so restarts
  // must find one: allow no failures.
  EXPECT_EQ(solved, kTrials);
}

TEST(InverseKinematicsTest, PositionOnlyIgnoresOrientation) {
  std::mt19937_64 rng(3);
  Eigen::Isometry3d X = P().chain.ToolPose(P().q_home_rad);
  X.translation() += Eigen::Vector3d(0.05, 0.1, -0.05);
  X.linear() = models::RotX(0.7).linear();  // not required to match
  IkOptions options;
  options.position_only = true;
  const IkResult r =
      SolveIk(P().chain, P().q_min_rad, P().q_max_rad, X, P().q_home_rad, rng, options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((P().chain.ToolPose(r.q).translation() - X.translation()).norm(), 1e-6);
}

TEST(InverseKinematicsTest, UnreachableTargetIsAClearFailure) {
  std::mt19937_64 rng(5);
  Eigen::Isometry3d X = P().chain.ToolPose(P().q_home_rad);
  X.translation() = Eigen::Vector3d(1.5, 0.0, 0.5);  // the Panda reaches ~0.85 m
  IkOptions options;
  options.max_restarts = 5;
  const IkResult r =
      SolveIk(P().chain, P().q_min_rad, P().q_max_rad, X, P().q_home_rad, rng, options);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.attempts, 6);
  EXPECT_NE(r.message.find("unreachable"), std::string::npos) << r.message;
  EXPECT_GT(r.position_error_m, 0.5);
  EXPECT_TRUE((r.q.array() >= P().q_min_rad.array()).all());
  EXPECT_TRUE((r.q.array() <= P().q_max_rad.array()).all());
}

TEST(InverseKinematicsTest, RejectedSolutionsAreReported) {
  std::mt19937_64 rng(5);
  const Eigen::Isometry3d X = P().chain.ToolPose(P().q_home_rad);
  IkOptions options;
  options.max_restarts = 3;
  const IkResult r = SolveIk(P().chain, P().q_min_rad, P().q_max_rad, X, P().q_home_rad, rng,
                             options, [](const Eigen::VectorXd&) { return false; });
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("rejected"), std::string::npos) << r.message;
}

TEST(InverseKinematicsTest, BadOptionsThrow) {
  std::mt19937_64 rng(1);
  IkOptions options;
  options.damping = 0.0;
  EXPECT_THROW(SolveIk(P().chain, P().q_min_rad, P().q_max_rad, Eigen::Isometry3d::Identity(),
                       P().q_home_rad, rng, options),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::planning
