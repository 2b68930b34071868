#pragma once
// The circle point method of seed 002 §3 and §5: per joint, a least-squares
// plane through the reflector's trajectory (SVD), projection onto it, a circle
// fit (algebraic start, geometric refinement with Ceres), the joint axis as
// the circle's normal through its centre; then the DH parameters (and the
// Hayati β of nearly parallel joints) from consecutive axes, with the seed's
// sign conventions (eqs. 6–9); and the seed's accuracy criterion (all point
// pairs, |tracker distance − model distance|). Inputs are tracker points and
// encoder angles only; nothing here knows the simulated truth.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"
#include "calib/solver_summary.h"

namespace testbed::calib {

/// Least-squares plane through points (seed 002 §5 step 1).
struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit; sign arbitrary
  double rms_m = 0.0;                                 ///< RMS distance to the plane
};

/// SVD of the centred points; the normal is the smallest singular vector.
/// Throws std::invalid_argument for fewer than 3 points, or points that are
/// coincident or collinear (second singular value ≤ `collinear_tol_m`·√n),
/// naming the count and the spread.
PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points, double collinear_tol_m = 1e-6);

struct CircleFitOptions {
  int min_points = 4;         ///< fewer: std::invalid_argument (3 fit any circle exactly)
  double min_arc_deg = 20.0;  ///< shorter arcs: status kIllConditioned
  /// Point noise σ (m) assumed for the centre uncertainty when the residuals
  /// are smaller (noiseless data); the seed-002 tracker: 3.75 µm.
  double point_sigma_m = 3.75e-6;
  /// Centre σ (m) above which the fit is declared ill-conditioned.
  double max_center_sigma_m = 0.5e-3;
  int max_iterations = 50;

  bool IsValid(std::string* why) const;
};

/// One joint's circle (seed 002 §5 steps 2–5).
struct CircleFit {
  enum class Status { kOk, kIllConditioned };
  Status status = Status::kOk;
  std::string message;  ///< why the fit is ill-conditioned (empty when kOk)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Unit axis direction, oriented so that increasing joint angle turns the
  /// reflector counter-clockwise about it (right-hand rule).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius_m = 0.0;
  double plane_rms_m = 0.0;     ///< out-of-plane RMS
  double circle_rms_m = 0.0;    ///< in-plane radial RMS after refinement
  double arc_deg = 0.0;         ///< angular span of the points about the centre
  double center_sigma_m = 0.0;  ///< 1σ of the in-plane centre (largest axis)
  int num_points = 0;
  SolverSummary solver;  ///< Ceres' geometric refinement
};

/// Fits the circle of one joint's sweep. `joint_angles_rad` (same size) are
/// the encoder readings, used only to orient the axis. Throws
/// std::invalid_argument for too few points, collinear points, mismatched
/// sizes, or joint angles that do not change.
CircleFit FitCircle(const std::vector<Eigen::Vector3d>& points,
                    const std::vector<double>& joint_angles_rad,
                    const CircleFitOptions& options = {});

/// A joint axis line: a point on it and its oriented unit direction.
struct JointAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// The parameters of seed 002 Table 3 derived from the axes.
struct CirclePointChain {
  /// The chain with the identified table (conventions of `nominal`: DH, and
  /// Hayati where the nominal joint is Hayati); the last joint's θ0 and d
  /// (not observable from axes) and the tool are the nominal ones. Its base
  /// X_WB is frame 0 in the measurement frame M.
  models::KinematicChain chain{std::vector<models::JointGeometry>{}};
  Eigen::Isometry3d X_M0 = Eigen::Isometry3d::Identity();
};

/// DH (+ Hayati β) parameters from consecutive axes (seed 002 §3, eqs. 6–9):
/// for a DH joint j, x_j = ±(z_{j−1} × z_j)/|·| (the sign that puts α_j
/// nearest the nominal), a_j the signed distance between the axes along x_j,
/// d_j along z_{j−1} from frame j−1's origin to the common normal, α_j =
/// atan2((z_{j−1}×z_j)·x_j, z_{j−1}·z_j), θ_j = atan2((x_{j−1}×x_j)·z_{j−1},
/// x_{j−1}·x_j); for a Hayati joint (parallel axes) d_j = 0, x_j points from
/// frame j−1's origin to where axis j+1 crosses the plane normal to axis j
/// through it, and α_j, β_j are the rotations about x_j and y_j taking z_{j−1}
/// to z_j (eq. 4–5). Frame 0: z along axis 1, origin the foot on axis 1 of the
/// perpendicular from X_MB's origin, x the projection of X_MB's x axis.
/// `q_ref_rad` is the configuration at which the axes were measured (each
/// axis with the joints before it held there; the joints after it do not
/// move it); θ0_j = θ_j − q_ref_j, wrapped
/// to within π of the nominal. Throws std::invalid_argument if a DH pair is
/// parallel or sizes mismatch.
CirclePointChain ChainFromAxes(const std::vector<JointAxis>& axes_M, const Eigen::Isometry3d& X_MB,
                               const models::KinematicChain& nominal,
                               const Eigen::VectorXd& q_ref_rad);

/// The reflector's position in the flange frame that best fits the readings
/// p_k for the chain (whose base is in M) at the encoder angles q_k: the
/// least-squares solution mean_k X_MF(q_k)⁻¹·p_k.
Eigen::Vector3d FitReflectorInFlange(const models::KinematicChain& chain,
                                     const std::vector<Eigen::VectorXd>& q,
                                     const std::vector<Eigen::Vector3d>& p_M);

/// The seed-002 accuracy criterion (§5, Table 4): over every pair i < j,
/// | |p_i − p_j| − |m_i − m_j| |; average, maximum and count.
struct DistanceErrors {
  double average_m = 0.0;
  double max_m = 0.0;
  long pairs = 0;
};
/// Throws std::invalid_argument if the sizes differ or fewer than 2 points.
DistanceErrors PairwiseDistanceErrors(const std::vector<Eigen::Vector3d>& measured,
                                      const std::vector<Eigen::Vector3d>& model);

/// Model points X_MF(q_k)·r_F.
std::vector<Eigen::Vector3d> ModelPoints(const models::KinematicChain& chain,
                                         const std::vector<Eigen::VectorXd>& q,
                                         const Eigen::Vector3d& r_F);

/// One joint's sweep: reflector readings (M frame) and the encoder angles of
/// every joint at each reading.
struct JointSweep {
  int joint = 0;  ///< 0-based
  std::vector<Eigen::Vector3d> p_M;
  std::vector<Eigen::VectorXd> q;
};

/// Everything the circle point analysis produces.
struct CirclePointResult {
  std::vector<CircleFit> circles;  ///< one per joint, in joint order
  std::vector<JointAxis> axes_M;
  CirclePointChain model;
  Eigen::VectorXd q_ref_rad;
  Eigen::Vector3d reflector_F = Eigen::Vector3d::Zero();
  /// True iff every circle is kOk.
  bool well_conditioned = true;
  std::string FullReport() const;
};

/// The whole analysis: circle per sweep, axes, DH table, reflector offset.
/// `sweeps` must hold one sweep per joint of `nominal`, in order. Throws
/// std::invalid_argument on bad input (see FitCircle, ChainFromAxes).
CirclePointResult AnalyseCirclePoint(const std::vector<JointSweep>& sweeps,
                                     const Eigen::Isometry3d& X_MB,
                                     const models::KinematicChain& nominal,
                                     const CircleFitOptions& options = {});

/// The rows of seed 002 Table 3 for a chain in the nominal's conventions:
/// d1, d3, d4, d5, θ1–θ5, a1–a5, α1–α5, β2 for the KR5; in general every d_j
/// of a DH joint but the last, every θ_j, a_j, α_j but the last, and the β_j
/// of Hayati joints. Values in mm and deg.
struct TableRow {
  std::string name;  ///< "d1", "theta1", "a1", "alpha1", "beta2"
  std::string unit;  ///< "mm" or "deg"
  double value = 0.0;
};
std::vector<TableRow> Table3Rows(const models::KinematicChain& chain);

/// Builds an Isometry from the KR5-style base nests: the frame whose nominal
/// nest positions (base frame) best match the measured ones (Kabsch). Throws
/// std::invalid_argument for fewer than 3 nests or collinear nests.
Eigen::Isometry3d FitFrameFromPoints(const std::vector<Eigen::Vector3d>& nominal_B,
                                     const std::vector<Eigen::Vector3d>& measured_M);

}  // namespace testbed::calib
