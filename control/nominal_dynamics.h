#pragma once
// The controller's own dynamic model of the whole scene: one MuJoCo model
// loaded from the nominal MJCF (no injected errors), used for inverse
// dynamics and for the terms of a momentum observer (MomentumTerms). It
// never reads the simulated world. Every arm writes the motion
// whose torques it wants into the one mjData, then a single inverse pass
// serves them all: the arms are separate kinematic trees (contacts are
// disabled), so each arm's rows depend on its own joints only.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/robot_description.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::control {

class NominalDynamics {
 public:
  /// Loads `mjcf_path`; throws on failure.
  explicit NominalDynamics(const std::string& mjcf_path);

  /// Binds `robot`'s joints and returns the arm's index; throws if the model
  /// lacks one of them.
  int AddArm(const models::RobotDescription& robot);
  int num_arms() const { return static_cast<int>(arms_.size()); }
  int num_joints(int arm) const;

  /// The motion whose torques arm `arm` wants from the next Solve(); the
  /// other arms' entries are left as they are.
  void SetMotion(int arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                 const Eigen::VectorXd& ddq);
  /// One inverse-dynamics pass for every arm: τ = M(q)·ddq + c(q, dq) +
  /// g(q) − passive, as mj_inverse gives it without constraint forces.
  void Solve();
  /// Arm `arm`'s rows of the last Solve() (into `tau`, sized num_joints).
  void Torques(int arm, Eigen::VectorXd* tau) const;

  /// SetMotion, Solve and Torques for one arm.
  void InverseDynamics(int arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                       const Eigen::VectorXd& ddq, Eigen::VectorXd* tau);

  /// Arm `arm`'s joint-space mass matrix M(q) (links plus rotor armature:
  /// the arm's rows and columns of mj_fullM) into `M` (sized n×n).
  void MassMatrix(int arm, const Eigen::VectorXd& q, Eigen::MatrixXd* M);

  /// What a generalised-momentum observer (control/momentum_observer.h)
  /// needs of arm `arm` at (q, q̇), with p = M(q)·q̇ and
  ///   ṗ = τ_m + τ_ext − β(q, q̇),  β = g(q) − C(q, q̇)ᵀq̇ − τ_passive(q, q̇)
  /// (De Luca & Mattone, ICRA 2005; Haddadin, De Luca & Albu-Schäffer,
  /// IEEE T-RO 33(6), 2017):
  ///  - `M`: MassMatrix(q) (n×n). Armature is inertia: it is in M, not in β.
  ///  - `beta`: β (n). τ_passive is MuJoCo 2.2's qfrc_passive, the force the
  ///    model's passive elements exert *on* the joints: −k·(q − q_spring)
  ///    − b·q̇ plus tendon and fluid forces (mj_inverse subtracts it from the
  ///    torque the motors must give; here it acts beside τ_m). Dry friction
  ///    (frictionloss) is a constraint in MuJoCo, disabled here like every
  ///    constraint: a real arm's friction shows up in τ_ext unless τ_m is
  ///    corrected for it.
  /// Cᵀq̇ = Ṁq̇ − Cq̇ (Ṁ = C + Cᵀ), so β = qfrc_bias(q, q̇) − Ṁq̇ − τ_passive
  /// with qfrc_bias = Cq̇ + g (one RNE pass) and Ṁq̇ a central difference of M
  /// along q̇ (MomentumTerms' comment in the .cc gives the step and its
  /// error, ~1e-10 relative). Computed in an mjData of its own: a pending
  /// SetMotion()/Solve() is left untouched. Allocation-free.
  void MomentumTerms(int arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                     Eigen::MatrixXd* M, Eigen::VectorXd* beta);

 private:
  struct Arm {
    std::vector<int> qpos_address;
    std::vector<int> dof_address;
  };
  const Arm& arm(int index) const;
  // The momentum terms' stages on momentum_data_ at its current qpos/qvel.
  void MomentumPositionStages();
  void MomentumVelocityStages();
  void SetMomentumState(const Arm& a, const Eigen::VectorXd& q, const Eigen::VectorXd* dq);
  // The arm's block of mj_fullM of momentum_data_, into `M`.
  void ArmMassBlock(const Arm& a, Eigen::MatrixXd* M);

  std::string mjcf_path_;
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  /// MassMatrix()/MomentumTerms() work here, never in data_.
  sim::MjDataPtr momentum_data_;
  std::vector<mjtNum> full_mass_;  ///< nv×nv, mj_fullM's output
  std::vector<Arm> arms_;
  bool rigid_body_only_ = false;  ///< Solve() may skip mj_inverse's unused stages
};

}  // namespace testbed::control
