// The test-pose exchange's low-rank updates (calib/test_pose_design.h):
// every trial swap's gain against the criterion of a refactorised design,
// the kept blocks A_c = J_c·M⁻¹·J_cᵀ and T_c = J_c·M⁻¹·W·M⁻¹·J_cᵀ after
// swaps against fresh ones, the bound never dropping a candidate that could
// win, and the exchange choosing the same poses as the refactorising one.

#include "calib/test_pose_design.h"

#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "calib/pose_selection.h"
#include "tests/calib/random_candidates.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

// tr(W·M⁻¹), the criterion, by a factorisation.
double Criterion(const Eigen::MatrixXd& M, const Eigen::MatrixXd& W) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
  return llt.solve(W).trace();
}

// A positive semi-definite weight of rank `rank` (test poses' Jacobians).
Eigen::MatrixXd RandomWeight(int p, int rank, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd V(p, rank);
  for (Eigen::Index i = 0; i < V.size(); ++i) V.data()[i] = g(rng);
  return V * V.transpose() / rank;
}

TEST(TestPoseDesignTest, TrialSwapsAndUpdatesMatchRefactorisation) {
  std::mt19937_64 rng(5);
  const int p = 14;
  const std::vector<Eigen::MatrixXd> J = RandomCandidates(40, p, rng);
  // A singular weight too (fewer test rows than parameters).
  for (const int rank : {p, 9}) {
    const Eigen::MatrixXd W = RandomWeight(p, rank, rng);
    std::vector<int> set = {0, 1, 2, 3, 4, 5, 6, 7};  // 48 rows for 14 parameters
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(p, p);
    for (const int i : set) M += J[static_cast<size_t>(i)].transpose() * J[static_cast<size_t>(i)];
    TestPoseDesign design(J, W, M);
    ASSERT_TRUE(design.IsValid());
    int next_in = 10;
    for (int swap = 0; swap < 6; ++swap) {
      const int slot = swap % static_cast<int>(set.size());
      const int out = set[static_cast<size_t>(slot)];
      const Eigen::MatrixXd& J_o = J[static_cast<size_t>(out)];
      const Eigen::MatrixXd M_minus = M - J_o.transpose() * J_o;
      const double base = Criterion(M_minus, W);
      std::vector<char> in(J.size(), 0);
      for (const int i : set) in[static_cast<size_t>(i)] = 1;
      double best_direct = -1.0;
      int best_direct_c = out;
      for (int c = 0; c < static_cast<int>(J.size()); ++c) {
        const Eigen::MatrixXd& J_c = J[static_cast<size_t>(c)];
        const double direct = base - Criterion(M_minus + J_c.transpose() * J_c, W);
        EXPECT_NEAR(design.RemovalGain(out, c), direct, 1e-9 * std::abs(base))
            << "rank " << rank << " swap " << swap << " c " << c;
        if ((c == out || !in[static_cast<size_t>(c)]) && direct > best_direct) {
          best_direct = direct;
          best_direct_c = c;
        }
      }
      // The pruned scan finds the best replacement the exact gains give.
      int best = -1;
      double best_gain = 0.0;
      ASSERT_TRUE(design.BestReplacement(out, in, 0.0, &best, &best_gain));
      EXPECT_EQ(best, best_direct_c) << "rank " << rank << " swap " << swap;
      EXPECT_NEAR(best_gain, best_direct, 1e-9 * std::abs(base));

      design.Swap(out, next_in);
      M = M_minus + J[static_cast<size_t>(next_in)].transpose() * J[static_cast<size_t>(next_in)];
      set[static_cast<size_t>(slot)] = next_in++;
      EXPECT_NEAR(design.Criterion(), Criterion(M, W), 1e-12 * Criterion(M, W));
      const Eigen::MatrixXd M_inv = M.inverse();
      for (int c = 0; c < static_cast<int>(J.size()); ++c) {
        const Eigen::MatrixXd& J_c = J[static_cast<size_t>(c)];
        const Eigen::MatrixXd A = J_c * M_inv * J_c.transpose();
        const Eigen::MatrixXd T = J_c * M_inv * W * M_inv * J_c.transpose();
        EXPECT_TRUE(testing::MatricesNear(A, design.ProjectedInverse(c), 1e-9 * A.norm()))
            << "after swap " << swap << ", candidate " << c;
        EXPECT_TRUE(testing::MatricesNear(T, design.ProjectedWeight(c), 1e-9 * T.norm()))
            << "after swap " << swap << ", candidate " << c;
      }
    }
  }
}

TEST(TestPoseDesignTest, AnEssentialPoseIsReported) {
  // Two candidates that together are exactly rank p: neither can leave.
  const int p = 6;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, p), b = Eigen::MatrixXd::Zero(3, p);
  a.leftCols(3) = Eigen::Matrix3d::Identity();
  b.rightCols(3) = Eigen::Matrix3d::Identity();
  const std::vector<Eigen::MatrixXd> J = {a, b, a};
  TestPoseDesign design(J, Eigen::MatrixXd::Identity(p, p),
                        a.transpose() * a + b.transpose() * b);
  int best = -1;
  double gain = 0.0;
  EXPECT_FALSE(design.BestReplacement(1, {1, 1, 0}, 1e-9, &best, &gain));
}

TEST(TestPoseDesignTest, ExchangeChoosesTheRefactorisingExchangesPoses) {
  std::mt19937_64 rng(12);
  const std::vector<Eigen::MatrixXd> J = RandomCandidates(400, 20, rng);
  const std::vector<Eigen::MatrixXd> test = RandomCandidates(30, 20, rng);
  for (const int poses : {8, 30}) {
    PoseSelectionOptions options;
    options.num_poses = poses;
    options.seed = 3;
    const PoseSelection fast = SelectTestPoseOptimal(J, test, options);
    const PoseSelection reference = SelectTestPoseOptimalByRefactorisation(J, test, options);
    EXPECT_EQ(fast.selected, reference.selected) << poses;
    EXPECT_EQ(fast.exchanges, reference.exchanges) << poses;
    EXPECT_EQ(fast.sweeps, reference.sweeps) << poses;
    EXPECT_NEAR(fast.criterion, reference.criterion, 1e-12 * std::abs(reference.criterion));
  }
}

}  // namespace
}  // namespace testbed::calib
