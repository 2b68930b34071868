#include "control/momentum_observer.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

namespace testbed::control {
namespace {

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// (J_v·J_vᵀ)⁺ of the linear rows, by the eigenvalues of the symmetric 3×3
// (allocation-free): λ = σ², so σ below 1e-6·σ_max is λ below 1e-12·λ_max.
Eigen::Matrix3d LinearGramPseudoInverse(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF) {
  const Eigen::Matrix3d A = J_WF.topRows<3>() * J_WF.topRows<3>().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
  const Eigen::Vector3d& lambda = eig.eigenvalues();
  const double tolerance = 1e-12 * lambda.cwiseAbs().maxCoeff();
  Eigen::Vector3d inverse = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (lambda[i] > tolerance) inverse[i] = 1.0 / lambda[i];
  }
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

bool MomentumObserver::Options::IsValid(std::string* why) const {
  if (!PositiveFinite(gain_per_s)) {
    *why = "gain_per_s must be finite and > 0 (got " + std::to_string(gain_per_s) + ")";
    return false;
  }
  for (Eigen::Index i = 0; i < joint_gains_per_s.size(); ++i) {
    if (!PositiveFinite(joint_gains_per_s[i])) {
      *why = "joint_gains_per_s[" + std::to_string(i) + "] must be finite and > 0 (got " +
             std::to_string(joint_gains_per_s[i]) + ")";
      return false;
    }
  }
  return true;
}

MomentumObserver::MomentumObserver(NominalDynamics* dynamics, int arm, Options options)
    : dynamics_(dynamics), arm_(arm) {
  std::string why;
  if (dynamics_ == nullptr) throw std::invalid_argument("MomentumObserver: no dynamics");
  if (!options.IsValid(&why)) throw std::invalid_argument("MomentumObserver: " + why);
  const int n = dynamics_->num_joints(arm_);  // throws for an unknown arm
  if (options.joint_gains_per_s.size() == 0) {
    gains_ = Eigen::VectorXd::Constant(n, options.gain_per_s);
  } else if (options.joint_gains_per_s.size() == n) {
    gains_ = options.joint_gains_per_s;
  } else {
    throw std::invalid_argument("MomentumObserver: joint_gains_per_s has " +
                                std::to_string(options.joint_gains_per_s.size()) +
                                " entries, the arm " + std::to_string(n) + " joints");
  }
  decay_.setZero(n);
  M_.setZero(n, n);
  for (Eigen::VectorXd* v : {&p_, &p_previous_, &beta_, &beta_previous_, &mean_external_, &r_})
    v->setZero(n);
}

void MomentumObserver::CheckSize(const Eigen::VectorXd& v, const char* name) const {
  if (v.size() != num_joints()) {
    throw std::invalid_argument(std::string("MomentumObserver: ") + name + " has " +
                                std::to_string(v.size()) + " entries, the arm " +
                                std::to_string(num_joints()) + " joints");
  }
}

void MomentumObserver::Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  CheckSize(q, "q");
  CheckSize(dq, "dq");
  dynamics_->MomentumTerms(arm_, q, dq, &M_, &beta_previous_);
  p_previous_.noalias() = M_ * dq;
  r_.setZero();
  is_reset_ = true;
}

const Eigen::VectorXd& MomentumObserver::Update(const Eigen::VectorXd& tau_motor,
                                                const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                                double h_s) {
  if (!is_reset_) throw std::logic_error("MomentumObserver: Update() before Reset()");
  CheckSize(tau_motor, "tau_motor");
  CheckSize(q, "q");
  CheckSize(dq, "dq");
  if (!PositiveFinite(h_s)) {
    throw std::invalid_argument("MomentumObserver: step h_s must be finite and > 0 (got " +
                                std::to_string(h_s) + ")");
  }
  if (h_s != h_decay_s_) {
    decay_.array() = (-h_s * gains_.array()).exp();
    h_decay_s_ = h_s;
  }
  dynamics_->MomentumTerms(arm_, q, dq, &M_, &beta_);
  p_.noalias() = M_ * dq;
  // E_k/h: the external torque's mean over the tick, from the measured
  // momentum increment (exact) and the trapezoidal mean of β.
  mean_external_ = (p_ - p_previous_) / h_s - tau_motor + 0.5 * (beta_ + beta_previous_);
  r_.array() = decay_.array() * r_.array() + (1.0 - decay_.array()) * mean_external_.array();
  std::swap(p_, p_previous_);
  std::swap(beta_, beta_previous_);
  return r_;
}

FrameJacobianFilter::FrameJacobianFilter(const MomentumObserver& observer)
    : gains_(observer.gains_per_s()),
      decay_(Eigen::RowVectorXd::Zero(gains_.size())),
      previous_(Jacobian::Zero(6, gains_.size())),
      filtered_(Jacobian::Zero(6, gains_.size())) {}

void FrameJacobianFilter::CheckColumns(const Jacobian& J_WF) const {
  if (J_WF.cols() != gains_.size()) {
    throw std::invalid_argument("FrameJacobianFilter: a Jacobian of " +
                                std::to_string(J_WF.cols()) + " columns for " +
                                std::to_string(gains_.size()) + " joints");
  }
}

void FrameJacobianFilter::Reset(const Jacobian& J_WF) {
  CheckColumns(J_WF);
  previous_ = J_WF;
  filtered_ = J_WF;
  is_reset_ = true;
}

const FrameJacobianFilter::Jacobian& FrameJacobianFilter::Update(const Jacobian& J_WF, double h_s) {
  if (!is_reset_) throw std::logic_error("FrameJacobianFilter: Update() before Reset()");
  CheckColumns(J_WF);
  if (!PositiveFinite(h_s)) {
    throw std::invalid_argument("FrameJacobianFilter: step h_s must be finite and > 0 (got " +
                                std::to_string(h_s) + ")");
  }
  if (h_s != h_decay_s_) {
    decay_.array() = (-h_s * gains_.array()).exp().transpose();
    h_decay_s_ = h_s;
  }
  // The same zero-order-hold low pass as r, on the tick's mean Jacobian.
  for (Eigen::Index j = 0; j < filtered_.cols(); ++j) {
    filtered_.col(j) =
        decay_[j] * filtered_.col(j) + (1.0 - decay_[j]) * 0.5 * (previous_.col(j) + J_WF.col(j));
  }
  previous_ = J_WF;
  return filtered_;
}

Eigen::Vector3d ExternalForceAtFrame(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF,
                                     const Eigen::VectorXd& tau_ext_Nm) {
  if (tau_ext_Nm.size() != J_WF.cols()) {
    throw std::invalid_argument("ExternalForceAtFrame: " + std::to_string(tau_ext_Nm.size()) +
                                " torques for a Jacobian of " + std::to_string(J_WF.cols()) +
                                " joints");
  }
  // (J_vᵀ)⁺ = (J_v·J_vᵀ)⁺·J_v: the least-squares force of J_vᵀ·F = τ.
  const Eigen::Vector3d projected = J_WF.topRows<3>() * tau_ext_Nm;
  return LinearGramPseudoInverse(J_WF) * projected;
}

Eigen::Matrix<double, 6, 1> ExternalWrenchAtFrame(
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF, const Eigen::VectorXd& tau_ext_Nm,
    const WrenchEstimateOptions& options) {
  if (tau_ext_Nm.size() != J_WF.cols()) {
    throw std::invalid_argument("ExternalWrenchAtFrame: " + std::to_string(tau_ext_Nm.size()) +
                                " torques for a Jacobian of " + std::to_string(J_WF.cols()) +
                                " joints");
  }
  if (!(options.moment_arm_m > 0.0)) {
    throw std::invalid_argument("ExternalWrenchAtFrame: moment_arm_m must be > 0");
  }
  const double L = options.moment_arm_m;
  Eigen::MatrixXd A(J_WF.cols(), 6);
  A.leftCols<3>() = J_WF.topRows<3>().transpose();
  A.rightCols<3>() = L * J_WF.bottomRows<3>().transpose();
  Eigen::Matrix<double, 6, 1> w = DampedLeastSquares(A, tau_ext_Nm, options.damping);
  w.tail<3>() *= L;
  return w;
}

Eigen::Matrix3d ExternalForceCovariance(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF,
                                        const Eigen::VectorXd& r_std_Nm) {
  if (r_std_Nm.size() != J_WF.cols()) {
    throw std::invalid_argument("ExternalForceCovariance: " + std::to_string(r_std_Nm.size()) +
                                " deviations for a Jacobian of " + std::to_string(J_WF.cols()) +
                                " joints");
  }
  Eigen::Matrix3d projected = Eigen::Matrix3d::Zero();  // J_v·diag(σ²)·J_vᵀ
  for (Eigen::Index j = 0; j < J_WF.cols(); ++j) {
    const Eigen::Vector3d column = J_WF.block<3, 1>(0, j);
    projected += (r_std_Nm[j] * r_std_Nm[j]) * column * column.transpose();
  }
  const Eigen::Matrix3d gram_pinv = LinearGramPseudoInverse(J_WF);
  return gram_pinv * projected * gram_pinv;
}

double ResidualNoiseStd(double torque_noise_std_Nm, double gain_per_s, double h_s) {
  // r_k = a·r_{k−1} + (1 − a)·w_k: var = (1 − a)²·σ²/(1 − a²).
  const double a = std::exp(-gain_per_s * h_s);
  return torque_noise_std_Nm * std::sqrt((1.0 - a) / (1.0 + a));
}

double DetectionLatency_s(double threshold_N, double force_N, double gain_per_s) {
  if (force_N <= threshold_N) return std::numeric_limits<double>::infinity();
  return -std::log1p(-threshold_N / force_N) / gain_per_s;
}

}  // namespace testbed::control
