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
  const Eigen::MatrixXd Z = J_ * M_inv_;
  for (int c = 0; c + 1 < static_cast<int>(offset_.size()); ++c) {
    A_.block(Offset(c), 0, Rows(c), Rows(c)).noalias() =
        Z.middleRows(Offset(c), Rows(c)) * J_.middleRows(Offset(c), Rows(c)).transpose();
  }
}

bool DOptimalDesign::RemovalGains(int out, Eigen::VectorXd* gains) {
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
  const Eigen::MatrixXd B_o = J_o * M_inv_;              // k_o × p
  const Eigen::MatrixXd Y = (J_ * B_o.transpose()) * L;  // block c: X_c·L
  const int n = static_cast<int>(offset_.size()) - 1;
  gains->resize(n);
  Small S;
  for (int c = 0; c < n; ++c) {
    const Eigen::Index k = Rows(c);
    const auto Y_c = Y.middleRows(Offset(c), k);
    S = A_.block(Offset(c), 0, k, k);
    S.noalias() += Y_c * Y_c.transpose();
    S.diagonal().array() += 1.0;
    (*gains)[c] = LogDetSpd(S);
  }
  return true;
}

void DOptimalDesign::Swap(int out, int in) {
  const Eigen::Index ko = Rows(out), ki = Rows(in), p = M_.cols();
  // M' = M + V·C·Vᵀ with V = [J_oᵀ J_inᵀ], C = diag(−I, I) (Woodbury):
  // M'⁻¹ = M⁻¹ − M⁻¹V·(C + VᵀM⁻¹V)⁻¹·VᵀM⁻¹, so A_c' = A_c − Q_c·T·Q_cᵀ
  // with Q_c = J_c·M⁻¹·V.
  Eigen::MatrixXd Vt(ko + ki, p);
  Vt.topRows(ko) = J_.middleRows(Offset(out), ko);
  Vt.bottomRows(ki) = J_.middleRows(Offset(in), ki);
  const Eigen::MatrixXd BV = Vt * M_inv_;  // VᵀM⁻¹
  Eigen::MatrixXd G = BV * Vt.transpose();
  G.diagonal().head(ko).array() -= 1.0;
  G.diagonal().tail(ki).array() += 1.0;
  const Eigen::MatrixXd T = G.partialPivLu().inverse();
  const Eigen::MatrixXd Q = J_ * BV.transpose();
  for (int c = 0; c + 1 < static_cast<int>(offset_.size()); ++c) {
    const Eigen::Index k = Rows(c);
    const auto Q_c = Q.middleRows(Offset(c), k);
    A_.block(Offset(c), 0, k, k).noalias() -= Q_c * T * Q_c.transpose();
  }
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
