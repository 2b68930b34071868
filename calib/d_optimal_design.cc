#include "calib/d_optimal_design.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace testbed::calib {
namespace {

// Small symmetric blocks (k ≤ kMaxRows) live on the stack in the inner loop.
constexpr int kMaxRows = DOptimalDesign::kMaxRowsPerCandidate;
using Small =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kMaxRows>;

// log det of a symmetric positive definite block; −∞ if it is not.
double LogDetSpd(const Small& S) {
  const Eigen::LLT<Small> llt(S);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

}  // namespace

DOptimalDesign::DOptimalDesign(const std::vector<Eigen::MatrixXd>& candidates,
                               const Eigen::MatrixXd& M)
    : M_(M) {
  if (candidates.empty()) throw std::invalid_argument("DOptimalDesign: no candidates");
  const Eigen::Index p = candidates.front().cols();
  offset_.push_back(0);
  for (const Eigen::MatrixXd& Jc : candidates) {
    if (Jc.cols() != p) throw std::invalid_argument("DOptimalDesign: column counts differ");
    if (Jc.rows() > kMaxRows) {
      throw std::invalid_argument("DOptimalDesign: a candidate has " + std::to_string(Jc.rows()) +
                                  " rows (at most " + std::to_string(kMaxRows) + ")");
    }
    offset_.push_back(offset_.back() + Jc.rows());
    max_rows_ = std::max(max_rows_, Jc.rows());
  }
  J_.resize(offset_.back(), p);
  for (size_t c = 0; c < candidates.size(); ++c)
    J_.middleRows(offset_[c], candidates[c].rows()) = candidates[c];
  A_.resize(J_.rows(), max_rows_);
  Refresh();
}

void DOptimalDesign::Refresh() {
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  valid_ = llt.info() == Eigen::Success;
  if (!valid_) return;
  M_inv_ = llt.solve(Eigen::MatrixXd::Identity(M_.rows(), M_.cols()));
  removal_out_ = -1;
  const Eigen::MatrixXd Z = J_ * M_inv_;
  for (int c = 0; c + 1 < static_cast<int>(offset_.size()); ++c) {
    A_.block(Offset(c), 0, Rows(c), Rows(c)).noalias() =
        Z.middleRows(Offset(c), Rows(c)) * J_.middleRows(Offset(c), Rows(c)).transpose();
  }
  UpdateBaseGains();
}

void DOptimalDesign::UpdateBaseGains() {
  const int n = static_cast<int>(offset_.size()) - 1;
  base_gain_.resize(n);
  Small S;
  for (int c = 0; c < n; ++c) {
    const Eigen::Index k = Rows(c);
    S = A_.block(Offset(c), 0, k, k);
    S.diagonal().array() += 1.0;
    base_gain_[c] = LogDetSpd(S);
  }
}

bool DOptimalDesign::RemovalGains(int out, Eigen::VectorXd* gains, double relative_threshold) {
  if (!valid_) return false;
  const Eigen::Index ko = Rows(out);
  const auto J_o = J_.middleRows(Offset(out), ko);
  // Essential pose: the same test as a refactorisation makes (M without it
  // must stay positive definite).
  const Eigen::MatrixXd M_minus = M_ - J_o.transpose() * J_o;
  if (Eigen::LLT<Eigen::MatrixXd>(M_minus).info() != Eigen::Success) return false;
  // K = (I − A_o)⁻¹ = L·Lᵀ, so X_c·K·X_cᵀ = (X_c·L)(X_c·L)ᵀ.
  Small D = -A_.block(Offset(out), 0, ko, ko);
  D.diagonal().array() += 1.0;
  const Eigen::LLT<Small> llt_D(D);
  if (llt_D.info() != Eigen::Success) return false;
  const Small K = llt_D.solve(Small::Identity(ko, ko));
  const Small L = Eigen::LLT<Small>(K).matrixL();
  const Eigen::MatrixXd B_o = J_o * M_inv_;  // k_o × p
  // Block c: X_c·L, in one pass over the stacked rows.
  removal_BL_.noalias() = B_o.transpose() * L;
  removal_Y_.noalias() = J_ * removal_BL_;
  removal_out_ = out;
  const Eigen::MatrixXd& Y = removal_Y_;
  const int n = static_cast<int>(offset_.size()) - 1;
  gains->resize(n);
  Small S;
  auto exact = [&](int c) {
    const Eigen::Index k = Rows(c);
    const auto Y_c = Y.middleRows(Offset(c), k);
    S = A_.block(Offset(c), 0, k, k);
    S.noalias() += Y_c.lazyProduct(Y_c.transpose());  // small: no blocked GEMM
    S.diagonal().array() += 1.0;
    return LogDetSpd(S);
  };
  const double g_out = exact(out);
  // log det(I + A + YYᵀ) ≤ log det(I + A) + tr((I + A)⁻¹YYᵀ) ≤ log det(I + A)
  // + ‖Y‖²: a candidate whose bound cannot beat `out` by the threshold is
  // never taken, and gets −∞ without its factorisation.
  const double floor = relative_threshold >= 0.0 ? g_out + relative_threshold * std::abs(g_out)
                                                 : -std::numeric_limits<double>::infinity();
  for (int c = 0; c < n; ++c) {
    if (c == out) {
      (*gains)[c] = g_out;
      continue;
    }
    const double bound = base_gain_[c] + Y.middleRows(Offset(c), Rows(c)).squaredNorm();
    (*gains)[c] = bound <= floor ? -std::numeric_limits<double>::infinity() : exact(c);
  }
  return true;
}

void DOptimalDesign::Swap(int out, int in) {
  const Eigen::Index ko = Rows(out), ki = Rows(in), p = M_.cols();
  Eigen::VectorXd unused;
  if (removal_out_ != out && !RemovalGains(out, &unused, 0.0)) {
    throw std::invalid_argument("DOptimalDesign::Swap: the design needs pose " +
                                std::to_string(out));
  }
  const int n = static_cast<int>(offset_.size()) - 1;
  // Out, with RemovalGains' products: M₋⁻¹ = M⁻¹ + (BL)(BL)ᵀ, so
  // A_c(M₋) = A_c + Y_c·Y_cᵀ.
  for (int c = 0; c < n; ++c) {
    const auto Y_c = removal_Y_.middleRows(Offset(c), Rows(c));
    A_.block(Offset(c), 0, Rows(c), Rows(c)).noalias() += Y_c.lazyProduct(Y_c.transpose());
  }
  Eigen::MatrixXd M_inv_minus = M_inv_;
  M_inv_minus.noalias() += removal_BL_ * removal_BL_.transpose();
  // In (Sherman–Morrison–Woodbury): M'⁻¹ = M₋⁻¹ − M₋⁻¹U·(I + A_in)⁻¹·UᵀM₋⁻¹
  // with A_in against M₋, so A_c' = A_c − (X_c·L)(X_c·L)ᵀ, L·Lᵀ = (I + A_in)⁻¹.
  Small D = A_.block(Offset(in), 0, ki, ki);
  D.diagonal().array() += 1.0;
  const Small K = Eigen::LLT<Small>(D).solve(Small::Identity(ki, ki));
  const Small L = Eigen::LLT<Small>(K).matrixL();
  const Eigen::MatrixXd BL = (J_.middleRows(Offset(in), ki) * M_inv_minus).transpose() * L;
  const Eigen::MatrixXd Y = J_ * BL;
  for (int c = 0; c < n; ++c) {
    const auto Y_c = Y.middleRows(Offset(c), Rows(c));
    A_.block(Offset(c), 0, Rows(c), Rows(c)).noalias() -= Y_c.lazyProduct(Y_c.transpose());
  }
  removal_out_ = -1;
  UpdateBaseGains();
  // M as a refactorising exchange forms it (same operations, same rounding).
  const auto J_o = J_.middleRows(Offset(out), ko);
  const auto J_in = J_.middleRows(Offset(in), ki);
  const Eigen::MatrixXd M_minus = M_ - J_o.transpose() * J_o;
  M_ = M_minus + J_in.transpose() * J_in;
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  valid_ = llt.info() == Eigen::Success;
  if (valid_) M_inv_ = llt.solve(Eigen::MatrixXd::Identity(p, p));
}

double DOptimalDesign::LogDet() const {
  const Eigen::LLT<Eigen::MatrixXd> llt(M_);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

Eigen::MatrixXd DOptimalDesign::ProjectedInverse(int c) const {
  return A_.block(Offset(c), 0, Rows(c), Rows(c));
}

}  // namespace testbed::calib
