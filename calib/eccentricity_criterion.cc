#include "calib/eccentricity_criterion.h"

#include <stdexcept>

namespace testbed::calib {

Eigen::MatrixXd FullJacobian(const ceres::CostFunction& cost,
                             const std::vector<const double*>& blocks, Eigen::VectorXd* residuals) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  if (sizes.size() != blocks.size())
    throw std::invalid_argument("FullJacobian: wrong number of parameter blocks");
  const int m = cost.num_residuals();
  Eigen::VectorXd r(m);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<RowMajor> J_blocks;
  std::vector<double*> jacobians;
  Eigen::Index cols = 0;
  for (const int32_t s : sizes) {
    J_blocks.emplace_back(m, s);
    cols += s;
  }
  for (RowMajor& b : J_blocks) jacobians.push_back(b.data());
  if (!cost.Evaluate(blocks.data(), r.data(), jacobians.data()))
    throw std::runtime_error("FullJacobian: the cost could not be evaluated");
  Eigen::MatrixXd J(m, cols);
  Eigen::Index c = 0;
  for (const RowMajor& b : J_blocks) {
    J.middleCols(c, b.cols()) = b;
    c += b.cols();
  }
  if (residuals != nullptr) *residuals = r;
  return J;
}

Eigen::VectorXd GatherJointBlocks(double const* const* parameters, int n) {
  Eigen::VectorXd x(15 * n);
  for (int j = 0; j < n; ++j)
    x.segment<15>(15 * j) = Eigen::Map<const Eigen::Matrix<double, 15, 1>>(parameters[j]);
  return x;
}

std::vector<const double*> CriterionBlocks(const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& nuisance) {
  std::vector<const double*> blocks;
  for (Eigen::Index j = 0; j + 15 <= x.size(); j += 15) blocks.push_back(x.data() + j);
  if (nuisance.size() > 0) blocks.push_back(nuisance.data());
  return blocks;
}

}  // namespace testbed::calib
