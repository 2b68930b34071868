#pragma once
// Least-squares identification of a GeometricModel's parameters from tracker
// measurements with Ceres (Levenberg–Marquardt, the model's analytic
// Jacobian, optional Huber loss), parameter covariance from
// ceres::Covariance, and the Cramér–Rao bound for comparison.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/geometric_model.h"
#include "calib/measurement.h"
#include "calib/solver_summary.h"

namespace testbed::calib {

struct IdentificationOptions {
  int max_iterations = 100;
  /// Huber loss threshold on whitened residuals (σ units); 0 disables it.
  double huber_threshold_sigma = 0.0;
  double function_tolerance = 1e-14;
  double parameter_tolerance = 1e-14;
  double gradient_tolerance = 1e-16;

  bool IsValid(std::string* why) const;
};

struct IdentificationResult {
  /// Converged only if Ceres met a tolerance and the covariance could be
  /// computed (a rank-deficient Jacobian is a failure).
  SolverSummary solver;
  Eigen::VectorXd pi;          ///< estimated parameter deviations
  Eigen::MatrixXd covariance;  ///< from ceres::Covariance (m², rad², m·rad)
  double final_cost = 0.0;     ///< ½ Σ whitened residual²
  int num_residuals = 0;
  std::string FullReport() const;
};

/// Identifies `model`'s free parameters from `measurements`, starting at
/// `pi0`. Never throws for non-convergence: `solver` says
/// say what happened. Throws std::invalid_argument for too few readings
/// (fewer scalar readings than parameters) or bad options.
IdentificationResult Identify(const GeometricModel& model,
                              const std::vector<PoseMeasurement>& measurements,
                              const Eigen::VectorXd& pi0, const IdentificationOptions& options);

/// Fisher information Σ_i J_iᵀ Σ_i⁻¹ J_i at `pi`; its inverse is the
/// Cramér–Rao bound of any unbiased estimator.
Eigen::MatrixXd FisherInformation(const GeometricModel& model,
                                  const std::vector<PoseMeasurement>& measurements,
                                  const Eigen::VectorXd& pi);

/// Condition number of the identification Jacobian stacked over every
/// reading of `measurements` at `pi`, its columns scaled to unit norm (so
/// that metres and radians compare): σ_max / σ_min, the design's sensitivity
/// to noise; infinite (or huge) when a parameter is not identifiable.
double ScaledConditionNumber(const GeometricModel& model,
                             const std::vector<PoseMeasurement>& measurements,
                             const Eigen::VectorXd& pi);

/// Predicted accuracy of an identified model at other poses: the RMS, over
/// every reflector of every configuration in `poses`, of the position error
/// that the parameter covariance propagates to (first order,
/// sqrt(mean_k trace(J_k Σ J_kᵀ))). Depends on the estimate's covariance and
/// the poses only, never on the truth, so designs can be compared on it
/// without the spread of one random draw (only `q` and `reflectors` of
/// `poses` are used).
double PredictedPositionRms(const GeometricModel& model, const Eigen::VectorXd& pi,
                            const Eigen::MatrixXd& covariance,
                            const std::vector<PoseMeasurement>& poses);

/// Registration: the base transform (tracker → base) that best maps the
/// nominal model's reflector positions onto the readings (Horn/Kabsch on all
/// readings), used as the starting guess X_TB0.
Eigen::Isometry3d RegisterBase(const GeometricModel& model,
                               const std::vector<PoseMeasurement>& measurements);

}  // namespace testbed::calib
