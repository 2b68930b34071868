// The eccentricity fit's criteria (calib/eccentricity_criterion.h): the
// point residuals' analytic Jacobian (eccentricities and the frame
// correction) against central differences, and the frame elimination in
// their information matrix.

#include "calib/eccentricity_criterion.h"

#include <random>

#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "tests/calib/random_kr5_poses.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

Eigen::VectorXd Residuals(const ceres::CostFunction& cost, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& frame) {
  Eigen::VectorXd r(cost.num_residuals());
  const std::vector<const double*> blocks = CriterionBlocks(x, frame);
  cost.Evaluate(blocks.data(), r.data(), nullptr);
  return r;
}

TEST(PointCriterionTest, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(4);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const std::vector<Eigen::VectorXd> q = RandomKr5Poses(6, rng);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::VectorXd& qk : q) {
    p.push_back(
        model.Point(qk, Eigen::VectorXd::Zero(90), EccentricModel::Form::kSineCosine, nullptr) +
        1e-3 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  const std::vector<Eigen::Vector3d> fixed = {Eigen::Vector3d(0, 0, 0.2),
                                              Eigen::Vector3d(0.075, 0, 0.335)};
  const auto criterion = MakePointCriterion(model, q, p, fixed);
  ASSERT_EQ(criterion->num_nuisance(), 6);
  for (const auto form :
       {EccentricModel::Form::kAmplitudePhase, EccentricModel::Form::kSineCosine}) {
    const auto cost = criterion->Cost(form);
    ASSERT_EQ(cost->num_residuals(), 3 * 8);
    // δ ~ 1 mm, ε ~ 1°, a frame of 0.05 rad and 5 mm: the nonlinear terms
    // (and the rotation's right Jacobian away from 0) count.
    Eigen::VectorXd x(90), frame(6);
    for (int k = 0; k < 90; ++k) x[k] = (k % 5 < 3 ? 1e-3 : 0.02) * g(rng);
    for (int k = 0; k < 6; ++k) frame[k] = (k < 3 ? 0.05 : 0.005) * g(rng);
    const Eigen::MatrixXd J = FullJacobian(*cost, CriterionBlocks(x, frame));
    // Central differences with the shared step (≈ ∛ε): residuals are O(1 m)
    // and smooth in every parameter, so the shared tolerance holds.
    const double h = testing::kCentralDifferenceStep;
    Eigen::MatrixXd numeric(J.rows(), J.cols());
    for (int k = 0; k < 96; ++k) {
      Eigen::VectorXd xp = x, xm = x, fp = frame, fm = frame;
      if (k < 90) {
        xp[k] += h;
        xm[k] -= h;
      } else {
        fp[k - 90] += h;
        fm[k - 90] -= h;
      }
      numeric.col(k) = (Residuals(*cost, xp, fp) - Residuals(*cost, xm, fm)) / (2 * h);
    }
    EXPECT_TRUE(testing::MatricesNear(numeric, J, testing::kCentralDifferenceTol));
  }
}

TEST(PointCriterionTest, TheFrameIsEliminatedFromTheInformation) {
  // A rigid motion of every model point is the frame correction's: the
  // eliminated information of X must not see the D terms of joint 1 that
  // only move the whole robot (δx, δy, δz and εx, εy at the base act as a
  // frame change), when no fixed point pins the frame.
  std::mt19937_64 rng(5);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const std::vector<Eigen::VectorXd> q = RandomKr5Poses(40, rng);
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::VectorXd& qk : q)
    p.push_back(
        model.Point(qk, Eigen::VectorXd::Zero(90), EccentricModel::Form::kSineCosine, nullptr));
  const Eigen::VectorXd scales = Eigen::VectorXd::Ones(90);
  const Eigen::MatrixXd free = MakePointCriterion(model, q, p, {})->ScaledGram(scales);
  const Eigen::MatrixXd pinned =
      MakePointCriterion(model, q, p,
                         {Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0.075, 0, 0.335),
                          Eigen::Vector3d(0.2, 0.1, 0.6)})
          ->ScaledGram(scales);
  for (int k = 0; k < 5; ++k) {
    // Joint 1's constant δ, ε: a motion of the base frame.
    EXPECT_LT(free(k, k), 1e-9 * free.trace()) << k;
    EXPECT_GT(pinned(k, k), 1e-6 * pinned.trace()) << k;
  }
}

}  // namespace
}  // namespace testbed::calib
