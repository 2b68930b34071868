// The D-optimal exchange's low-rank updates (calib/d_optimal_design.h):
// every trial swap's log det against a refactorisation, the pruning bound
// never dropping a candidate that could win, the kept products
// A_c = J_c·M⁻¹·J_cᵀ after swaps against fresh ones, and the exchange
// choosing the same poses as the refactorising reference.

#include "calib/d_optimal_design.h"

#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "calib/pose_selection.h"
#include "tests/calib/random_candidates.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

double LogDet(const Eigen::MatrixXd& M) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

TEST(DOptimalDesignTest, TrialSwapsAndUpdatesMatchRefactorisation) {
  std::mt19937_64 rng(11);
  const int p = 14;
  const std::vector<Eigen::MatrixXd> J = RandomCandidates(40, p, rng);
  std::vector<int> set = {0, 1, 2, 3, 4, 5, 6, 7};  // 48 rows for 14 parameters
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(p, p);
  for (const int i : set) M += J[static_cast<size_t>(i)].transpose() * J[static_cast<size_t>(i)];
  DOptimalDesign design(J, M);
  ASSERT_TRUE(design.IsValid());
  int next_in = 10;
  int pruned_count = 0;
  for (int swap = 0; swap < 6; ++swap) {
    const int slot = swap % static_cast<int>(set.size());
    const int out = set[static_cast<size_t>(slot)];
    Eigen::VectorXd gains;
    ASSERT_TRUE(design.RemovalGains(out, &gains));
    const Eigen::MatrixXd& J_o = J[static_cast<size_t>(out)];
    const Eigen::MatrixXd M_minus = M - J_o.transpose() * J_o;
    const double base = LogDet(M_minus);
    for (int c = 0; c < static_cast<int>(J.size()); ++c) {
      const Eigen::MatrixXd& J_c = J[static_cast<size_t>(c)];
      const double direct = LogDet(M_minus + J_c.transpose() * J_c);
      // Both sides are O(10–100); the updates lose a few digits at most.
      EXPECT_NEAR(base + gains[c], direct, 1e-9 * std::abs(direct))
          << "swap " << swap << " c " << c;
    }
    // Pruned: −∞ only for candidates that cannot beat `out`, the others exact.
    Eigen::VectorXd pruned;
    ASSERT_TRUE(design.RemovalGains(out, &pruned, 0.0));
    for (int c = 0; c < static_cast<int>(J.size()); ++c) {
      if (std::isinf(pruned[c])) {
        ++pruned_count;
        EXPECT_LE(gains[c], gains[out]) << "swap " << swap << " c " << c;
      } else {
        EXPECT_EQ(pruned[c], gains[c]) << "swap " << swap << " c " << c;
      }
    }
    design.Swap(out, next_in);
    M = M_minus + J[static_cast<size_t>(next_in)].transpose() * J[static_cast<size_t>(next_in)];
    set[static_cast<size_t>(slot)] = next_in++;
    EXPECT_NEAR(design.LogDet(), LogDet(M), 1e-12 * std::abs(LogDet(M)));
    const Eigen::MatrixXd M_inv = M.inverse();
    for (int c = 0; c < static_cast<int>(J.size()); ++c) {
      const Eigen::MatrixXd& J_c = J[static_cast<size_t>(c)];
      const Eigen::MatrixXd fresh = J_c * M_inv * J_c.transpose();
      EXPECT_TRUE(testing::MatricesNear(fresh, design.ProjectedInverse(c), 1e-9 * fresh.norm()))
          << "after swap " << swap << ", candidate " << c;
    }
  }
  EXPECT_GT(pruned_count, 0);  // the bound does prune
}

TEST(DOptimalDesignTest, AnEssentialPoseIsReported) {
  // Two candidates that together are exactly rank p: neither can leave.
  const int p = 6;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, p), b = Eigen::MatrixXd::Zero(3, p);
  a.leftCols(3) = Eigen::Matrix3d::Identity();
  b.rightCols(3) = Eigen::Matrix3d::Identity();
  const std::vector<Eigen::MatrixXd> J = {a, b, a};
  DOptimalDesign design(J, a.transpose() * a + b.transpose() * b);
  Eigen::VectorXd gains;
  EXPECT_FALSE(design.RemovalGains(1, &gains));
}

TEST(DOptimalDesignTest, ExchangeChoosesTheRefactorisingExchangesPoses) {
  std::mt19937_64 rng(12);
  const std::vector<Eigen::MatrixXd> J = RandomCandidates(400, 20, rng);
  for (const int poses : {8, 30}) {
    PoseSelectionOptions options;
    options.num_poses = poses;
    options.seed = 3;
    const PoseSelection fast = SelectDOptimal(J, options);
    const PoseSelection reference = SelectDOptimalByRefactorisation(J, options);
    EXPECT_EQ(fast.selected, reference.selected) << poses;
    EXPECT_EQ(fast.exchanges, reference.exchanges) << poses;
    EXPECT_EQ(fast.sweeps, reference.sweeps) << poses;
    EXPECT_NEAR(fast.criterion, reference.criterion, 1e-12 * std::abs(reference.criterion));
  }
}

}  // namespace
}  // namespace testbed::calib
