// Seed 002's eq. 18: every pair of [fixed points, readings], tracker
// distance − model distance. Quadratic in the readings; the seed's reference.

#include <algorithm>
#include <cmath>

#include "calib/eccentricity_criterion.h"

namespace testbed::calib {
namespace {

constexpr int kPerJoint = 15;

// r_ij = |u_ij^LT| − |u_ij^model| over every pair i < j of [fixed points,
// readings]; one 15-parameter block per joint. Point Jacobians are computed
// once per evaluation.
class PairDistanceCost : public ceres::CostFunction {
 public:
  PairDistanceCost(const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
                   const std::vector<Eigen::Vector3d>& measured, int nfixed,
                   const std::vector<double>& target, EccentricModel::Form form)
      : model_(model), q_(q), measured_(measured), nfixed_(nfixed), target_(target), form_(form) {
    set_num_residuals(static_cast<int>(target.size()));
    for (int j = 0; j < model.chain().num_joints(); ++j)
      mutable_parameter_block_sizes()->push_back(kPerJoint);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = model_.chain().num_joints();
    const Eigen::VectorXd x = GatherJointBlocks(parameters, n);
    const size_t N = measured_.size();
    std::vector<Eigen::Vector3d> m(N);
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> J(N);
    const bool want_J = jacobians != nullptr;
    for (size_t i = 0; i < N; ++i) {
      if (static_cast<int>(i) < nfixed_) {
        m[i] = measured_[i];  // a fixed point: the model's is the measured one
        if (want_J) J[i] = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, kPerJoint * n);
      } else {
        m[i] =
            model_.Point(q_[i - static_cast<size_t>(nfixed_)], x, form_, want_J ? &J[i] : nullptr);
      }
    }
    size_t r = 0;
    Eigen::RowVectorXd g(kPerJoint * n);
    for (size_t i = 0; i < N; ++i) {
      for (size_t j = i + 1; j < N; ++j, ++r) {
        const Eigen::Vector3d u = m[i] - m[j];
        const double len = u.norm();
        residuals[r] = target_[r] - len;
        if (!want_J) continue;
        if (len < 1e-12) {  // coincident model points (repeated poses): no gradient
          for (int b = 0; b < n; ++b) {
            if (jacobians[b] == nullptr) continue;
            for (int k = 0; k < kPerJoint; ++k)
              jacobians[b][r * kPerJoint + static_cast<size_t>(k)] = 0.0;
          }
          continue;
        }
        const Eigen::RowVector3d uh = (u / len).transpose();
        g.noalias() = -uh * (J[i] - J[j]);
        for (int b = 0; b < n; ++b) {
          if (jacobians[b] == nullptr) continue;
          for (int k = 0; k < kPerJoint; ++k)
            jacobians[b][r * kPerJoint + static_cast<size_t>(k)] = g[kPerJoint * b + k];
        }
      }
    }
    return true;
  }

 private:
  const EccentricModel& model_;
  const std::vector<Eigen::VectorXd>& q_;
  const std::vector<Eigen::Vector3d>& measured_;
  int nfixed_;
  const std::vector<double>& target_;
  EccentricModel::Form form_;
};

class PairCriterion : public EccentricityCriterion {
 public:
  PairCriterion(const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
                const std::vector<Eigen::Vector3d>& p_M,
                const std::vector<Eigen::Vector3d>& fixed_M)
      : model_(model), q_(q), nfixed_(static_cast<int>(fixed_M.size())) {
    measured_ = fixed_M;
    measured_.insert(measured_.end(), p_M.begin(), p_M.end());
    const size_t N = measured_.size();
    target_.reserve(N * (N - 1) / 2);
    for (size_t i = 0; i < N; ++i) {
      for (size_t j = i + 1; j < N; ++j) target_.push_back((measured_[i] - measured_[j]).norm());
    }
  }

  int num_nuisance() const override { return 0; }

  std::unique_ptr<ceres::CostFunction> Cost(EccentricModel::Form form) const override {
    return std::make_unique<PairDistanceCost>(model_, q_, measured_, nfixed_, target_, form);
  }

  Eigen::MatrixXd ScaledGram(const Eigen::VectorXd& scales) const override {
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(scales.size());
    Eigen::MatrixXd Js =
        FullJacobian(*Cost(EccentricModel::Form::kSineCosine), CriterionBlocks(x, {}));
    Js *= scales.asDiagonal();
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(Js.cols(), Js.cols());
    gram.selfadjointView<Eigen::Lower>().rankUpdate(Js.transpose());
    return gram.selfadjointView<Eigen::Lower>();
  }

  // The least-squares sandwich for independent point noise behind
  // correlated pair residuals (r = A·ε, each reading in N−1 pairs):
  // Cov = σ²·H⁻¹·(JᵀA)(AᵀJ)·H⁻¹ with H = JᵀJ, σ² = mean(r²)/2 at the fit.
  Eigen::MatrixXd Covariance(const Eigen::MatrixXd& basis, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& /*nuisance*/) const override {
    const Eigen::Index r = basis.cols();
    const Eigen::VectorXd x = basis * z;
    Eigen::VectorXd res;
    const Eigen::MatrixXd Jz =
        FullJacobian(*Cost(EccentricModel::Form::kSineCosine), CriterionBlocks(x, {}), &res) *
        basis;
    const size_t nf = static_cast<size_t>(nfixed_), N = measured_.size();
    Eigen::MatrixXd JtA = Eigen::MatrixXd::Zero(r, 3 * static_cast<Eigen::Index>(N - nf));
    Eigen::Index row = 0;
    for (size_t i = 0; i < N; ++i) {
      for (size_t j = i + 1; j < N; ++j, ++row) {
        const Eigen::Vector3d d = measured_[i] - measured_[j];
        const double len = d.norm();
        if (len < 1e-12) continue;
        const Eigen::MatrixXd g_u = Jz.row(row).transpose() * (d / len).transpose();  // r × 3
        if (i >= nf) JtA.middleCols(3 * static_cast<Eigen::Index>(i - nf), 3) += g_u;
        if (j >= nf) JtA.middleCols(3 * static_cast<Eigen::Index>(j - nf), 3) -= g_u;
      }
    }
    const double sigma2 =
        res.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, row)) / 2.0;
    const Eigen::MatrixXd H_inv =
        (Jz.transpose() * Jz).ldlt().solve(Eigen::MatrixXd::Identity(r, r));
    return sigma2 * H_inv * (JtA * JtA.transpose()) * H_inv;
  }

 private:
  const EccentricModel& model_;
  const std::vector<Eigen::VectorXd>& q_;
  int nfixed_;
  std::vector<Eigen::Vector3d> measured_;  // fixed points first
  std::vector<double> target_;
};

}  // namespace

std::unique_ptr<EccentricityCriterion> MakePairCriterion(
    const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
    const std::vector<Eigen::Vector3d>& p_M, const std::vector<Eigen::Vector3d>& fixed_M) {
  return std::make_unique<PairCriterion>(model, q, p_M, fixed_M);
}

}  // namespace testbed::calib
