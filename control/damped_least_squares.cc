#include "control/damped_least_squares.h"

#include <Eigen/SVD>

namespace testbed::control {

Eigen::VectorXd DampedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& r,
                                   const DampingOptions& options) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.cols());
  if (A.size() == 0) return x;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s[0] > 0.0)) return x;
  // σ_min of min(rows, cols) values: 0 when A is rank deficient.
  const double s_min = s[s.size() - 1];
  double lambda2 = 0.0;
  if (s_min < options.epsilon) {
    const double ratio = s_min / options.epsilon;
    lambda2 = (1.0 - ratio * ratio) * options.max_damping * options.max_damping;
  }
  const Eigen::VectorXd Utr = svd.matrixU().transpose() * r;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double d = s[i] * s[i] + lambda2;
    if (d > 0.0) x.noalias() += svd.matrixV().col(i) * (s[i] * Utr[i] / d);
  }
  return x;
}

}  // namespace testbed::control
