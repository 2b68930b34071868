#pragma once
// Least squares that stays bounded near a rank loss: x minimising
// |A·x − r|² + λ²|x|², with the variable damping of Maciejewski & Klein
// ("Numerical filtering for the operation of robotic manipulators through
// kinematically singular configurations", J. Robotic Systems 5(6), 1988):
//   λ² = (1 − (σ_min/ε)²)·λ_max²  when σ_min < ε, else 0,
// σ_min the smallest singular value of A, so a well-conditioned problem is
// solved exactly and a nearly singular one does not amplify its noise by
// 1/σ_min but by at most 1/(2·λ_max).

#include <Eigen/Core>

namespace testbed::control {

struct DampingOptions {
  double epsilon = 0.02;      ///< σ_min below which damping starts (A's units)
  double max_damping = 0.02;  ///< λ_max (A's units)
};

Eigen::VectorXd DampedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& r,
                                   const DampingOptions& options);

}  // namespace testbed::control
