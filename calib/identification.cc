#include "calib/identification.h"

#include "calib/ceres_summary.h"

#include <memory>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <ceres/covariance.h>

namespace testbed::calib {
namespace {

// Whitened residuals of one pose: Lᵀ(p_model − p_measured) per reading, with
// Σ⁻¹ = L Lᵀ, and the model's analytic Jacobian (seed 001's T1·Ḣ·T2).
class PoseCost : public ceres::CostFunction {
 public:
  PoseCost(const GeometricModel& model, const PoseMeasurement& measurement)
      : model_(model), measurement_(measurement) {
    for (const Eigen::Matrix3d& cov : measurement.covariance_T) {
      whiten_.push_back(Eigen::Matrix3d(cov.inverse().llt().matrixL().transpose()));
    }
    set_num_residuals(3 * static_cast<int>(measurement.reflectors.size()));
    mutable_parameter_block_sizes()->push_back(model.num_parameters());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> pi(parameters[0], model_.num_parameters());
    Eigen::VectorXd p;
    Eigen::MatrixXd J;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      model_.PointsAndJacobian(measurement_.q, pi, &p, &J, &measurement_.tau_Nm);
    } else {
      model_.Points(measurement_.q, pi, &p, &measurement_.tau_Nm);
    }
    const int P = model_.num_parameters();
    for (size_t r = 0; r < measurement_.reflectors.size(); ++r) {
      const int k = measurement_.reflectors[r];
      Eigen::Map<Eigen::Vector3d>(residuals + 3 * r) =
          whiten_[r] * (p.segment<3>(3 * k) - measurement_.p_T[r]);
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jr(
            jacobians[0] + 3 * r * static_cast<size_t>(P), 3, P);
        Jr = whiten_[r] * J.middleRows(3 * k, 3);
      }
    }
    return true;
  }

 private:
  const GeometricModel& model_;
  const PoseMeasurement& measurement_;
  std::vector<Eigen::Matrix3d> whiten_;
};

int CountReadings(const std::vector<PoseMeasurement>& measurements) {
  int n = 0;
  for (const PoseMeasurement& m : measurements) n += static_cast<int>(m.reflectors.size());
  return n;
}

}  // namespace

bool IdentificationOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  if (huber_threshold_sigma < 0) {
    *why = "huber_threshold_sigma must be >= 0";
    return false;
  }
  return true;
}

std::string IdentificationResult::FullReport() const {
  std::ostringstream os;
  os << "identification: " << solver.Brief() << ", cost " << final_cost << " over " << num_residuals
     << " residuals";
  return os.str();
}

IdentificationResult Identify(const GeometricModel& model,
                              const std::vector<PoseMeasurement>& measurements,
                              const Eigen::VectorXd& pi0, const IdentificationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("identification: " + why);
  const int readings = CountReadings(measurements);
  if (3 * readings < model.num_parameters()) {
    throw std::invalid_argument("too few measurements: " + std::to_string(readings) +
                                " readings (" + std::to_string(3 * readings) + " equations) for " +
                                std::to_string(model.num_parameters()) + " parameters");
  }
  IdentificationResult result;
  result.pi = pi0;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (const PoseMeasurement& m : measurements) {
    if (m.reflectors.empty()) continue;
    ceres::LossFunction* loss = options.huber_threshold_sigma > 0
                                    ? new ceres::HuberLoss(options.huber_threshold_sigma)
                                    : nullptr;
    problem.AddResidualBlock(new PoseCost(model, m), loss, result.pi.data());
  }
  const ceres::Solver::Options solver =
      LevenbergMarquardtOptions(ceres::DENSE_QR, options.max_iterations, options.function_tolerance,
                                options.parameter_tolerance, options.gradient_tolerance);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.solver = FromCeres(summary);
  result.final_cost = summary.final_cost;
  result.num_residuals = summary.num_residuals;
  if (!result.solver.converged()) return result;

  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {result.pi.data(), result.pi.data()}};
  if (!covariance.Compute(blocks, &problem)) {
    result.solver.termination = Termination::kFailure;
    result.solver.message = "covariance could not be computed (rank-deficient Jacobian)";
    return result;
  }
  result.covariance.resize(model.num_parameters(), model.num_parameters());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cov(
      model.num_parameters(), model.num_parameters());
  covariance.GetCovarianceBlock(result.pi.data(), result.pi.data(), cov.data());
  result.covariance = cov;
  return result;
}

Eigen::MatrixXd FisherInformation(const GeometricModel& model,
                                  const std::vector<PoseMeasurement>& measurements,
                                  const Eigen::VectorXd& pi) {
  const int P = model.num_parameters();
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(P, P);
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (const PoseMeasurement& m : measurements) {
    model.PointsAndJacobian(m.q, pi, &p, &J, &m.tau_Nm);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      const Eigen::MatrixXd Jk = J.middleRows(3 * m.reflectors[r], 3);
      F.noalias() += Jk.transpose() * m.covariance_T[r].inverse() * Jk;
    }
  }
  return F;
}

double ScaledConditionNumber(const GeometricModel& model,
                             const std::vector<PoseMeasurement>& measurements,
                             const Eigen::VectorXd& pi) {
  const Eigen::Index readings = CountReadings(measurements);
  Eigen::MatrixXd stacked(3 * readings, model.num_parameters());
  Eigen::Index row = 0;
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (const PoseMeasurement& m : measurements) {
    model.PointsAndJacobian(m.q, pi, &p, &J, &m.tau_Nm);
    for (const int k : m.reflectors) {
      stacked.middleRows(row, 3) = J.middleRows(3 * k, 3);
      row += 3;
    }
  }
  const Eigen::VectorXd norms = stacked.colwise().norm().transpose();
  const Eigen::MatrixXd scaled = stacked * norms.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
  return svd.singularValues()(0) / svd.singularValues().tail(1)(0);
}

double PredictedPositionRms(const GeometricModel& model, const Eigen::VectorXd& pi,
                            const Eigen::MatrixXd& covariance,
                            const std::vector<PoseMeasurement>& poses) {
  double sum = 0.0;
  int n = 0;
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (const PoseMeasurement& m : poses) {
    model.PointsAndJacobian(m.q, pi, &p, &J, &m.tau_Nm);
    for (const int k : m.reflectors) {
      const Eigen::MatrixXd Jk = J.middleRows(3 * k, 3);
      sum += (Jk * covariance * Jk.transpose()).trace();
      ++n;
    }
  }
  if (n == 0) throw std::invalid_argument("PredictedPositionRms: no reflector readings");
  return std::sqrt(sum / n);
}

Eigen::Isometry3d RegisterBase(const GeometricModel& model,
                               const std::vector<PoseMeasurement>& measurements) {
  // Nominal points in the base frame (X_TB0 = I, pi = 0) against readings.
  GeometricModel base_frame = model;
  base_frame.set_X_TB0(Eigen::Isometry3d::Identity());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.num_parameters());
  std::vector<Eigen::Vector3d> a, b;
  Eigen::VectorXd p;
  for (const PoseMeasurement& m : measurements) {
    base_frame.Points(m.q, zero, &p);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      a.push_back(p.segment<3>(3 * m.reflectors[r]));
      b.push_back(m.p_T[r]);
    }
  }
  if (a.size() < 3) throw std::invalid_argument("registration needs at least 3 readings");
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    ca += a[i];
    cb += b[i];
  }
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += (a[i] - ca) * (b[i] - cb).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  X.translation() = cb - X.linear() * ca;
  return X;
}

}  // namespace testbed::calib
