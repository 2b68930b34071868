#pragma once
// The state of a D-optimal exchange (Fedorov) kept up to date by low-rank
// updates instead of refactorisations. With M the information of the
// current design and U_c = J_cᵀ a candidate's whitened Jacobian (k_c rows),
// each candidate keeps A_c = J_c·M⁻¹·J_cᵀ (k_c × k_c). Taking pose o out and
// candidate c in changes log det M by (matrix determinant lemma, Woodbury)
//   log det(I − A_o) + log det(I + J_c·(M − U_oU_oᵀ)⁻¹·J_cᵀ),
//   J_c·(M − U_oU_oᵀ)⁻¹·J_cᵀ = A_c + X_c·(I − A_o)⁻¹·X_cᵀ,  X_c = J_c·M⁻¹·J_oᵀ,
// so one trial swap costs O(k²·p) (one product of the stacked candidates
// with J_o·M⁻¹) instead of O(k·p²) plus a factorisation of M per removal.

#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

class DOptimalDesign {
 public:
  /// Rows a candidate may have (its blocks are kept on the stack).
  static constexpr int kMaxRowsPerCandidate = 24;

  /// `candidates`: whitened Jacobians, same column count; `M`: the current
  /// design's information (positive definite, else IsValid() is false).
  DOptimalDesign(const std::vector<Eigen::MatrixXd>& candidates, const Eigen::MatrixXd& M);

  /// False if M is not positive definite (no exchange is possible).
  bool IsValid() const { return valid_; }
  const Eigen::MatrixXd& information() const { return M_; }

  /// For removing selected candidate `out`: whether M stays positive
  /// definite without it (false: the pose is essential), and then in
  /// `gains` (size = candidates) log det(I + J_c·(M − U_oU_oᵀ)⁻¹·J_cᵀ) for
  /// every candidate c, `out` itself included: log det M − U_oU_oᵀ + U_cU_cᵀ
  /// up to the common term log det(M − U_oU_oᵀ).
  bool RemovalGains(int out, Eigen::VectorXd* gains);
  /// Replaces `out` by `in` in the design (rank-2k updates of M⁻¹'s
  /// products A_c; M itself refactorised, p³).
  void Swap(int out, int in);
  /// Recomputes every A_c from a fresh factorisation of M (bounds rounding
  /// drift: the exchange calls it once per sweep).
  void Refresh();

  /// log det M by a factorisation (for checks).
  double LogDet() const;
  /// A_c as kept (for checks).
  Eigen::MatrixXd ProjectedInverse(int c) const;

 private:
  Eigen::Index Rows(int c) const { return offset_[static_cast<size_t>(c) + 1] - Offset(c); }
  Eigen::Index Offset(int c) const { return offset_[static_cast<size_t>(c)]; }

  Eigen::MatrixXd J_;  ///< all candidates' rows, stacked
  std::vector<Eigen::Index> offset_;
  Eigen::Index max_rows_ = 0;
  Eigen::MatrixXd M_, M_inv_;
  Eigen::MatrixXd A_;  ///< A_c in rows [offset_c, offset_c+1), columns [0, k_c)
  bool valid_ = false;
};

}  // namespace testbed::calib
