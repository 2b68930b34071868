// One residual per reading: p_M − X_M'M·m(q, X), the frame correction X_M'M
// (6 parameters) estimated alongside. For independent point noise this is
// the maximum-likelihood form of what eq. 18 compares; its cost and memory
// are linear in the readings (eq. 18 is quadratic).

#include <algorithm>
#include <cmath>

#include <ceres/rotation.h>

#include "calib/eccentricity_criterion.h"

namespace testbed::calib {
namespace {

constexpr int kPerJoint = 15;
constexpr int kFrame = 6;  // rotation vector ω, then translation t

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// SO(3)'s right Jacobian: Exp(ω + δ) ≈ Exp(ω)·Exp(J_r(ω)·δ).
Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  const Eigen::Matrix3d W = Skew(w);
  if (t2 < 1e-12) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 6.0;
  const double t = std::sqrt(t2);
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(t)) / t2 * W +
         (t - std::sin(t)) / (t2 * t) * W * W;
}

// What the residuals compare, shared by the criterion and its costs.
struct PointData {
  const EccentricModel& model;
  const std::vector<Eigen::VectorXd>& q;
  const std::vector<Eigen::Vector3d>& p;
  const std::vector<Eigen::Vector3d>& fixed;
  Eigen::Vector3d centre;  ///< the readings' centroid
};

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) c += p;
  return c / static_cast<double>(std::max<size_t>(1, points.size()));
}

// Residuals: fixed points first (their model position is the measured one),
// then the readings; blocks: n × 15 (X), then the frame (ω, t). The frame
// rotates about `centre` (the readings' centroid) so that rotation and
// translation are nearly uncorrelated.
class PointResidualCost : public ceres::CostFunction {
 public:
  PointResidualCost(const PointData& data, EccentricModel::Form form) : d_(data), form_(form) {
    set_num_residuals(static_cast<int>(3 * (d_.p.size() + d_.fixed.size())));
    for (int j = 0; j < d_.model.chain().num_joints(); ++j)
      mutable_parameter_block_sizes()->push_back(kPerJoint);
    mutable_parameter_block_sizes()->push_back(kFrame);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = d_.model.chain().num_joints();
    const Eigen::VectorXd x = GatherJointBlocks(parameters, n);
    const Eigen::Map<const Eigen::Vector3d> w(parameters[n]), t(parameters[n] + 3);
    Eigen::Matrix3d R;
    ceres::AngleAxisToRotationMatrix(w.data(), R.data());  // column-major, as Eigen's
    const bool want_J = jacobians != nullptr;
    const Eigen::Matrix3d Jr = want_J ? RightJacobian(w) : Eigen::Matrix3d::Identity();
    Eigen::Matrix<double, 3, Eigen::Dynamic> J_m(3, kPerJoint * n);
    const size_t nf = d_.fixed.size(), N = nf + d_.p.size();
    for (size_t i = 0; i < N; ++i) {
      const bool fixed = i < nf;
      const bool need_J_m = want_J && !fixed;
      const Eigen::Vector3d m =
          fixed ? d_.fixed[i] : d_.model.Point(d_.q[i - nf], x, form_, need_J_m ? &J_m : nullptr);
      const Eigen::Vector3d v = m - d_.centre;
      const Eigen::Vector3d measured = fixed ? d_.fixed[i] : d_.p[i - nf];
      Eigen::Map<Eigen::Vector3d>(residuals + 3 * i) = measured - (R * v + d_.centre + t);
      if (!want_J) continue;
      for (int b = 0; b < n; ++b) {
        if (jacobians[b] == nullptr) continue;
        Eigen::Map<Eigen::Matrix<double, 3, kPerJoint, Eigen::RowMajor>> Jb(jacobians[b] +
                                                                            3 * i * kPerJoint);
        if (fixed) {
          Jb.setZero();
        } else {
          Jb.noalias() = -R * J_m.middleCols<kPerJoint>(kPerJoint * b);
        }
      }
      if (jacobians[n] != nullptr) {
        Eigen::Map<Eigen::Matrix<double, 3, kFrame, Eigen::RowMajor>> Jf(jacobians[n] +
                                                                         3 * i * kFrame);
        Jf.leftCols<3>() = R * Skew(v) * Jr;  // −∂(R·v)/∂ω
        Jf.rightCols<3>() = -Eigen::Matrix3d::Identity();
      }
    }
    return true;
  }

 private:
  PointData d_;
  EccentricModel::Form form_;
};

class PointCriterion : public EccentricityCriterion {
 public:
  PointCriterion(const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
                 const std::vector<Eigen::Vector3d>& p_M,
                 const std::vector<Eigen::Vector3d>& fixed_M)
      : d_{model, q, p_M, fixed_M, Centroid(p_M)} {}

  int num_nuisance() const override { return kFrame; }

  std::unique_ptr<ceres::CostFunction> Cost(EccentricModel::Form form) const override {
    return std::make_unique<PointResidualCost>(d_, form);
  }

  Eigen::MatrixXd ScaledGram(const Eigen::VectorXd& scales) const override {
    const Eigen::Index nx = scales.size();
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(nx), frame = Eigen::VectorXd::Zero(kFrame);
    Eigen::MatrixXd J =
        FullJacobian(*Cost(EccentricModel::Form::kSineCosine), CriterionBlocks(x, frame));
    J.leftCols(nx) *= scales.asDiagonal();
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(J.cols(), J.cols());
    G.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
    G = G.selfadjointView<Eigen::Lower>();
    // Eliminate the frame: G_xx − G_xf·G_ff⁻¹·G_fx.
    const Eigen::MatrixXd G_xf = G.topRightCorner(nx, kFrame);
    return G.topLeftCorner(nx, nx) -
           G_xf * G.bottomRightCorner(kFrame, kFrame).ldlt().solve(G_xf.transpose());
  }

  // Linearised least squares with independent point noise: Cov = σ²·(AᵀA)⁻¹
  // over A = [J·basis, J_frame], σ² = RSS / (residuals − parameters); the
  // block of z.
  Eigen::MatrixXd Covariance(const Eigen::MatrixXd& basis, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& frame) const override {
    const Eigen::Index r = basis.cols(), nx = basis.rows();
    const Eigen::VectorXd x = basis * z;
    Eigen::VectorXd res;
    const Eigen::MatrixXd J =
        FullJacobian(*Cost(EccentricModel::Form::kSineCosine), CriterionBlocks(x, frame), &res);
    Eigen::MatrixXd A(J.rows(), r + kFrame);
    A.leftCols(r).noalias() = J.leftCols(nx) * basis;
    A.rightCols(kFrame) = J.rightCols(kFrame);
    const double dof = std::max<double>(1.0, static_cast<double>(J.rows() - r - kFrame));
    const double sigma2 = res.squaredNorm() / dof;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(r + kFrame, r + kFrame);
    H.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
    H = H.selfadjointView<Eigen::Lower>();
    const Eigen::MatrixXd H_inv = H.ldlt().solve(Eigen::MatrixXd::Identity(r + kFrame, r + kFrame));
    return sigma2 * H_inv.topLeftCorner(r, r);
  }

 private:
  PointData d_;
};

}  // namespace

std::unique_ptr<EccentricityCriterion> MakePointCriterion(
    const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
    const std::vector<Eigen::Vector3d>& p_M, const std::vector<Eigen::Vector3d>& fixed_M) {
  return std::make_unique<PointCriterion>(model, q, p_M, fixed_M);
}

}  // namespace testbed::calib
