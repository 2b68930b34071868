#include "calib/test_pose_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace testbed::calib {
namespace {

using Small = SmallBlock;
using ConstBlockMap = Eigen::Map<const Eigen::MatrixXd>;

// A bound is compared after rounding: it must clear the best gain by this
// much more (relative) before a candidate is ruled out on it.
constexpr double kBoundMargin = 1e-10;

double Trace(const double* block, Eigen::Index k) {
  double t = 0.0;
  for (Eigen::Index a = 0; a < k; ++a) t += block[a + a * k];
  return t;
}

// V with V·Vᵀ = W for a symmetric positive semi-definite W (its
// eigenvectors scaled by √λ, the null directions left out).
Eigen::MatrixXd SquareRoot(const Eigen::MatrixXd& W) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(W);
  const double floor = 1e-14 * std::max(eig.eigenvalues().maxCoeff(), 0.0);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < W.rows(); ++i) {
    if (eig.eigenvalues()[i] > floor) kept.push_back(i);
  }
  Eigen::MatrixXd V(W.rows(), static_cast<Eigen::Index>(kept.size()));
  for (size_t j = 0; j < kept.size(); ++j) {
    V.col(static_cast<Eigen::Index>(j)) =
        eig.eigenvectors().col(kept[j]) * std::sqrt(eig.eigenvalues()[kept[j]]);
  }
  return V;
}

// S·Yᵀ + Y·Sᵀ = G(X₊) − G(X₋) with X± = (a·S ± Y/a)/√2 and G(X) = X·Xᵀ;
// a balances the two so that neither Gram swamps the other in rounding.
// Writes X₊ and X₋ into columns [at, at + S.cols()) of *plus and *minus.
template <typename SMatrix, typename YMatrix>
void SymmetricSplit(const SMatrix& S, const YMatrix& Y, Eigen::Index at, Eigen::MatrixXd* plus,
                    Eigen::MatrixXd* minus) {
  const double s = S.norm(), y = Y.norm();
  const double a = s > 0.0 && y > 0.0 ? std::sqrt(y / s) : 1.0;
  const double r = std::sqrt(0.5);
  plus->middleCols(at, S.cols()) = (r * a) * S + (r / a) * Y;
  minus->middleCols(at, S.cols()) = (r * a) * S - (r / a) * Y;
}

}  // namespace

TestPoseDesign::TestPoseDesign(const std::vector<Eigen::MatrixXd>& candidates,
                               const Eigen::MatrixXd& W, const Eigen::MatrixXd& M)
    : W_(W), M_(M) {
  std::vector<Eigen::Index> offsets;
  StackCandidates(candidates, "TestPoseDesign", &J_, &offsets);
  const Eigen::Index p = J_.cols();
  if (W.rows() != p || W.cols() != p) throw std::invalid_argument("TestPoseDesign: W is not p × p");
  J_panels_ = TallMatrix(J_);
  W_root_ = SquareRoot(W_);
  A_ = CandidateBlocks(offsets);
  T_ = CandidateBlocks(std::move(offsets));
  Refresh();
}

void TestPoseDesign::Refresh() {
  removal_out_ = -1;
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  valid_ = llt.info() == Eigen::Success;
  if (!valid_) return;
  const Eigen::Index p = M_.rows();
  M_inv_ = llt.solve(Eigen::MatrixXd::Identity(p, p));
  // A_c = G(J_c·R⁻ᵀ) with M = R·Rᵀ, T_c = G(J_c·M⁻¹·V) with V·Vᵀ = W.
  const Eigen::MatrixXd R_inv_T =
      llt.matrixU().solve(Eigen::MatrixXd::Identity(p, p));  // Rᵀ = U, so U⁻¹ = R⁻ᵀ
  Eigen::MatrixXd K, KW;
  J_panels_.Multiply(R_inv_T, &K);
  J_panels_.Multiply(M_inv_ * W_root_, &KW);
  std::fill(A_.values.begin(), A_.values.end(), 0.0);
  std::fill(T_.values.begin(), T_.values.end(), 0.0);
  const Eigen::MatrixXd none(J_.rows(), 0);
  UpdateBlockGrams(K, none, &A_);
  UpdateBlockGrams(KW, none, &T_);
  UpdateTraces();
}

void TestPoseDesign::UpdateTraces() {
  trace_T_.resize(T_.size());
  for (int c = 0; c < T_.size(); ++c) trace_T_[c] = Trace(T_.Block(c), Rows(c));
}

bool TestPoseDesign::IsEssential(int out) const {
  // The test a refactorising exchange makes: M without the pose must stay
  // positive definite.
  const auto J_o = J_.middleRows(Offset(out), Rows(out));
  const Eigen::MatrixXd M_minus = M_ - J_o.transpose() * J_o;
  return Eigen::LLT<Eigen::MatrixXd>(M_minus).info() != Eigen::Success;
}

bool TestPoseDesign::PrepareRemoval(int out) {
  if (removal_out_ == out) return true;
  removal_out_ = -1;
  const Eigen::Index ko = Rows(out), p = M_.cols();
  Small D = -ConstBlockMap(A_.Block(out), ko, ko);
  D.diagonal().array() += 1.0;
  Small L;
  if (!InverseFactor(D, &L)) return false;  // M − U_oU_oᵀ is singular
  Z_.noalias() = M_inv_ * J_.middleRows(Offset(out), ko).transpose() * L;
  const Eigen::MatrixXd WZ = W_ * Z_;
  Q_.noalias() = Z_.transpose() * WZ;
  // S = P + ½·Y·Q = J·(M⁻¹·W·Z + ½·Z·Q): T_c(M₋) = T_c + S_c·Y_cᵀ + Y_c·S_cᵀ.
  ZS_.resize(p, 2 * ko);
  ZS_ << Z_, M_inv_ * WZ + 0.5 * Z_ * Q_;
  J_panels_.Multiply(ZS_, &YS_);  // [Y S]
  // tr T_c(M₋) = tr T_c + 2·Σ over c's rows of S_r·Y_rᵀ, in chunks of rows
  // that stay in L1 across the columns.
  const auto Y = YS_.leftCols(ko);
  const auto S = YS_.rightCols(ko);
  const Eigen::Index n = YS_.rows();
  constexpr Eigen::Index kChunk = 256;
  row_bound_.resize(n);
  for (Eigen::Index r0 = 0; r0 < n; r0 += kChunk) {
    const Eigen::Index m = std::min(kChunk, n - r0);
    auto acc = row_bound_.segment(r0, m).array();
    acc.setZero();
    for (Eigen::Index j = 0; j < ko; ++j) {
      acc += S.col(j).segment(r0, m).array() * Y.col(j).segment(r0, m).array();
    }
    acc *= 2.0;
  }
  bound_.resize(A_.size());
  for (int c = 0; c < A_.size(); ++c) {
    bound_[c] = trace_T_[c] + row_bound_.segment(Offset(c), Rows(c)).sum();
  }
  removal_out_ = out;
  return true;
}

double TestPoseDesign::Gain(int c, double floor, bool* pruned) const {
  // gain ≤ tr T_c(M₋) (I + A ≥ I): a candidate whose bound cannot beat
  // `floor` is ruled out without its factorisation.
  *pruned = bound_[c] * (1.0 - kBoundMargin) <= floor;
  if (*pruned) return -std::numeric_limits<double>::infinity();
  const Eigen::Index k = Rows(c), off = Offset(c), ko = Z_.cols();
  const auto Y = YS_.block(off, 0, k, ko);
  const auto S = YS_.block(off, ko, k, ko);
  // Small products, coefficient by coefficient (Eigen's GEMM would pack the
  // operands for every candidate).
  Small I_A = ConstBlockMap(A_.Block(c), k, k);
  I_A.noalias() += Y.lazyProduct(Y.transpose());
  I_A.diagonal().array() += 1.0;
  Small T = ConstBlockMap(T_.Block(c), k, k);
  T.noalias() += S.lazyProduct(Y.transpose());
  T.noalias() += Y.lazyProduct(S.transpose());
  return Eigen::LLT<Small>(I_A).solve(T).trace();
}

bool TestPoseDesign::BestReplacement(int out, const std::vector<char>& in,
                                     double relative_threshold, int* best, double* best_gain) {
  if (!valid_ || IsEssential(out) || !PrepareRemoval(out)) return false;
  bool pruned = false;
  *best = out;
  *best_gain = Gain(out, -std::numeric_limits<double>::infinity(), &pruned);
  const double threshold = relative_threshold * std::abs(*best_gain);
  for (int c = 0; c < A_.size(); ++c) {
    if (in[static_cast<size_t>(c)]) continue;
    // Ruled out when its bound cannot beat the best by the threshold: it
    // would not be taken on its exact gain either.
    const double g = Gain(c, *best_gain + threshold, &pruned);
    if (!pruned && g > *best_gain + threshold) {
      *best_gain = g;
      *best = c;
    }
  }
  return true;
}

double TestPoseDesign::RemovalGain(int out, int c) {
  if (!valid_ || IsEssential(out) || !PrepareRemoval(out))
    return std::numeric_limits<double>::quiet_NaN();
  bool pruned = false;
  return Gain(c, -std::numeric_limits<double>::infinity(), &pruned);
}

void TestPoseDesign::Swap(int out, int in) {
  if (!valid_ || IsEssential(out) || !PrepareRemoval(out)) {
    throw std::invalid_argument("TestPoseDesign::Swap: the design needs pose " +
                                std::to_string(out));
  }
  const Eigen::Index ki = Rows(in), ko = Rows(out), p = M_.cols();
  // Out: A(M₋) = A + YYᵀ, T(M₋) = T + S·Yᵀ + Y·Sᵀ from the prepared [Y S].
  // (The N-row work matrices are members: fresh ones would page-fault on
  // every swap.)
  const auto Y = YS_.leftCols(ko);
  const auto S = YS_.rightCols(ko);
  Eigen::MatrixXd M_inv_minus = M_inv_;
  M_inv_minus.noalias() += Z_ * Z_.transpose();
  // In (Woodbury): M'⁻¹ = M₋⁻¹ − Z₂·Z₂ᵀ with L₂·L₂ᵀ = (I + A_in(M₋))⁻¹ and
  // Z₂ = M₋⁻¹·J_inᵀ·L₂; so A' = A(M₋) − Y₂Y₂ᵀ and T' = T(M₋) − S₂Y₂ᵀ −
  // Y₂S₂ᵀ with Y₂ = J·Z₂, S₂ = J·(M₋⁻¹·W·Z₂ − ½·Z₂·Q₂), Q₂ = Z₂ᵀ·W·Z₂.
  const auto Y_in = Y.middleRows(Offset(in), ki);
  Small D = ConstBlockMap(A_.Block(in), ki, ki);
  D.noalias() += Y_in * Y_in.transpose();
  D.diagonal().array() += 1.0;
  Small L;
  if (!InverseFactor(D, &L)) throw std::logic_error("TestPoseDesign::Swap: I + A_in not definite");
  const Eigen::MatrixXd Z2 = M_inv_minus * J_.middleRows(Offset(in), ki).transpose() * L;
  const Eigen::MatrixXd WZ2 = W_ * Z2;
  const Eigen::MatrixXd Q2 = Z2.transpose() * WZ2;
  ZS_.resize(p, 2 * ki);
  ZS_ << Z2, M_inv_minus * WZ2 - 0.5 * Z2 * Q2;
  J_panels_.Multiply(ZS_, &YS2_);
  const auto Y2 = YS2_.leftCols(ki);
  const auto S2 = YS2_.rightCols(ki);
  // A: + G(Y) − G(Y₂), the plus and minus halves side by side.
  plus_.resize(J_.rows(), ko + ki);
  minus_.resize(J_.rows(), ko + ki);
  plus_.leftCols(ko) = Y;
  minus_.leftCols(ki) = Y2;
  UpdateBlockGrams(plus_.leftCols(ko), minus_.leftCols(ki), &A_);
  // T: + (S·Yᵀ + Y·Sᵀ) − (S₂·Y₂ᵀ + Y₂·S₂ᵀ) as four Grams.
  SymmetricSplit(S, Y, 0, &plus_, &minus_);
  SymmetricSplit(S2, Y2, ko, &minus_, &plus_);
  UpdateBlockGrams(plus_, minus_, &T_);
  UpdateTraces();
  removal_out_ = -1;
  valid_ = ExchangeInformation(J_.middleRows(Offset(out), ko), J_.middleRows(Offset(in), ki), &M_,
                               &M_inv_);
}

double TestPoseDesign::Criterion() const {
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return llt.solve(W_).trace();
}

Eigen::MatrixXd TestPoseDesign::ProjectedInverse(int c) const {
  return ConstBlockMap(A_.Block(c), Rows(c), Rows(c));
}

Eigen::MatrixXd TestPoseDesign::ProjectedWeight(int c) const {
  return ConstBlockMap(T_.Block(c), Rows(c), Rows(c));
}

}  // namespace testbed::calib
