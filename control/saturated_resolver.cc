#include "control/saturated_resolver.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace testbed::control {

SaturatedResolver::SaturatedResolver(int num_joints, DampingOptions damping)
    : n_(num_joints), damping_(damping) {
  if (num_joints < 1) {
    throw std::invalid_argument("SaturatedResolver: needs >= 1 joint, got " +
                                std::to_string(num_joints));
  }
}

int SaturatedResolver::Solve(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J,
                             const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             Eigen::VectorXd* dq) const {
  dq->setZero(n_);
  std::vector<char> fixed(static_cast<size_t>(n_), 0);
  int num_fixed = 0;
  while (num_fixed < n_) {
    std::vector<int> free;
    for (int i = 0; i < n_; ++i) {
      if (!fixed[static_cast<size_t>(i)]) free.push_back(i);
    }
    const auto k = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd Jv(3, k), Jw(3, k);
    for (Eigen::Index c = 0; c < k; ++c) {
      Jv.col(c) = J.block<3, 1>(0, free[static_cast<size_t>(c)]);
      Jw.col(c) = J.block<3, 1>(3, free[static_cast<size_t>(c)]);
    }
    // What the fixed joints already contribute is not asked of the free ones.
    const Eigen::Vector3d v_rest = v - J.topRows<3>() * *dq;
    const Eigen::Vector3d w_rest = w - J.bottomRows<3>() * *dq;
    // Priority 1, translation; priority 2, rotation in its null space.
    const Eigen::VectorXd x1 = DampedLeastSquares(Jv, v_rest, damping_);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd1(Jv, Eigen::ComputeFullV);
    Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(k, k);
    const Eigen::VectorXd& s1 = svd1.singularValues();
    for (Eigen::Index i = 0; i < s1.size(); ++i) {
      if (s1[i] > 1e-9 * std::max(1.0, s1[0])) {
        N1.noalias() -= svd1.matrixV().col(i) * svd1.matrixV().col(i).transpose();
      }
    }
    const Eigen::MatrixXd A2 = Jw * N1;
    const Eigen::VectorXd x = x1 + N1 * DampedLeastSquares(A2, w_rest - Jw * x1, damping_);
    // The free joint that leaves its bounds by the most is fixed at the bound.
    int worst = -1;
    double worst_excess = 1e-12;
    for (Eigen::Index c = 0; c < k; ++c) {
      const int i = free[static_cast<size_t>(c)];
      const double excess = std::max(x[c] - upper[i], lower[i] - x[c]);
      if (excess > worst_excess) {
        worst_excess = excess;
        worst = static_cast<int>(c);
      }
    }
    if (worst < 0) {
      for (Eigen::Index c = 0; c < k; ++c) (*dq)[free[static_cast<size_t>(c)]] = x[c];
      return num_fixed;
    }
    const int i = free[static_cast<size_t>(worst)];
    (*dq)[i] = std::clamp(x[worst], lower[i], upper[i]);
    fixed[static_cast<size_t>(i)] = 1;
    ++num_fixed;
  }
  return num_fixed;
}

}  // namespace testbed::control
