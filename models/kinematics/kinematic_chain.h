#pragma once
// Serial revolute chains in the three conventions the seeds use, with base and
// tool transforms: forward kinematics and the geometric Jacobian. This is the
// model the estimators and controllers work with; MuJoCo plays the real robot.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace testbed::models {

/// How one joint's constant geometry combines with its joint angle.
enum class JointConvention {
  /// Standard Denavit–Hartenberg: Rz(θ)·Tz(d)·Tx(a)·Rx(α) (seed 002 eq. 1,
  /// seed 004 eq. 2.27).
  kDenavitHartenberg,
  /// Craig's modified DH: Rx(α)·Tx(a)·Rz(θ)·Tz(d) (the Panda's table).
  kModifiedDenavitHartenberg,
  /// Hayati–Mirmirani for (nearly) parallel axes: Tz(d)·Rz(θ)·Tx(a)·Rx(α)·Ry(β)
  /// (seed 002 eq. 5; d is normally 0 and β replaces it).
  kHayati,
};

/// Geometry of one revolute joint. θ = q + theta_offset_rad.
struct JointGeometry {
  JointConvention convention = JointConvention::kDenavitHartenberg;
  double a_m = 0.0;               ///< link length
  double alpha_rad = 0.0;         ///< link twist
  double d_m = 0.0;               ///< link offset
  double theta_offset_rad = 0.0;  ///< joint angle at q = 0
  double beta_rad = 0.0;          ///< Hayati twist about y (kHayati only)
};

/// Preallocated results of one kinematics evaluation, so that the hot loop of
/// a controller or estimator allocates nothing.
struct ChainData {
  /// X_W_Ji: frame whose z axis is joint i's axis and whose origin lies on it.
  std::vector<Eigen::Isometry3d> X_WJ;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  ///< tool pose
  /// Rows 0–2: tool-origin linear velocity in W; rows 3–5: angular velocity
  /// in W; one column per joint.
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_WT;
};

/// A serial chain X_WT(q) = X_WB · Π_i A_i(q_i) · X_NT.
class KinematicChain {
 public:
  KinematicChain(std::vector<JointGeometry> joints,
                 const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity(),
                 const Eigen::Isometry3d& X_NT = Eigen::Isometry3d::Identity());

  /// A chain given directly by its constant parts, A_i(q) = before[i] ·
  /// Rz(q_i + theta_offset[i]) · after[i]: the form every identified model
  /// (complete, irreducible) and every injected "actual" robot takes. Such a
  /// chain has no joints() table.
  static KinematicChain FromTransforms(std::vector<Eigen::Isometry3d> before,
                                       std::vector<Eigen::Isometry3d> after,
                                       std::vector<double> theta_offset_rad,
                                       const Eigen::Isometry3d& X_WB,
                                       const Eigen::Isometry3d& X_NT);

  int num_joints() const { return static_cast<int>(before_.size()); }
  /// The convention table the chain was built from (empty for FromTransforms).
  const std::vector<JointGeometry>& joints() const { return joints_; }
  double theta_offset(int i) const { return theta_offset_[i]; }
  const Eigen::Isometry3d& X_WB() const { return X_WB_; }
  const Eigen::Isometry3d& X_NT() const { return X_NT_; }

  void set_base(const Eigen::Isometry3d& X_WB) { X_WB_ = X_WB; }
  /// Places the chain on a mounting body at X_WM: a description's base is
  /// the chain's pose on its mounting body, so a loaded (calibrated) one's
  /// base offset stays on top of the body's pose. An identity base is
  /// replaced rather than multiplied, so the bundled robots' numbers stay
  /// bit for bit.
  void mount_on(const Eigen::Isometry3d& X_WM) {
    const bool has_base = X_WB_.matrix() != Eigen::Matrix4d::Identity();
    X_WB_ = has_base ? X_WM * X_WB_ : X_WM;
  }
  void set_tool(const Eigen::Isometry3d& X_NT) { X_NT_ = X_NT; }

  /// Allocates a ChainData sized for this chain.
  ChainData MakeData() const;

  /// Joint frames and tool pose at q (size num_joints()).
  void ForwardKinematics(const Eigen::VectorXd& q, ChainData* data) const;
  /// As ForwardKinematics, plus the geometric Jacobian of the tool origin.
  void Jacobian(const Eigen::VectorXd& q, ChainData* data) const;

  /// Convenience (allocating) form: the tool pose X_WT(q).
  Eigen::Isometry3d ToolPose(const Eigen::VectorXd& q) const;

  /// A_i's constant parts: A_i(q) = before_joint[i] · Rz(q_i + θ0_i) · after_joint[i].
  const Eigen::Isometry3d& before_joint(int i) const { return before_[i]; }
  const Eigen::Isometry3d& after_joint(int i) const { return after_[i]; }

 private:
  std::vector<JointGeometry> joints_;
  Eigen::Isometry3d X_WB_;
  Eigen::Isometry3d X_NT_;
  std::vector<Eigen::Isometry3d> before_;
  std::vector<Eigen::Isometry3d> after_;
  std::vector<double> theta_offset_;
};

/// A_i(θ) of one joint, as the convention defines it.
Eigen::Isometry3d JointTransform(const JointGeometry& joint, double q_rad);

}  // namespace testbed::models
