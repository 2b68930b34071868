// Seed 004's control pieces: the discrete PD (eq. 2.13, 2.16) with pole
// placement (§3.3), the quaternion logarithm error (eq. 2.10–2.11, 2.18), and
// the LU pseudo-inverse with its null-space projector (eq. 2.34–2.36) on the
// YuMi's nominal Jacobian.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "control/discrete_pd.h"
#include "control/pseudo_inverse.h"
#include "control/quaternion_error.h"
#include "models/kinematics/camera_platform.h"
#include "models/description/robot_catalog.h"
#include "tests/test_helpers.h"

namespace testbed::control {
namespace {

using testbed::testing::MatricesNear;
constexpr double kPi = 3.14159265358979323846;

TEST(PolePlacement, DoublePoleGains) {
  const PdGains g = PolePlacementGains(2.0, 10.0);
  EXPECT_DOUBLE_EQ(g.K, 4.0);
  EXPECT_DOUBLE_EQ(g.Td_s, 1.0);
  const PdGains o = PolePlacementGains(0.5, 10.0, 2.0);  // orientation: k = 2c²
  EXPECT_DOUBLE_EQ(o.K, 0.5);
  EXPECT_DOUBLE_EQ(o.Td_s, 4.0);
  EXPECT_THROW(PolePlacementGains(0.0, 10.0), std::invalid_argument);
}

// Eq. 2.16 on a unit step of the error at tick 1: D jumps by K·Td·N/(Td+Nh)
// and then decays by Td/(Td+Nh) per tick; P stays K.
TEST(DiscretePd3, DerivativePartFollowsEquation216) {
  DiscretePd3::Options o;
  o.gains = {4.0, 1.0, 10.0};
  o.h_s = 0.004;
  DiscretePd3 pd(o);
  EXPECT_NEAR(pd.Update(Eigen::Vector3d::Zero()).norm(), 0.0, 1e-15);
  const double a = 1.0 / (1.0 + 10.0 * 0.004);
  const double b = 4.0 * 1.0 * 10.0 / (1.0 + 10.0 * 0.004);
  double d = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector3d u = pd.Update(Eigen::Vector3d(1.0, -2.0, 0.5));
    d = k == 1 ? b : a * d;
    EXPECT_NEAR(u.x(), 4.0 + d, 1e-12);
    EXPECT_NEAR(u.y(), -2.0 * (4.0 + d), 1e-12);
  }
}

// Closing the loop around the double integrator of eq. 3.1 (the error obeys
// ë = −u): the pole placement gives a double pole at −c, so from e(0) = e0,
// ė(0) = 0 the error is e0·(1 + c·t)·e^(−c·t). With h = 1 ms and N = 1000 the
// discretisation and derivative filter shift this by well under 1 % of e0.
TEST(DiscretePd3, PolePlacementGivesACriticallyDampedDoublePole) {
  const double c = 2.0, h = 0.001, e0 = 0.01;
  DiscretePd3::Options o;
  o.gains = PolePlacementGains(c, 1000.0);
  o.h_s = h;
  DiscretePd3 pd(o);
  double e = e0, de = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    const double u = pd.Update(Eigen::Vector3d(e, 0, 0)).x();
    de -= h * u;
    e += h * de;
    const double t = k * h;
    if (k % 500 == 0) {
      EXPECT_NEAR(e, e0 * (1.0 + c * t) * std::exp(-c * t), 0.01 * e0) << "t = " << t;
    }
  }
}

TEST(QuaternionLog, IsHalfTheRotationVectorOfFiniteRotations) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double angle = 0.99 * kPi * (0.5 * (u(rng) + 1.0));
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    EXPECT_TRUE(MatricesNear(0.5 * angle * axis, QuaternionLog(q), 1e-12));
    // The same rotation written as −q: the error picks the short way round.
    const Eigen::Quaterniond q_r(
        Eigen::AngleAxisd(u(rng) * kPi, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
    Eigen::Quaterniond q_total = q * q_r;
    q_total.coeffs() *= -1.0;
    EXPECT_TRUE(MatricesNear(0.5 * angle * axis, QuaternionLogError(q_total, q_r), 1e-12));
  }
  EXPECT_TRUE(
      MatricesNear(Eigen::Vector3d::Zero(), QuaternionLog(Eigen::Quaterniond::Identity()), 0.0));
}

TEST(QuaternionLog, AnglesComposeAsRzRyRx) {
  const Eigen::Vector3d a(0.1, -0.2, 0.3);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(MatricesNear(expected, QuaternionFromAngles(a).toRotationMatrix(), 1e-14));
  // Small angles: log error ≈ half the angle vector.
  const Eigen::Vector3d s(1e-3, -2e-3, 1.5e-3);
  EXPECT_TRUE(MatricesNear(
      0.5 * s, QuaternionLogError(QuaternionFromAngles(s), Eigen::Quaterniond::Identity()), 5e-6));
}

// J·J⁺ = I, J·N = 0 (eq. 2.36), N idempotent and symmetric, J⁺ equal to the
// SVD-based Moore–Penrose inverse, on the YuMi's nominal chain with the
// platform as tool, at 200 random configurations inside Table 3.2's limits.
// Tolerances: J has entries ≤ 1 and cond(J·Jᵀ) ≲ 1e4 away from
// singularities, so products are exact to ~1e-12; 1e-9 leaves margin.
TEST(RedundancyResolver, PseudoInverseAndNullSpaceOfTheYumiJacobian) {
  const models::RobotDescription& arm = models::YumiRight();
  models::KinematicChain chain = arm.chain;
  chain.set_tool(models::YumiCameraPlatform().X_FP);
  models::ChainData data = chain.MakeData();
  RedundancyResolver resolver(arm.num_joints());
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(arm.num_joints());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = arm.q_min_rad[i] + u(rng) * (arm.q_max_rad[i] - arm.q_min_rad[i]);
    }
    chain.Jacobian(q, &data);
    const Eigen::MatrixXd J = data.J_WT;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    if (svd.singularValues().minCoeff() < 1e-2) continue;  // near a singularity
    ASSERT_TRUE(resolver.Compute(data.J_WT));
    ++tested;
    const Eigen::MatrixXd Jp = resolver.pseudo_inverse();
    const Eigen::MatrixXd N = resolver.null_space_projector();
    EXPECT_TRUE(MatricesNear(Eigen::MatrixXd::Identity(6, 6), J * Jp, 1e-9));
    EXPECT_TRUE(MatricesNear(Eigen::MatrixXd::Zero(6, 7), J * N, 1e-9));
    EXPECT_TRUE(MatricesNear(N, N * N, 1e-9));
    EXPECT_TRUE(MatricesNear(N, N.transpose(), 1e-9));
    EXPECT_TRUE(MatricesNear(J.completeOrthogonalDecomposition().pseudoInverse(), Jp, 1e-9));
    // Eq. 2.34: the task velocity is met whatever b is.
    Eigen::Matrix<double, 6, 1> xi;
    for (int k = 0; k < 6; ++k) xi[k] = u(rng) - 0.5;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
    b[2] = 0.7;
    Eigen::VectorXd dq(7);
    resolver.Solve(xi, b, &dq);
    EXPECT_TRUE(MatricesNear(xi, J * dq, 1e-9));
  }
  EXPECT_GT(tested, 150);
}

TEST(RedundancyResolver, ReportsASingularJacobian) {
  RedundancyResolver resolver(7);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 7);
  for (int i = 0; i < 5; ++i) J(i, i) = 1.0;  // rank 5
  EXPECT_FALSE(resolver.Compute(J));
  EXPECT_THROW(RedundancyResolver(5), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::control
