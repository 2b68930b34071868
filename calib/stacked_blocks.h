#pragma once
// Kernels over the D-optimal exchange's stacked candidates: J holds every
// candidate's Jacobian rows one after another (n ≫ p rows, p columns), and
// every trial removal and swap multiplies it by a thin matrix and updates
// one small symmetric block per candidate.
//
// Eigen's GEMM repacks the whole of J on every call (a third of the
// exchange's time before these kernels). TallMatrix packs J once, into
// panels of rows that are contiguous and fit in L1. The loops are compiled
// for x86-64-v4 (AVX-512), x86-64-v3 (AVX2 + FMA) and baseline x86-64, the
// clone chosen when the program loads. Every clone sums each element in the
// same order, the product with std::fma (exactly rounded; a library call on
// CPUs without FMA), the block updates by a rounded multiply and an add, and
// with no other contraction (the file is built with -ffp-contract=off), so
// the results are bit-identical on every machine.

#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

class TallMatrix {
 public:
  TallMatrix() = default;
  explicit TallMatrix(const Eigen::MatrixXd& J);

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }

  /// *Y = J·B (resized to rows() × B.cols()); each element summed over the
  /// columns of J in order. With `row_norms`, also each row's Σ_j Y(r, j)²
  /// (j in order), formed while the row is in registers.
  void Multiply(const Eigen::MatrixXd& B, Eigen::MatrixXd* Y,
                Eigen::VectorXd* row_norms = nullptr) const;

 private:
  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<double> panels_;  ///< per panel of rows: its columns, one after another
};

/// One small symmetric block per candidate, each k_c × k_c and column-major,
/// stored one after another; candidate c's rows of J are
/// [row_offset[c], row_offset[c + 1]).
struct CandidateBlocks {
  std::vector<Eigen::Index> row_offset;    ///< size candidates + 1
  std::vector<Eigen::Index> block_offset;  ///< into values; size candidates + 1
  std::vector<double> values;

  explicit CandidateBlocks(std::vector<Eigen::Index> row_offsets = {0});
  int size() const { return static_cast<int>(row_offset.size()) - 1; }
  Eigen::Index Rows(int c) const { return row_offset[c + 1] - row_offset[c]; }
  double* Block(int c) { return values.data() + block_offset[c]; }
  const double* Block(int c) const { return values.data() + block_offset[c]; }
};

/// For every candidate c: block_c += P_c·P_cᵀ − N_c·N_cᵀ, P_c and N_c its
/// rows of `plus` and `minus` (same row count as J, any column counts; each
/// term rounded once and added, columns in order, P before N).
/// (Column blocks of a taller matrix pass without a copy: their columns
/// must lie J's row count apart.)
void UpdateBlockGrams(const Eigen::Ref<const Eigen::MatrixXd>& plus,
                      const Eigen::Ref<const Eigen::MatrixXd>& minus, CandidateBlocks* blocks);

/// Rows a candidate may have in the exchanges' designs: its small blocks
/// live on the stack.
inline constexpr int kMaxCandidateRows = 24;
using SmallBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kMaxCandidateRows, kMaxCandidateRows>;

/// The candidates' Jacobians one after another (*J) and where each starts
/// (*row_offsets, size candidates + 1); throws std::invalid_argument naming
/// `who` if there are none, their column counts differ or one has more than
/// kMaxCandidateRows rows.
void StackCandidates(const std::vector<Eigen::MatrixXd>& candidates, const char* who,
                     Eigen::MatrixXd* J, std::vector<Eigen::Index>* row_offsets);

/// L with L·Lᵀ = D⁻¹ for a symmetric positive definite D; false if it is not.
bool InverseFactor(const SmallBlock& D, SmallBlock* L);

/// An exchange of J_o for J_in in the information M, formed as a
/// refactorising exchange forms it (same operations, same rounding), and
/// M⁻¹ from a fresh factorisation; false (M⁻¹ untouched) if M is then not
/// positive definite.
bool ExchangeInformation(const Eigen::Ref<const Eigen::MatrixXd>& J_o,
                         const Eigen::Ref<const Eigen::MatrixXd>& J_in, Eigen::MatrixXd* M,
                         Eigen::MatrixXd* M_inv);

/// block += Y_c·Y_cᵀ for one k × k block, Y_c the k rows from `y` of `cols`
/// columns with leading dimension ld; the same sums as UpdateBlockGrams.
void AddGramTo(double* block, Eigen::Index k, const double* y, Eigen::Index ld, Eigen::Index cols);

}  // namespace testbed::calib
