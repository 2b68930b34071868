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
// With L·Lᵀ = (I − A_o)⁻¹ and Y_c = X_c·L, log det(I + A_c + Y_cY_cᵀ) ≤
// log det(I + A_c) + ‖Y_c‖² ≤ tr A_c + ‖Y_c‖² (log det(I + B) ≤ tr B), so
// most candidates are ruled out from that product alone, without their
// k × k factorisation.
// The product is also what Swap needs to take the pose out. The products
// with the stacked candidates and the k × k block updates run in the
// kernels of calib/stacked_blocks.h.

#include <vector>

#include <Eigen/Core>

#include "calib/stacked_blocks.h"

namespace testbed::calib {

class DOptimalDesign {
 public:
  /// Rows a candidate may have (its blocks are kept on the stack).
  static constexpr int kMaxRowsPerCandidate = kMaxCandidateRows;

  /// `candidates`: whitened Jacobians, same column count; `M`: the current
  /// design's information (positive definite, else IsValid() is false).
  DOptimalDesign(const std::vector<Eigen::MatrixXd>& candidates, const Eigen::MatrixXd& M);

  /// False if M is not positive definite (no exchange is possible).
  bool IsValid() const { return valid_; }
  int num_candidates() const { return A_.size(); }
  const Eigen::MatrixXd& information() const { return M_; }

  /// For removing selected candidate `out`: whether M stays positive
  /// definite without it (false: the pose is essential), and then in
  /// `gains` (size = candidates) log det(I + J_c·(M − U_oU_oᵀ)⁻¹·J_cᵀ) for
  /// every candidate c, `out` itself included: log det M − U_oU_oᵀ + U_cU_cᵀ
  /// up to the common term log det(M − U_oU_oᵀ).
  /// With `relative_threshold` ≥ 0, a candidate that cannot beat `out`'s
  /// own gain g_out by more than relative_threshold·|g_out| gets −∞ instead
  /// of its gain (bounded by tr A_c + ‖X_c·L‖², then log det(I + A_c) +
  /// ‖X_c·L‖²; no factorisation of its updated block).
  bool RemovalGains(int out, Eigen::VectorXd* gains, double relative_threshold = -1.0);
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
  Eigen::Index Rows(int c) const { return A_.Rows(c); }
  Eigen::Index Offset(int c) const { return A_.row_offset[static_cast<size_t>(c)]; }
  bool IsEssential(int out) const;
  // Forms removal_BL_ = M⁻¹·J_oᵀ·L with L·Lᵀ = (I − A_o)⁻¹, removal_Y_ =
  // J·removal_BL_ (block c: X_c·L) and its rows' squared norms; false if
  // I − A_o is not positive definite.
  bool PrepareRemoval(int out);
  void UpdateBaseGains();  ///< after A_ changed
  double BaseGain(int c);  ///< log det(I + A_c), factorised once per change of A_

  Eigen::MatrixXd J_;    ///< all candidates' rows, stacked
  TallMatrix J_panels_;  ///< J_, packed for the products with it
  Eigen::MatrixXd M_, M_inv_;
  CandidateBlocks A_;          ///< A_c = J_c·M⁻¹·J_cᵀ
  Eigen::VectorXd trace_;      ///< tr A_c ≥ log det(I + A_c), the cheapest bound's first term
  Eigen::VectorXd base_gain_;  ///< log det(I + A_c) where computed for A_ of version_
  std::vector<long> base_gain_version_;  ///< version_ of A_ each base_gain_ is of (0: none)
  long version_ = 0;                     ///< counts the changes of A_ (from 1)
  // The last removal's products, which Swap of the same pose reuses.
  int removal_out_ = -1;  ///< −1 once M has changed
  Eigen::MatrixXd removal_BL_, removal_Y_;
  Eigen::VectorXd removal_row_norms_;
  Eigen::MatrixXd swap_Y_;  ///< Swap's product for the pose taken in (kept: 2.6 MB at 4000 poses)
  bool valid_ = false;
};

}  // namespace testbed::calib
