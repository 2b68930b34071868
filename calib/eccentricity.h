#pragma once
// Eccentricity identification of seed 002 §6: on top of the circle point
// kinematics, each joint's five motion errors δx, δy, δz, εx, εy are modelled
// as D + A·sin(θ + φ) (eqs. 12–17, T = 2π) and acting as the error matrix of
// eq. 10–11 in the joint's frame; the 90-parameter vector X (D, A, φ for five
// errors on six joints) is found by Ceres Levenberg–Marquardt, with the
// centres of circles 1, 3 and 5 as fixed points that the error matrices do
// not move. The objective is one residual per reading with the tracker frame
// estimated alongside (linear in the readings), or the seed's eq. 18 (all
// point pairs, tracker distance − model distance; quadratic); eq. 18 over
// all pairs is always the reported score. Only tracker readings, encoder
// angles and the circle-point model go in.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/circle_point.h"
#include "calib/observability.h"
#include "calib/solver_summary.h"
#include "models/kinematics/kinematic_chain.h"

namespace testbed::calib {

/// X in matrix form: row = joint, column = error (δx, δy, δz, εx, εy); D and
/// A in m (δ) or rad (ε), φ in rad.
struct EccentricityParameters {
  Eigen::MatrixXd D, A, phi;

  static EccentricityParameters Zero(int num_joints);
  int num_joints() const { return static_cast<int>(D.rows()); }
  /// The seed's ordering: per joint Dδx…Dεy, Aδx…Aεy, φδx…φεy (15 per joint).
  Eigen::VectorXd ToVector() const;
  static EccentricityParameters FromVector(const Eigen::VectorXd& x, int num_joints);
  /// D + A·sin(q + φ) of joint `joint`'s error `error` at joint angle q.
  double Evaluate(int joint, int error, double q) const;
  /// Rewrites every (A, φ) as the equivalent pair with φ in (−π/2, π/2]
  /// (A may then be negative, as in the seed's Tables 6–7).
  void Normalise();
};

/// The eccentric kinematic model: A_j = before_j · E_j(q_j) · Rz(q_j + θ0_j) ·
/// after_j with E_j = T(δ)·Rx(εx)·Ry(εy) (seed 002 eq. 10 without the
/// rotation), evaluated at the encoder angle q_j.
class EccentricModel {
 public:
  /// `chain` has its base in the measurement frame M; `reflector_F` is the
  /// reflector in the flange frame.
  EccentricModel(models::KinematicChain chain, const Eigen::Vector3d& reflector_F);

  const models::KinematicChain& chain() const { return chain_; }
  const Eigen::Vector3d& reflector_F() const { return reflector_F_; }

  /// Parametrisation of the 15 numbers per joint: the seed's (D, A, φ) or
  /// the equivalent linear (D, a, b) with D + a·sin q + b·cos q.
  enum class Form { kAmplitudePhase, kSineCosine };

  /// The reflector in M at q for the 15n parameters `x` (in `form`); if `J`
  /// is not null it receives ∂p/∂x (3 × 15n).
  Eigen::Vector3d Point(const Eigen::VectorXd& q, const Eigen::VectorXd& x, Form form,
                        Eigen::Matrix<double, 3, Eigen::Dynamic>* J) const;

 private:
  models::KinematicChain chain_;
  Eigen::Vector3d reflector_F_;
};

struct EccentricityOptions {
  /// What the fit minimises (calib/eccentricity_criterion.h). kPoints: one
  /// residual per reading (and fixed point), p − X_M'M·m(q, X), with the
  /// 6-parameter frame correction X_M'M estimated alongside: the
  /// maximum-likelihood form for independent point noise, linear in the
  /// readings. kPairs: the seed's eq. 18 over every pair (N² residuals).
  enum class Criterion { kPoints, kPairs };
  Criterion criterion = Criterion::kPoints;
  /// Per stage. LM creeps along the weakly observable directions (held only
  /// by the prior) to the 1e-12 tolerances: 60 were too few for one seed in
  /// about six of the Table 2 tests (it stopped at the same cost, unconverged);
  /// 200 leaves room, and a fit that converges earlier stops earlier.
  int max_iterations = 200;
  /// Stage 1 solves the same criterion in the linear sine–cosine form from
  /// X = 0 (where ∂/∂φ vanishes), then stage 2 polishes in the seed's (D, A,
  /// φ) form; false runs stage 2 alone from X = 0, as the seed did.
  bool sine_cosine_start = true;
  /// Criterion (18) alone leaves combinations of the 90 parameters
  /// unobservable (a joint's constant δ against its neighbour's, sways
  /// against radial errors, …), along which LM drifts into large values that
  /// cancel. A weak minimum-norm prior pins them: residuals w·x_k/s_k for
  /// every D and A (sine–cosine: D, a, b), with s = `prior_scale_*`; w in m,
  /// so a parameter at its scale costs as much as a w error in one distance.
  /// 0 disables it (the bare criterion).
  double prior_weight_m = 1e-5;
  double prior_scale_translation_m = 1e-4;
  double prior_scale_rotation_rad = 1e-3;
  /// Identify only the combinations the readings can see (truncated SVD of
  /// eq. 18's Jacobian at X = 0, columns scaled by the prior scales; see
  /// calib/observability.h): the fit moves X only inside that subspace, in
  /// the sine–cosine form (the same functions as (D, A, φ)), without the
  /// prior. false: all 90 numbers by the two-stage LM above, as the seed did.
  bool observable_only = true;
  /// Eq. 18 compares distances only, so it is blind to where the model
  /// stands: a rigid motion of all model points costs nothing but the few
  /// fixed-point pairs (the point criterion estimates the frame, but before
  /// the significance test changes X). After the fit, re-fit the model's
  /// frame to the readings (6 parameters, least squares over the points:
  /// Kabsch), so that absolute positions in the tracker frame are right too.
  bool refit_frame = true;
  /// With observable_only: of the fitted combinations, keep only the
  /// statistically significant ones: each uncorrelated component of the
  /// estimate (eigenvectors of its covariance, from the fit's residuals) must
  /// exceed this many standard deviations, else it is noise fitted as motion
  /// and is set to 0. 0 keeps every observable combination.
  double significance_sigma = 3.0;
  ObservabilityOptions observability;
  double function_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  double gradient_tolerance = 1e-16;

  bool IsValid(std::string* why) const;
};

struct EccentricityResult {
  EccentricityParameters parameters;  ///< normalised
  /// X_M'M: the model's points move by it (identity without refit_frame);
  /// see WithFrameCorrection.
  Eigen::Isometry3d frame_correction = Eigen::Isometry3d::Identity();
  /// Components kept by the significance test (observable_only), else −1.
  int significant_components = -1;
  /// The final (amplitude–phase) solve's termination; iterations of both.
  SolverSummary solver;
  /// Scaled singular values and kept directions of eq. 18 at X = 0 (also
  /// computed when every parameter is fitted).
  Observability observability;
  std::string criterion;      ///< what was minimised, in words
  long num_residuals = 0;     ///< of the minimised criterion
  double initial_cost = 0.0;  ///< ½ Σ r² (m²)
  double final_cost = 0.0;
  DistanceErrors before;  ///< circle-point model, measured points only
  DistanceErrors after;   ///< with the identified errors
  std::string FullReport() const;
};

/// Identifies X from readings p_M at encoder angles q (same size, ≥ 3),
/// with `fixed_M` prepended to both point lists (eq. 18's fixed points).
/// Throws std::invalid_argument on bad input; non-convergence is reported in
/// the result.
EccentricityResult IdentifyEccentricity(const EccentricModel& model,
                                        const std::vector<Eigen::VectorXd>& q,
                                        const std::vector<Eigen::Vector3d>& p_M,
                                        const std::vector<Eigen::Vector3d>& fixed_M,
                                        const EccentricityOptions& options = {});

/// The model with the result's frame correction applied to its base: the
/// model to predict with.
EccentricModel WithFrameCorrection(const EccentricModel& model, const EccentricityResult& result);

/// Names of the 15n parameters in ToVector() order, e.g. "j2.A.dz", or in
/// the sine–cosine form (the observability directions' coordinates)
/// "j2.a.dz" / "j2.b.dz" for the sin q / cos q coefficients.
std::vector<std::string> EccentricityParameterNames(int num_joints, EccentricModel::Form form);

/// The model's reflector positions for parameters `p` (seed form).
std::vector<Eigen::Vector3d> EccentricModelPoints(const EccentricModel& model,
                                                  const std::vector<Eigen::VectorXd>& q,
                                                  const EccentricityParameters& p);

}  // namespace testbed::calib
