// Time parameterization: the samples the controller differentiates (seed
// 001's dt = 0.01 s numerical derivatives) stay within the Panda's velocity
// and acceleration limits, the motion runs rest to rest along the path, and
// a straight move takes the analytic trapezoidal time.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "planning/time_parameterization.h"

namespace testbed::planning {
namespace {

TEST(DifferentiateSamplesTest, CentralDifferencesOfAQuadraticAreExact) {
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.01 * k;
    q.push_back(Eigen::VectorXd::Constant(1, 3.0 * t * t + t));
  }
  std::vector<Eigen::VectorXd> dq, ddq;
  DifferentiateSamples(q, 0.01, &dq, &ddq);
  for (int k = 2; k < 18; ++k) {
    EXPECT_NEAR(dq[k][0], 6.0 * 0.01 * k + 1.0, 1e-9);
    EXPECT_NEAR(ddq[k][0], 6.0, 1e-7);
  }
}

TEST(TimeParameterizationTest, StraightMoveTakesTheTrapezoidalTime) {
  const Eigen::VectorXd v = models::Panda().dq_max_rad_s;
  const Eigen::VectorXd a = models::Panda().ddq_max_rad_s2;
  // Joint 2 alone moves 1.5 rad: v = 2.175 rad/s, a = 7.5 rad/s² → cruise,
  // T = L/v + v/a = 0.9797 s at the planning margin's 95 % of the limits:
  // T = L/(0.95 v) + v/a (the 0.95 cancels in v/a).
  Eigen::VectorXd q0 = models::Panda().q_home_rad, q1 = q0;
  q1[1] += 1.5;
  const TimeParameterizationResult r = TimeParameterize({q0, q1}, v, a);
  const double expected = 1.5 / (0.95 * v[1]) + v[1] / a[1];
  // Sampling rounds the end up to the next 10 ms.
  EXPECT_NEAR(r.trajectory.duration_s(), expected, 0.02);
  EXPECT_EQ(r.slowdowns, 0);
}

TEST(TimeParameterizationTest, RandomPathsRespectTheLimitsRestToRest) {
  const models::RobotDescription& panda = models::Panda();
  const Eigen::VectorXd a = models::Panda().ddq_max_rad_s2;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    // Sharp random corners (no smoothing): the hardest case for the limits.
    JointPath path;
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd q(7);
      for (int i = 0; i < 7; ++i)
        q[i] = panda.q_min_rad[i] + u(rng) * (panda.q_max_rad[i] - panda.q_min_rad[i]);
      path.push_back(q);
    }
    const TimeParameterizationResult r = TimeParameterize(path, panda.dq_max_rad_s, a);
    const SampledTrajectory& traj = r.trajectory;
    ASSERT_GE(traj.q.size(), 3u);
    EXPECT_DOUBLE_EQ(traj.dt_s, 0.01);
    EXPECT_EQ(traj.q.front(), path.front());
    EXPECT_EQ(traj.q.back(), path.back());
    std::vector<Eigen::VectorXd> dq, ddq;
    DifferentiateSamples(traj.q, traj.dt_s, &dq, &ddq);
    for (size_t k = 0; k < traj.q.size(); ++k) {
      for (int i = 0; i < 7; ++i) {
        ASSERT_LE(std::abs(dq[k][i]), panda.dq_max_rad_s[i]) << "sample " << k << " joint " << i;
        ASSERT_LE(std::abs(ddq[k][i]), a[i]) << "sample " << k << " joint " << i;
      }
    }
    EXPECT_LE(r.max_velocity_ratio, 1.0);
    EXPECT_LE(r.max_acceleration_ratio, 1.0);
    // Rest to rest: the first and last steps are tiny.
    EXPECT_LT((traj.q[1] - traj.q[0]).norm(), 0.01);
    EXPECT_LT((traj.q.back() - traj.q[traj.q.size() - 2]).norm(), 0.01);
    // Every sample lies on the path (distance to the nearest segment).
    for (const Eigen::VectorXd& q : traj.q) {
      double best = 1e9;
      for (size_t s = 1; s < path.size(); ++s) {
        const Eigen::VectorXd ab = path[s] - path[s - 1];
        const double t = std::clamp((q - path[s - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (path[s - 1] + t * ab - q).norm());
      }
      ASSERT_LT(best, 1e-9);
    }
  }
}

}  // namespace
}  // namespace testbed::planning
