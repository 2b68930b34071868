#pragma once
// The two ways of comparing tracker readings with the eccentric model
// (calib/eccentricity.h), behind one interface so that the fit, the
// observability analysis and the significance test are written once:
//
// - points (the default): one residual per reading, p_M − X_M'M·m(q, X),
//   with the 6-parameter tracker-frame correction X_M'M estimated alongside.
//   For independent point noise this is the maximum-likelihood criterion;
//   its cost is linear in the number of readings.
// - pairs: seed 002's eq. 18, |u_ij^LT| − |u_ij^model| over every pair of
//   readings (N² residuals, blind to the frame by construction), kept as the
//   seed's reference.
//
// Both take eq. 18's fixed points (the circle centres): points whose model
// position is their measured one, so that they pin the model's frame.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>

#include "calib/eccentricity.h"

namespace testbed::calib {

class EccentricityCriterion {
 public:
  virtual ~EccentricityCriterion() = default;

  /// Parameters besides the 15n of X, in one trailing Ceres block (the
  /// points criterion's frame correction: 6; the pairs criterion: 0).
  virtual int num_nuisance() const = 0;
  /// The residuals as one Ceres cost: n blocks of 15 (X in `form`), then the
  /// nuisance block if there is one. The criterion outlives the cost.
  virtual std::unique_ptr<ceres::CostFunction> Cost(EccentricModel::Form form) const = 0;
  /// The information about X (sine–cosine form) at X = 0, nuisance at 0:
  /// G = (J·S)ᵀ(J·S) with S = diag(scales), the nuisance eliminated (Schur
  /// complement), i.e. what the readings say about X whatever the nuisance.
  virtual Eigen::MatrixXd ScaledGram(const Eigen::VectorXd& scales) const = 0;
  /// Covariance of z (x = basis·z, sine–cosine form) at the fit (z,
  /// nuisance) for independent point noise of the size the residuals show.
  virtual Eigen::MatrixXd Covariance(const Eigen::MatrixXd& basis, const Eigen::VectorXd& z,
                                     const Eigen::VectorXd& nuisance) const = 0;
};

/// One residual per reading and per fixed point, with the frame correction
/// (rotation vector about the readings' centroid, then translation).
std::unique_ptr<EccentricityCriterion> MakePointCriterion(
    const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
    const std::vector<Eigen::Vector3d>& p_M, const std::vector<Eigen::Vector3d>& fixed_M);

/// Seed 002's eq. 18 over every pair of [fixed points, readings].
std::unique_ptr<EccentricityCriterion> MakePairCriterion(
    const EccentricModel& model, const std::vector<Eigen::VectorXd>& q,
    const std::vector<Eigen::Vector3d>& p_M, const std::vector<Eigen::Vector3d>& fixed_M);

/// Evaluates `cost` at the given blocks with its full Jacobian (rows =
/// residuals, columns = the blocks' parameters in order); `residuals` may be
/// null.
Eigen::MatrixXd FullJacobian(const ceres::CostFunction& cost,
                             const std::vector<const double*>& blocks,
                             Eigen::VectorXd* residuals = nullptr);

/// X from Ceres' n parameter blocks of 15 (the inverse of CriterionBlocks).
Eigen::VectorXd GatherJointBlocks(double const* const* parameters, int n);

/// The blocks of X (n × 15) followed by the nuisance block, if any.
std::vector<const double*> CriterionBlocks(const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& nuisance);

}  // namespace testbed::calib
