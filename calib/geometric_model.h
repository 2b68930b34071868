#pragma once
// The complete geometric model of seed 001 for a serial revolute chain measured
// at K reflector points, its elimination rules, and the irreducible model that
// results, with the semi-analytical identification Jacobian (T1 · Ḣ(π_k) · T2).
//
// Complete model (seed 001, "complete and obviously reducible"), in the
// frames of the nominal chain:
//   p_k(q) = B · Π_j [ C_j · Rz(q_j + θ0_j + Δq_j) · L_j ] · F · t_k
// B = [Tx Ty Tz Rx Ry Rz]_base  (tracker frame → robot base; absorbs the
//                                unknown station pose)
// C_j = the nominal constant transform in front of joint j (z = joint axis)
// Δq_j = joint zero offset
// L_j = [Rz Tz Tx Ty Rx Ry]_link j  (after joint j; order chosen so that each
//       eliminated term sits next to the term that absorbs it, which makes
//       the eliminations exact, not only first-order)
// F = the nominal flange transform, t_k = reflector k in the flange frame.
//
// Elastostatic extension (Klimchik et al., the work behind seed 001): a
// joint compliance c_j (rad/(N·m)) turns joint j further by c_j·τ_j under
// the load torque τ_j about its axis, Rz(q_j + θ0_j + Δq_j + c_j·τ_j); its
// Jacobian column is τ_j times the joint's rotation column. The load torques
// of a reading come with the measurement (PoseMeasurement::tau_Nm).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"

namespace testbed::calib {

enum class Motion { kTx, kTy, kTz, kRx, kRy, kRz };

/// One scalar parameter of the complete model. Units: m or rad.
struct ModelParameter {
  enum class Group { kBase, kJointOffset, kLink, kReflector, kCompliance };
  std::string name;  ///< base_tx, dq3, link4_ry, reflector2_tz, c2 (1-based indices)
  Group group = Group::kBase;
  int index =
      -1;  ///< joint (0-based) for kJointOffset / kLink / kCompliance, reflector for kReflector
  Motion motion = Motion::kTx;
  bool is_rotation() const {
    return group == Group::kCompliance || motion == Motion::kRx || motion == Motion::kRy ||
           motion == Motion::kRz;
  }
};

/// A parameter of the complete model removed by an elimination rule.
struct Elimination {
  std::string parameter;
  std::string reason;  ///< which rule, in words
};

/// Every parameter of the complete model, in model order.
std::vector<ModelParameter> CompleteParameters(const models::KinematicChain& nominal,
                                               int num_reflectors);

/// Applies seed 001's elimination rules for position measurements of
/// `num_reflectors` points whose positions on the flange are estimated:
///  - the first joint's offset and every term in front of it merge with B;
///  - a link's rotation about and translation along its own joint axis merge
///    with the joint offset and with the previous link (they commute with the
///    joint rotation);
///  - e_{j+1} ⊥ e_j: the link-j rotation about e_{j+1} merges with Δq_{j+1};
///  - e_{j+1} ∥ e_j: the link-j translation orthogonal to both axes and to the
///    link merges with Δq_j (the axis may slide round its neighbour);
///  - the last link, the last joint offset and the previous link's translation
///    along the last axis are absorbed by the free reflector positions.
/// Needs each next joint axis aligned with an axis of the previous link frame
/// (true of the DH/MDH tables here); throws std::invalid_argument otherwise.
std::vector<ModelParameter> IrreducibleParameters(const models::KinematicChain& nominal,
                                                  int num_reflectors,
                                                  std::vector<Elimination>* eliminated = nullptr);

/// A geometric model with a chosen set of free parameters (all others fixed
/// at zero), evaluated at the reflector points in the tracker frame.
class GeometricModel {
 public:
  /// `free` must be a subset of IrreducibleParameters(...) and joint
  /// compliances "c<j>" (kept after the geometric parameters, in joint
  /// order); asking for an
  /// eliminated or unknown parameter throws std::invalid_argument naming it
  /// (and, if eliminated, the rule that removed it). `X_TB0` is the initial
  /// guess of the robot base in the tracker frame (B = [params] · X_TB0).
  /// With `allow_eliminated` (identifiability analysis only) any parameter
  /// of the complete model may be free.
  GeometricModel(const models::KinematicChain& nominal,
                 std::vector<Eigen::Vector3d> nominal_reflectors_F,
                 const std::vector<std::string>& free, const Eigen::Isometry3d& X_TB0,
                 bool allow_eliminated = false);

  int num_parameters() const { return static_cast<int>(free_.size()); }
  int num_reflectors() const { return static_cast<int>(reflectors_.size()); }
  int num_joints() const { return chain_.num_joints(); }
  const std::vector<ModelParameter>& parameters() const { return free_; }
  const Eigen::Isometry3d& X_TB0() const { return X_TB0_; }
  void set_X_TB0(const Eigen::Isometry3d& X) { X_TB0_ = X; }

  /// Reflector positions in the tracker frame, stacked (3K), at joint
  /// encoder values q and parameter deviations pi (zero = nominal); `tau`
  /// the load torques about the joints (N·m; nullptr or empty: none), used by
  /// the compliances only.
  void Points(const Eigen::VectorXd& q, const Eigen::VectorXd& pi, Eigen::VectorXd* p,
              const Eigen::VectorXd* tau = nullptr) const;
  /// As Points, plus ∂p/∂π (3K × P) by semi-analytical differentiation: for
  /// the elementary transform H(π_k), ∂p/∂π_k = T1 · Ḣ(π_k) · T2 · t, i.e.
  /// R1·a for a translation along a and (R1·a) × (p − o1) for a rotation
  /// about a, where (R1, o1) is the frame in front of H (seed 001).
  void PointsAndJacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& pi, Eigen::VectorXd* p,
                         Eigen::MatrixXd* J, const Eigen::VectorXd* tau = nullptr) const;
  /// The joint deflections c_j·τ_j the compliances in `pi` give (rad).
  Eigen::VectorXd Deflections(const Eigen::VectorXd& pi, const Eigen::VectorXd* tau) const;

  /// The calibrated chain (base in the tracker frame, tool = nominal flange
  /// after the identified last link) for IK, planning and control.
  models::KinematicChain ToChain(const Eigen::VectorXd& pi) const;
  /// Identified reflector positions in the flange frame.
  std::vector<Eigen::Vector3d> Reflectors(const Eigen::VectorXd& pi) const;

 private:
  // One factor of the model's product.
  struct Element {
    enum class Kind { kConstant, kJoint, kParameter, kReflector } kind = Kind::kConstant;
    Eigen::Isometry3d constant = Eigen::Isometry3d::Identity();
    int joint = -1;             // kJoint
    int offset_param = -1;      // kJoint: index of its dq in free_, or -1
    int compliance_param = -1;  // kJoint: index of its c in free_, or -1
    int param = -1;             // kParameter: index in free_
    int reflector = -1;         // kReflector
  };
  void Evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& pi, Eigen::VectorXd* p,
                Eigen::MatrixXd* J, const Eigen::VectorXd* tau) const;

  models::KinematicChain chain_;
  std::vector<Eigen::Vector3d> reflectors_;
  std::vector<ModelParameter> free_;
  Eigen::Isometry3d X_TB0_;
  std::vector<Element> elements_;
  std::vector<int> reflector_param_;  ///< 3K entries: free-parameter index or −1
};

/// The parameter's elementary transform at value v.
Eigen::Isometry3d ElementaryTransform(Motion motion, double v);

}  // namespace testbed::calib
