#include "calib/eccentricity.h"

#include "calib/ceres_summary.h"
#include "calib/eccentricity_criterion.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <ceres/ceres.h>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kErrors = 5;
constexpr int kPerJoint = 15;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Value and the three partials of one error in the given form.
void ErrorTerm(const double* x15, int k, double q, EccentricModel::Form form, double* e,
               double d[3]) {
  const double D = x15[k], p2 = x15[kErrors + k], p3 = x15[2 * kErrors + k];
  if (form == EccentricModel::Form::kAmplitudePhase) {
    const double s = std::sin(q + p3), c = std::cos(q + p3);
    *e = D + p2 * s;
    d[0] = 1.0;
    d[1] = s;
    d[2] = p2 * c;
  } else {
    const double s = std::sin(q), c = std::cos(q);
    *e = D + p2 * s + p3 * c;
    d[0] = 1.0;
    d[1] = s;
    d[2] = c;
  }
}

// The minimum-norm prior: w·x_k/s_k on the D and A (or a, b) entries.
class PriorCost : public ceres::SizedCostFunction<kPerJoint, kPerJoint> {
 public:
  PriorCost(const EccentricityOptions& o, EccentricModel::Form form) {
    for (int k = 0; k < kPerJoint; ++k) {
      const int error = k % kErrors;
      const bool phase = form == EccentricModel::Form::kAmplitudePhase && k >= 2 * kErrors;
      const double scale = error < 3 ? o.prior_scale_translation_m : o.prior_scale_rotation_rad;
      weight_[k] = phase ? 0.0 : o.prior_weight_m / scale;
    }
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int k = 0; k < kPerJoint; ++k) residuals[k] = weight_[k] * parameters[0][k];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int r = 0; r < kPerJoint; ++r) {
        for (int k = 0; k < kPerJoint; ++k)
          jacobians[0][r * kPerJoint + k] = r == k ? weight_[k] : 0.0;
      }
    }
    return true;
  }

 private:
  double weight_[kPerJoint];
};

// Scales of the 15n parameters (D, A or a, φ or b per error): the prior's.
Eigen::VectorXd ParameterScales(int n, const EccentricityOptions& o) {
  Eigen::VectorXd s(kPerJoint * n);
  for (int i = 0; i < s.size(); ++i) {
    s[i] = (i % kPerJoint) % kErrors < 3 ? o.prior_scale_translation_m : o.prior_scale_rotation_rad;
  }
  return s;
}

// The criterion's cost seen through x = B·z: one parameter block z of B's
// columns, then the criterion's nuisance block (if any) passed through.
class SubspaceCost : public ceres::CostFunction {
 public:
  SubspaceCost(std::unique_ptr<ceres::CostFunction> inner, Eigen::MatrixXd basis, int n,
               int num_nuisance)
      : inner_(std::move(inner)), basis_(std::move(basis)), n_(n), num_nuisance_(num_nuisance) {
    set_num_residuals(inner_->num_residuals());
    mutable_parameter_block_sizes()->push_back(static_cast<int>(basis_.cols()));
    if (num_nuisance_ > 0) mutable_parameter_block_sizes()->push_back(num_nuisance_);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Index r = basis_.cols();
    const Eigen::VectorXd x = basis_ * Eigen::Map<const Eigen::VectorXd>(parameters[0], r);
    std::vector<const double*> blocks;
    for (int j = 0; j < n_; ++j) blocks.push_back(x.data() + kPerJoint * j);
    if (num_nuisance_ > 0) blocks.push_back(parameters[1]);
    if (jacobians == nullptr) return inner_->Evaluate(blocks.data(), residuals, nullptr);
    const int m = num_residuals();
    std::vector<std::vector<double>> inner_J(
        static_cast<size_t>(n_), std::vector<double>(static_cast<size_t>(m) * kPerJoint));
    std::vector<double*> inner_jacobians;
    for (auto& b : inner_J) inner_jacobians.push_back(jacobians[0] != nullptr ? b.data() : nullptr);
    if (num_nuisance_ > 0) inner_jacobians.push_back(jacobians[1]);
    if (!inner_->Evaluate(blocks.data(), residuals, inner_jacobians.data())) return false;
    if (jacobians[0] == nullptr) return true;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jz(
        jacobians[0], m, r);
    Jz.setZero();
    for (int j = 0; j < n_; ++j) {
      Jz.noalias() +=
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kPerJoint, Eigen::RowMajor>>(
              inner_J[static_cast<size_t>(j)].data(), m, kPerJoint) *
          basis_.middleRows(kPerJoint * j, kPerJoint);
    }
    return true;
  }

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
  Eigen::MatrixXd basis_;
  int n_;
  int num_nuisance_;
};

ceres::Solver::Options SolverOptions(const EccentricityOptions& options) {
  return LevenbergMarquardtOptions(ceres::DENSE_NORMAL_CHOLESKY, options.max_iterations,
                                   options.function_tolerance, options.parameter_tolerance,
                                   options.gradient_tolerance);
}

// The minimum-norm prior seen through x = diag(s)·V·z with V orthonormal:
// w·x/s = w·V·z, whose norm is w·|z|, so the residuals w·z cost the same.
class SubspacePriorCost : public ceres::CostFunction {
 public:
  SubspacePriorCost(int size, double weight) : weight_(weight) {
    set_num_residuals(size);
    mutable_parameter_block_sizes()->push_back(size);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int r = num_residuals();
    for (int k = 0; k < r; ++k) residuals[k] = weight_ * parameters[0][k];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < r; ++i) {
        for (int k = 0; k < r; ++k) jacobians[0][i * r + k] = i == k ? weight_ : 0.0;
      }
    }
    return true;
  }

 private:
  double weight_;
};

// Fits z in x = basis·z (sine–cosine form): the observable combinations
// only, with the prior's weight on them (basis = diag(s)·V), and the
// criterion's nuisance parameters alongside.
void SolveInSubspace(const EccentricityCriterion& criterion, int n, const Eigen::MatrixXd& basis,
                     const EccentricityOptions& options, Eigen::VectorXd* z_out,
                     Eigen::VectorXd* nuisance, ceres::Solver::Summary* summary) {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(basis.cols());
  ceres::Problem problem;
  std::vector<double*> blocks = {z.data()};
  if (nuisance->size() > 0) blocks.push_back(nuisance->data());
  problem.AddResidualBlock(new SubspaceCost(criterion.Cost(EccentricModel::Form::kSineCosine),
                                            basis, n, criterion.num_nuisance()),
                           nullptr, blocks);
  if (options.prior_weight_m > 0.0 && basis.cols() > 0) {
    problem.AddResidualBlock(
        new SubspacePriorCost(static_cast<int>(basis.cols()), options.prior_weight_m), nullptr,
        z.data());
  }
  ceres::Solve(SolverOptions(options), &problem, summary);
  *z_out = z;
}

// The fitted z's statistically uncorrelated components (eigenvectors of its
// covariance under the criterion), kept only where they exceed k·σ: the
// rest are noise fitted as motion, and would make the model worse away from
// the readings.
Eigen::VectorXd KeepSignificant(const EccentricityCriterion& criterion,
                                const Eigen::MatrixXd& basis, const Eigen::VectorXd& z,
                                const Eigen::VectorXd& nuisance, double k, int* kept) {
  const Eigen::Index r = basis.cols();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      criterion.Covariance(basis, z, nuisance));
  const Eigen::VectorXd c = eig.eigenvectors().transpose() * z;
  Eigen::VectorXd c_kept = Eigen::VectorXd::Zero(r);
  *kept = 0;
  for (Eigen::Index i = 0; i < r; ++i) {
    if (std::abs(c[i]) > k * std::sqrt(std::max(0.0, eig.eigenvalues()[i]))) {
      c_kept[i] = c[i];
      ++*kept;
    }
  }
  return eig.eigenvectors() * c_kept;
}

void Solve(const EccentricityCriterion& criterion, int n, EccentricModel::Form form,
           const EccentricityOptions& options, Eigen::VectorXd* x, Eigen::VectorXd* nuisance,
           ceres::Solver::Summary* summary) {
  ceres::Problem problem;
  std::vector<double*> blocks;
  for (int j = 0; j < n; ++j) blocks.push_back(x->data() + kPerJoint * j);
  std::vector<double*> all = blocks;
  if (nuisance->size() > 0) all.push_back(nuisance->data());
  problem.AddResidualBlock(criterion.Cost(form).release(), nullptr, all);
  if (options.prior_weight_m > 0.0) {
    for (double* b : blocks) problem.AddResidualBlock(new PriorCost(options, form), nullptr, b);
  }
  ceres::Solve(SolverOptions(options), &problem, summary);
}

// (D, a, b) → (D, A, φ) in place: a·sin q + b·cos q = A·sin(q + φ) with
// A = |(a, b)|, φ = atan2(b, a).
void SineCosineToAmplitudePhase(int n, Eigen::VectorXd* x) {
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < kErrors; ++k) {
      double& a = (*x)[kPerJoint * j + kErrors + k];
      double& b = (*x)[kPerJoint * j + 2 * kErrors + k];
      const double A = std::hypot(a, b), phi = std::atan2(b, a);
      a = A;
      b = phi;
    }
  }
}

}  // namespace

EccentricityParameters EccentricityParameters::Zero(int num_joints) {
  return {Eigen::MatrixXd::Zero(num_joints, kErrors), Eigen::MatrixXd::Zero(num_joints, kErrors),
          Eigen::MatrixXd::Zero(num_joints, kErrors)};
}

Eigen::VectorXd EccentricityParameters::ToVector() const {
  const int n = num_joints();
  Eigen::VectorXd x(kPerJoint * n);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < kErrors; ++k) {
      x[kPerJoint * j + k] = D(j, k);
      x[kPerJoint * j + kErrors + k] = A(j, k);
      x[kPerJoint * j + 2 * kErrors + k] = phi(j, k);
    }
  }
  return x;
}

EccentricityParameters EccentricityParameters::FromVector(const Eigen::VectorXd& x,
                                                          int num_joints) {
  if (x.size() != kPerJoint * num_joints) {
    throw std::invalid_argument("eccentricity vector of size " + std::to_string(x.size()) +
                                " for " + std::to_string(num_joints) +
                                " joints (expected 15 per joint)");
  }
  EccentricityParameters p = Zero(num_joints);
  for (int j = 0; j < num_joints; ++j) {
    for (int k = 0; k < kErrors; ++k) {
      p.D(j, k) = x[kPerJoint * j + k];
      p.A(j, k) = x[kPerJoint * j + kErrors + k];
      p.phi(j, k) = x[kPerJoint * j + 2 * kErrors + k];
    }
  }
  return p;
}

double EccentricityParameters::Evaluate(int joint, int error, double q) const {
  return D(joint, error) + A(joint, error) * std::sin(q + phi(joint, error));
}

void EccentricityParameters::Normalise() {
  for (int j = 0; j < num_joints(); ++j) {
    for (int k = 0; k < kErrors; ++k) {
      double& a = A(j, k);
      double& f = phi(j, k);
      f = std::remainder(f, 2.0 * kPi);  // (−π, π]
      if (f > kPi / 2) {
        f -= kPi;
        a = -a;
      } else if (f <= -kPi / 2) {
        f += kPi;
        a = -a;
      }
    }
  }
}

EccentricModel::EccentricModel(models::KinematicChain chain, const Eigen::Vector3d& reflector_F)
    : chain_(std::move(chain)), reflector_F_(reflector_F) {}

Eigen::Vector3d EccentricModel::Point(const Eigen::VectorXd& q, const Eigen::VectorXd& x, Form form,
                                      Eigen::Matrix<double, 3, Eigen::Dynamic>* J) const {
  const int n = chain_.num_joints();
  // Forward pass: T_pre[i] = frame in which E_i acts; E_i; the point.
  std::vector<Eigen::Isometry3d> T_pre(static_cast<size_t>(n));
  std::vector<double> e(static_cast<size_t>(kErrors * n));
  std::vector<double> de(static_cast<size_t>(3 * kErrors * n));
  Eigen::Isometry3d T = chain_.X_WB();
  for (int i = 0; i < n; ++i) {
    T = T * chain_.before_joint(i);
    T_pre[static_cast<size_t>(i)] = T;
    const double* xi = x.data() + kPerJoint * i;
    for (int k = 0; k < kErrors; ++k) {
      ErrorTerm(xi, k, q[i], form, &e[static_cast<size_t>(kErrors * i + k)],
                &de[static_cast<size_t>(3 * (kErrors * i + k))]);
    }
    const double* ei = &e[static_cast<size_t>(kErrors * i)];
    Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
    E.translation() = Eigen::Vector3d(ei[0], ei[1], ei[2]);
    E.linear() = (Eigen::AngleAxisd(ei[3], Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(ei[4], Eigen::Vector3d::UnitY()))
                     .toRotationMatrix();
    T = T * E * models::RotZ(q[i] + chain_.theta_offset(i)) * chain_.after_joint(i);
  }
  const Eigen::Vector3d p = T * (chain_.X_NT() * reflector_F_);
  if (J == nullptr) return p;
  J->setZero(3, kPerJoint * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d& Tp = T_pre[static_cast<size_t>(i)];
    const double* ei = &e[static_cast<size_t>(kErrors * i)];
    const Eigen::Matrix3d Rx =
        Eigen::AngleAxisd(ei[3], Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d Ry =
        Eigen::AngleAxisd(ei[4], Eigen::Vector3d::UnitY()).toRotationMatrix();
    // v = E·w = Tp⁻¹·p; w = E⁻¹·v.
    const Eigen::Vector3d v = Tp.inverse() * p;
    const Eigen::Vector3d w = (Rx * Ry).transpose() * (v - Eigen::Vector3d(ei[0], ei[1], ei[2]));
    Eigen::Matrix<double, 3, kErrors> dp_de;
    dp_de.leftCols<3>() = Tp.linear();
    dp_de.col(3) = Tp.linear() * (Rx * Skew(Eigen::Vector3d::UnitX()) * Ry * w);
    dp_de.col(4) = Tp.linear() * (Rx * Ry * Skew(Eigen::Vector3d::UnitY()) * w);
    for (int k = 0; k < kErrors; ++k) {
      const double* d = &de[static_cast<size_t>(3 * (kErrors * i + k))];
      J->col(kPerJoint * i + k) = dp_de.col(k) * d[0];
      J->col(kPerJoint * i + kErrors + k) = dp_de.col(k) * d[1];
      J->col(kPerJoint * i + 2 * kErrors + k) = dp_de.col(k) * d[2];
    }
  }
  return p;
}

bool EccentricityOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be at least 1";
    return false;
  }
  if (!(prior_weight_m >= 0) || !(prior_scale_translation_m > 0) ||
      !(prior_scale_rotation_rad > 0)) {
    *why = "prior_weight_m must be ≥ 0 and the prior scales positive";
    return false;
  }
  if (!(function_tolerance > 0) || !(parameter_tolerance > 0) || !(gradient_tolerance > 0)) {
    *why = "tolerances must be positive";
    return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> EccentricModelPoints(const EccentricModel& model,
                                                  const std::vector<Eigen::VectorXd>& q,
                                                  const EccentricityParameters& p) {
  const Eigen::VectorXd x = p.ToVector();
  std::vector<Eigen::Vector3d> out;
  out.reserve(q.size());
  for (const Eigen::VectorXd& qk : q)
    out.push_back(model.Point(qk, x, EccentricModel::Form::kAmplitudePhase, nullptr));
  return out;
}

EccentricityResult IdentifyEccentricity(const EccentricModel& model,
                                        const std::vector<Eigen::VectorXd>& q,
                                        const std::vector<Eigen::Vector3d>& p_M,
                                        const std::vector<Eigen::Vector3d>& fixed_M,
                                        const EccentricityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("eccentricity options: " + why);
  const int n = model.chain().num_joints();
  if (q.size() != p_M.size()) {
    throw std::invalid_argument("eccentricity: " + std::to_string(q.size()) +
                                " configurations and " + std::to_string(p_M.size()) + " readings");
  }
  const long N = static_cast<long>(q.size() + fixed_M.size());
  if (N * (N - 1) / 2 < kPerJoint * n) {
    throw std::invalid_argument("eccentricity: " + std::to_string(N) + " points give " +
                                std::to_string(N * (N - 1) / 2) + " distances, fewer than the " +
                                std::to_string(kPerJoint * n) + " parameters");
  }
  for (const Eigen::VectorXd& qk : q) {
    if (qk.size() != n)
      throw std::invalid_argument("eccentricity: a configuration has the wrong size");
  }
  EccentricityResult result;
  result.before = PairwiseDistanceErrors(p_M, ModelPoints(model.chain(), q, model.reflector_F()));
  const std::unique_ptr<EccentricityCriterion> criterion =
      options.criterion == EccentricityOptions::Criterion::kPoints
          ? MakePointCriterion(model, q, p_M, fixed_M)
          : MakePairCriterion(model, q, p_M, fixed_M);
  result.criterion = options.criterion == EccentricityOptions::Criterion::kPoints
                         ? "point residuals, frame estimated alongside"
                         : "eq. 18 pair distances";
  result.num_residuals = criterion->Cost(EccentricModel::Form::kSineCosine)->num_residuals();
  // What the readings can see, at X = 0 in the linear form.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kPerJoint * n);
  Eigen::VectorXd nuisance = Eigen::VectorXd::Zero(criterion->num_nuisance());
  const Eigen::VectorXd scales = ParameterScales(n, options);
  result.observability =
      AnalyseObservability(criterion->ScaledGram(scales), scales, options.observability);
  ceres::Solver::Summary summary;
  if (options.observable_only && result.observability.rank == 0) {
    // Nothing the readings can see: the circle point model stands as it is.
    result.solver.termination = Termination::kConverged;
    result.solver.message = "no observable combination to fit";
  } else if (options.observable_only) {
    const Eigen::MatrixXd basis = result.observability.ObservableBasis();
    Eigen::VectorXd z;
    SolveInSubspace(*criterion, n, basis, options, &z, &nuisance, &summary);
    result.initial_cost = summary.initial_cost;
    result.solver = FromCeres(summary);
    result.significant_components = static_cast<int>(z.size());
    if (options.significance_sigma > 0.0) {
      z = KeepSignificant(*criterion, basis, z, nuisance, options.significance_sigma,
                          &result.significant_components);
    }
    x = basis * z;
    SineCosineToAmplitudePhase(n, &x);
  } else {
    bool first = true;
    if (options.sine_cosine_start) {
      Solve(*criterion, n, EccentricModel::Form::kSineCosine, options, &x, &nuisance, &summary);
      result.initial_cost = summary.initial_cost;
      result.solver.iterations += static_cast<int>(summary.iterations.size());
      first = false;
      SineCosineToAmplitudePhase(n, &x);
    }
    Solve(*criterion, n, EccentricModel::Form::kAmplitudePhase, options, &x, &nuisance, &summary);
    if (first) result.initial_cost = summary.initial_cost;
    const int earlier_iterations = result.solver.iterations;
    result.solver = FromCeres(summary);
    result.solver.iterations += earlier_iterations;
  }
  result.final_cost = summary.final_cost;
  result.parameters = EccentricityParameters::FromVector(x, n);
  result.parameters.Normalise();
  result.after = PairwiseDistanceErrors(p_M, EccentricModelPoints(model, q, result.parameters));
  if (options.refit_frame) {
    result.frame_correction =
        FitFrameFromPoints(EccentricModelPoints(model, q, result.parameters), p_M);
  }
  return result;
}

EccentricModel WithFrameCorrection(const EccentricModel& model, const EccentricityResult& result) {
  models::KinematicChain chain = model.chain();
  chain.set_base(result.frame_correction * chain.X_WB());
  return EccentricModel(std::move(chain), model.reflector_F());
}

std::vector<std::string> EccentricityParameterNames(int num_joints, EccentricModel::Form form) {
  static const char* const errors[kErrors] = {"dx", "dy", "dz", "ex", "ey"};
  static const char* const amplitude_phase[3] = {"D", "A", "phi"};
  static const char* const sine_cosine[3] = {"D", "a", "b"};
  const char* const* kinds =
      form == EccentricModel::Form::kAmplitudePhase ? amplitude_phase : sine_cosine;
  std::vector<std::string> out;
  for (int j = 0; j < num_joints; ++j) {
    for (int kind = 0; kind < 3; ++kind) {
      for (int k = 0; k < kErrors; ++k) {
        char name[32];
        std::snprintf(name, sizeof(name), "j%d.%s.%s", j + 1, kinds[kind], errors[k]);
        out.push_back(name);
      }
    }
  }
  return out;
}

std::string EccentricityResult::FullReport() const {
  char buf[768];
  std::snprintf(
      buf, sizeof(buf),
      "eccentricity LM: %s after %d iterations (%s); %ld residuals (%s); %d of %d combinations "
      "observable (scaled condition number %.3g, of the identified %.3g); cost %.6g -> %.6g m^2; "
      "distance error avg %.4f -> %.4f mm, max %.4f -> %.4f mm",
      solver.converged() ? "converged" : "NOT converged", solver.iterations, solver.message.c_str(),
      num_residuals, criterion.c_str(), observability.rank, observability.num_parameters(),
      observability.condition_number(), observability.identified_condition_number(), initial_cost,
      final_cost, before.average_m * 1e3, after.average_m * 1e3, before.max_m * 1e3,
      after.max_m * 1e3);
  return buf;
}

}  // namespace testbed::calib
