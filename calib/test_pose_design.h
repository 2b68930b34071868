#pragma once
// The state of a test-pose exchange (Klimchik's criterion, minimise
// tr(W·M⁻¹)) kept up to date by low-rank updates, as DOptimalDesign does for
// log det M. With M the current design's information, U_c = J_cᵀ a
// candidate's whitened Jacobian (k_c rows) and G = M⁻¹·W·M⁻¹, each candidate
// keeps
//   A_c = J_c·M⁻¹·J_cᵀ   and   T_c = J_c·G·J_cᵀ   (k_c × k_c).
// Adding c to a design lowers the criterion by tr((I + A_c)⁻¹·T_c)
// (Woodbury), the gain. Taking pose o out first: with L·Lᵀ = (I − A_o)⁻¹ and
// Z = M⁻¹·J_oᵀ·L, M₋⁻¹ = M⁻¹ + Z·Zᵀ, so with Y = J·Z, P = J·(M⁻¹·W·Z) and
// Q = Zᵀ·W·Z
//   A_c(M₋) = A_c + Y_c·Y_cᵀ,
//   T_c(M₋) = T_c + P_c·Y_cᵀ + Y_c·P_cᵀ + Y_c·Q·Y_cᵀ = T_c + S_c·Y_cᵀ + Y_c·S_cᵀ
// with S = P + ½·Y·Q = J·(M⁻¹·W·Z + ½·Z·Q): one product of the stacked
// candidates with [Z, M⁻¹·W·Z + ½·Z·Q] per removed pose, and one trial swap
// costs O(k²·k_o) instead of O(k·p²). The gain is at most tr T_c(M₋)
// (I + A ≥ I), which the rows of Y and S give without a factorisation: most
// candidates are ruled out by it. A swap updates every block by four Grams
// (S·Yᵀ + Y·Sᵀ = G((aS + Y/a)/√2) − G((aS − Y/a)/√2)) in the kernels of
// calib/stacked_blocks.h.

#include <vector>

#include <Eigen/Core>

#include "calib/stacked_blocks.h"

namespace testbed::calib {

class TestPoseDesign {
 public:
  /// Rows a candidate may have (its blocks are kept on the stack).
  static constexpr int kMaxRowsPerCandidate = kMaxCandidateRows;

  /// `candidates`: whitened Jacobians, same column count p; `W`: p × p
  /// symmetric positive semi-definite weight; `M`: the current design's
  /// information (positive definite, else IsValid() is false).
  TestPoseDesign(const std::vector<Eigen::MatrixXd>& candidates, const Eigen::MatrixXd& W,
                 const Eigen::MatrixXd& M);

  bool IsValid() const { return valid_; }
  int num_candidates() const { return A_.size(); }
  const Eigen::MatrixXd& information() const { return M_; }

  /// For removing selected candidate `out`: false if M without it is not
  /// positive definite (the pose is essential). Otherwise the candidate
  /// that lowers tr(W·M₋⁻¹) most, scanning `out` first and then every
  /// candidate with !in[c] in index order, taking one only if its gain
  /// exceeds the best so far by `relative_threshold`·|gain of out| (so
  /// `out` itself when none does); its gain in *best_gain.
  bool BestReplacement(int out, const std::vector<char>& in, double relative_threshold, int* best,
                       double* best_gain);
  /// The exact gain of candidate c with `out` removed (for checks).
  double RemovalGain(int out, int c);
  /// Replaces `out` by `in` in the design (rank updates of the blocks; M
  /// itself refactorised, p³).
  void Swap(int out, int in);
  /// Recomputes every block from a fresh factorisation of M (bounds rounding
  /// drift: the exchange calls it once per sweep).
  void Refresh();

  /// tr(W·M⁻¹) by a factorisation (for checks).
  double Criterion() const;
  /// A_c and T_c as kept (for checks).
  Eigen::MatrixXd ProjectedInverse(int c) const;
  Eigen::MatrixXd ProjectedWeight(int c) const;

 private:
  Eigen::Index Rows(int c) const { return A_.Rows(c); }
  Eigen::Index Offset(int c) const { return A_.row_offset[static_cast<size_t>(c)]; }
  bool IsEssential(int out) const;
  // Forms Z, Q, [Y S] = J·[Z, M⁻¹·W·Z + ½·Z·Q] and each candidate's bound
  // tr T_c(M₋) for `out`; false if I − A_o is not positive definite.
  bool PrepareRemoval(int out);
  // Candidate c's gain with the prepared removal, or −∞ with *pruned when
  // its bound shows it cannot exceed `floor`.
  double Gain(int c, double floor, bool* pruned) const;
  void UpdateTraces();

  Eigen::MatrixXd J_;                       ///< all candidates' rows, stacked
  TallMatrix J_panels_;                     ///< J_, packed for the products with it
  Eigen::MatrixXd W_, W_root_, M_, M_inv_;  ///< W_root_·W_rootᵀ = W
  CandidateBlocks A_, T_;
  Eigen::VectorXd trace_T_;
  bool valid_ = false;
  // The prepared removal.
  int removal_out_ = -1;
  Eigen::MatrixXd Z_, Q_, ZS_, YS_;
  Eigen::MatrixXd YS2_, plus_, minus_;  ///< Swap's N-row work matrices
  Eigen::VectorXd row_bound_, bound_;   ///< per row, per candidate (tr T_c(M₋))
};

}  // namespace testbed::calib
