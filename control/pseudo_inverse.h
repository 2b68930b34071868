#pragma once
// Inverse velocity kinematics of a redundant arm (seed 004 §2.4):
//   q̇* = J⁺·ξ* + (I − J⁺·J)·b                              (eq. 2.34)
//   J⁺ = Jᵀ·(J·Jᵀ)⁻¹, computed without the inverse: (J·Jᵀ)·X = J, J⁺ = Xᵀ,
//        by LU factorisation with partial pivoting, P·A = L·U (§2.1, eq. 2.5–2.6)
// and the null-space projector N = I − J⁺·J (eq. 2.35): J·N = 0 (eq. 2.36).
// Allocation-free after construction for a fixed number of joints.

#include <Eigen/Core>
#include <Eigen/LU>

namespace testbed::control {

class RedundancyResolver {
 public:
  explicit RedundancyResolver(int num_joints);

  /// Factorises J·Jᵀ and forms J⁺ and N. Returns false if J·Jᵀ is singular
  /// to working precision (|det| tiny relative to its scale); J⁺ is then not
  /// usable.
  bool Compute(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J);

  /// q̇* = J⁺·ξ + N·b (eq. 2.34) into `dq` (sized num_joints).
  void Solve(const Eigen::Matrix<double, 6, 1>& xi, const Eigen::VectorXd& b,
             Eigen::VectorXd* dq) const;

  const Eigen::Matrix<double, Eigen::Dynamic, 6>& pseudo_inverse() const { return J_pinv_; }
  const Eigen::MatrixXd& null_space_projector() const { return N_; }
  /// Reciprocal condition estimate of J·Jᵀ from the LU (small near a singularity).
  double rcond() const { return rcond_; }

 private:
  Eigen::Matrix<double, 6, 6> JJt_;
  Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> X_;  // (J Jᵀ)⁻¹ J
  Eigen::Matrix<double, Eigen::Dynamic, 6> J_pinv_;
  Eigen::MatrixXd N_;
  double rcond_ = 0.0;
};

}  // namespace testbed::control
