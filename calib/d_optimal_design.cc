#include "calib/d_optimal_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace testbed::calib {
namespace {

// Small symmetric blocks (k ≤ kMaxRows) live on the stack in the inner loop.
constexpr int kMaxRows = kMaxCandidateRows;
using Small = SmallBlock;
constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// log det of the symmetric positive definite k × k matrix S (column-major,
// overwritten by its Cholesky factor); −∞ if it is not positive definite.
// Written out because Eigen's LLT on a dynamic block costs more than the
// 9 × 9 factorisation itself, and it runs for every candidate and swap. K > 0:
// the size known when compiling (the loops unroll), K = 0: any k.
template <Eigen::Index K>
double LogDetSpdOfSize(double* S, Eigen::Index k_any) {
  const Eigen::Index k = K > 0 ? K : k_any;
  double log_det = 0.0, product = 1.0;
  for (Eigen::Index j = 0; j < k; ++j) {
    double d = S[j + j * k];
    for (Eigen::Index m = 0; m < j; ++m) d -= S[j + m * k] * S[j + m * k];
    if (!(d > 0.0)) return kMinusInfinity;
    const double l = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < k; ++i) {
      double v = S[i + j * k];
      for (Eigen::Index m = 0; m < j; ++m) v -= S[i + m * k] * S[j + m * k];
      S[i + j * k] = v / l;
    }
    // One logarithm per block, unless the product of the pivots grows large.
    product *= d;
    if (product > 1e100 || product < 1e-100) {
      log_det += std::log(product);
      product = 1.0;
    }
  }
  return log_det + std::log(product);
}

double LogDetSpd(double* S, Eigen::Index k) {
  switch (k) {
    case 3:
      return LogDetSpdOfSize<3>(S, k);
    case 6:
      return LogDetSpdOfSize<6>(S, k);
    case 9:
      return LogDetSpdOfSize<9>(S, k);
    case 12:
      return LogDetSpdOfSize<12>(S, k);
    default:
      return LogDetSpdOfSize<0>(S, k);
  }
}

// log det(I + block + Y_c·Y_cᵀ), Y_c the block's k rows of `cols` columns of
// Y from `y` (leading dimension ld; cols = 0: log det(I + block)); the sums
// are UpdateBlockGrams', so that a candidate's gain and its block after the
// swap agree.
double GainWith(const double* block, Eigen::Index k, const double* y = nullptr, Eigen::Index ld = 0,
                Eigen::Index cols = 0) {
  double S[kMaxRows * kMaxRows];
  std::copy(block, block + k * k, S);
  if (cols > 0) AddGramTo(S, k, y, ld, cols);
  for (Eigen::Index a = 0; a < k; ++a) S[a + a * k] += 1.0;
  return LogDetSpd(S, k);
}

}  // namespace

DOptimalDesign::DOptimalDesign(const std::vector<Eigen::MatrixXd>& candidates,
                               const Eigen::MatrixXd& M)
    : M_(M) {
  std::vector<Eigen::Index> offsets;
  StackCandidates(candidates, "DOptimalDesign", &J_, &offsets);
  J_panels_ = TallMatrix(J_);
  A_ = CandidateBlocks(std::move(offsets));
  Refresh();
}

void DOptimalDesign::Refresh() {
  removal_out_ = -1;
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  valid_ = llt.info() == Eigen::Success;
  if (!valid_) return;
  M_inv_ = llt.solve(Eigen::MatrixXd::Identity(M_.rows(), M_.cols()));
  Eigen::MatrixXd Z;
  J_panels_.Multiply(M_inv_, &Z);
  for (int c = 0; c < A_.size(); ++c) {
    Eigen::Map<Eigen::MatrixXd>(A_.Block(c), Rows(c), Rows(c)).noalias() =
        Z.middleRows(Offset(c), Rows(c)) * J_.middleRows(Offset(c), Rows(c)).transpose();
  }
  UpdateBaseGains();
}

void DOptimalDesign::UpdateBaseGains() {
  // The traces now; the log dets only when a trace bound cannot settle a
  // candidate (BaseGain).
  ++version_;  // every base gain computed so far is stale
  trace_.resize(A_.size());
  base_gain_.resize(A_.size());
  base_gain_version_.resize(static_cast<size_t>(A_.size()), 0);
  for (int c = 0; c < A_.size(); ++c) {
    const Eigen::Index k = Rows(c);
    const double* block = A_.Block(c);
    double trace = 0.0;
    for (Eigen::Index a = 0; a < k; ++a) trace += block[a + a * k];
    trace_[c] = trace;
  }
}

double DOptimalDesign::BaseGain(int c) {
  if (base_gain_version_[static_cast<size_t>(c)] != version_) {
    base_gain_[c] = GainWith(A_.Block(c), Rows(c));
    base_gain_version_[static_cast<size_t>(c)] = version_;
  }
  return base_gain_[c];
}

bool DOptimalDesign::IsEssential(int out) const {
  // The same test a refactorisation makes: M without the pose must stay
  // positive definite.
  const auto J_o = J_.middleRows(Offset(out), Rows(out));
  const Eigen::MatrixXd M_minus = M_ - J_o.transpose() * J_o;
  return Eigen::LLT<Eigen::MatrixXd>(M_minus).info() != Eigen::Success;
}

bool DOptimalDesign::PrepareRemoval(int out) {
  if (removal_out_ == out) return true;
  removal_out_ = -1;
  const Eigen::Index ko = Rows(out);
  Small D = -Eigen::Map<const Eigen::MatrixXd>(A_.Block(out), ko, ko);
  D.diagonal().array() += 1.0;
  Small L;
  if (!InverseFactor(D, &L)) return false;  // M − U_oU_oᵀ is singular
  removal_BL_.noalias() = M_inv_ * J_.middleRows(Offset(out), ko).transpose() * L;
  J_panels_.Multiply(removal_BL_, &removal_Y_, &removal_row_norms_);
  removal_out_ = out;
  return true;
}

bool DOptimalDesign::RemovalGains(int out, Eigen::VectorXd* gains, double relative_threshold) {
  if (!valid_ || IsEssential(out) || !PrepareRemoval(out)) return false;
  const Eigen::Index ld = removal_Y_.rows(), ko = removal_Y_.cols();
  const double* Y = removal_Y_.data();
  auto exact = [&](int c) { return GainWith(A_.Block(c), Rows(c), Y + Offset(c), ld, ko); };
  const double g_out = exact(out);
  // log det(I + A + YYᵀ) ≤ log det(I + A) + tr((I + A)⁻¹YYᵀ) ≤ log det(I + A)
  // + ‖Y‖² ≤ tr(A) + ‖Y‖²: a candidate whose bound cannot beat `out` by the
  // threshold is never taken, and gets −∞ without its factorisation. The
  // trace bound first: it needs no factorisation at all.
  const double floor =
      relative_threshold >= 0.0 ? g_out + relative_threshold * std::abs(g_out) : kMinusInfinity;
  gains->resize(A_.size());
  for (int c = 0; c < A_.size(); ++c) {
    if (c == out) {
      (*gains)[c] = g_out;
      continue;
    }
    const double y_norm = removal_row_norms_.segment(Offset(c), Rows(c)).sum();
    const bool pruned = trace_[c] + y_norm <= floor || BaseGain(c) + y_norm <= floor;
    (*gains)[c] = pruned ? kMinusInfinity : exact(c);
  }
  return true;
}

void DOptimalDesign::Swap(int out, int in) {
  Eigen::VectorXd unused;
  if (removal_out_ != out && !RemovalGains(out, &unused, 0.0)) {
    throw std::invalid_argument("DOptimalDesign::Swap: the design needs pose " +
                                std::to_string(out));
  }
  const Eigen::Index ko = Rows(out), ki = Rows(in);
  // Out, with the removal's products: M₋⁻¹ = M⁻¹ + (BL)(BL)ᵀ, so
  // A_c(M₋) = A_c + Y_c·Y_cᵀ. In (Sherman–Morrison–Woodbury):
  // M'⁻¹ = M₋⁻¹ − M₋⁻¹U·(I + A_in(M₋))⁻¹·UᵀM₋⁻¹, so
  // A_c' = A_c(M₋) − (X_c·L)(X_c·L)ᵀ with L·Lᵀ = (I + A_in(M₋))⁻¹.
  Eigen::MatrixXd M_inv_minus = M_inv_;
  M_inv_minus.noalias() += removal_BL_ * removal_BL_.transpose();
  double A_in_minus[kMaxRows * kMaxRows];
  std::copy(A_.Block(in), A_.Block(in) + ki * ki, A_in_minus);
  AddGramTo(A_in_minus, ki, removal_Y_.data() + Offset(in), removal_Y_.rows(), ko);
  Small D = Eigen::Map<const Eigen::MatrixXd>(A_in_minus, ki, ki);
  D.diagonal().array() += 1.0;
  Small L;
  if (!InverseFactor(D, &L)) throw std::logic_error("DOptimalDesign::Swap: I + A_in not definite");
  const Eigen::MatrixXd BL_in = (J_.middleRows(Offset(in), ki) * M_inv_minus).transpose() * L;
  J_panels_.Multiply(BL_in, &swap_Y_);
  UpdateBlockGrams(removal_Y_, swap_Y_, &A_);
  UpdateBaseGains();
  removal_out_ = -1;
  valid_ = ExchangeInformation(J_.middleRows(Offset(out), ko), J_.middleRows(Offset(in), ki), &M_,
                               &M_inv_);
}

double DOptimalDesign::LogDet() const {
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  if (llt.info() != Eigen::Success) return kMinusInfinity;
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

Eigen::MatrixXd DOptimalDesign::ProjectedInverse(int c) const {
  return Eigen::Map<const Eigen::MatrixXd>(A_.Block(c), Rows(c), Rows(c));
}

}  // namespace testbed::calib
