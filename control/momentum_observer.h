#pragma once
// Collision detection a real arm has (issue 24, item 2): the generalised-
// momentum observer (De Luca & Mattone, ICRA 2005; Haddadin, De Luca &
// Albu-Schäffer, "Robot Collisions: A Survey on Detection, Isolation, and
// Identification", IEEE T-RO 33(6), 2017) on what the arm's controller has:
// the torques its motors give τ_m, the measured joint state (q, q̇) and its
// nominal model (control/nominal_dynamics.h, MomentumTerms):
//   r(t) = K_O·( p(t) − p(0) − ∫₀ᵗ (τ_m − β(q, q̇) + r) ds ),  p = M(q)·q̇,
//   β = g(q) − C(q, q̇)ᵀq̇ − τ_passive(q, q̇),
// so that ṙ = K_O·(τ_ext − r): every joint's estimate is a first-order low
// pass of the external joint torque, bandwidth K_O (rad/s), time constant
// 1/K_O. It needs neither the joint accelerations nor M⁻¹.
//
// Discrete time, at the control rate (h = 4 ms at 250 Hz). The motors hold
// τ_m over a tick, the momentum increment is measured rather than
// integrated, and the smooth β is integrated by the trapezoidal rule
// (error O(h³·β̈) per tick):
//   E_k = (p_k − p_{k−1}) − h·τ_m + h·(β_k + β_{k−1})/2   (≈ ∫ τ_ext over the tick)
// and the low pass is discretised exactly for an external torque held over
// the tick (zero-order hold):
//   r_k = a·r_{k−1} + (1 − a)·E_k/h,  a = e^{−K_O·h},
// so a step τ_ext gives r_k = (1 − a^k)·τ_ext, the continuous response at the
// ticks, for any K_O·h (the explicit Euler form of the integral above is
// the same to first order in K_O·h).
//
// The detection threshold is the caller's (the safety supervisor's). It must
// be argued from:
//  - the noise of r. A real arm's τ_m is motor current × torque constant ×
//    gear ratio; current noise, ripple and quantisation (σ_τ per joint,
//    independent from tick to tick) give σ_r = σ_τ·√((1 − a)/(1 + a)) ≈
//    σ_τ·√(K_O·h/2) (ResidualNoiseStd). White velocity noise σ_q̇
//    (differenced encoders) enters through p's increments: joint i gets
//    ‖M_i‖·σ_q̇·(1 − a)/h·√(2/(1 + a)) ≈ K_O·‖M_i‖·σ_q̇ (M_i row i of M). The
//    model's errors (payload, friction, link inertias: the observer cannot
//    tell them from a contact) give a bias, e.g. Δm·g for a payload off by
//    Δm, which the threshold must clear or a load identification remove.
//  - the Cartesian view. F̂ = (J_vᵀ)⁺·r (ExternalForceAtFrame; during motion
//    with the Jacobian low-passed like r, FrameJacobianFilter) carries
//    Σ_F = (J_vᵀ)⁺·Σ_r·(J_vᵀ)⁺ᵀ (ExternalForceCovariance): near a singular
//    configuration a small torque noise is a large force noise. The force
//    and moment together (ExternalWrenchAtFrame, what follow_head uses, so
//    that an off-centre contact is read at its force) spread the same noise
//    over six unknowns instead of three: about twice the force-only noise
//    at the YuMi's poses (1.1–1.3 N peak at rest against 0.5–0.65 N).
//  - the limits. ISO/TS 15066:2016 Annex A (Table A.2) allows the face 65 N
//    quasi-static, and transient contact twice the quasi-static value; a
//    platform at a subject's head should not count on the transient
//    allowance, so 65 N bounds the force at detection. ABB's IRB 14000
//    supervises collisions the same way (RobotWare's Motion Supervision /
//    Collision Detection, as ABB's application manuals describe it: the
//    motor torques against the controller's dynamic model, a tunable
//    supervision level, then a stop and a short move back to release the
//    force); ABB gives the level in percent, not newtons, so the testbed
//    argues its own: F_th a few σ_F of the noisiest axis above zero (at 5 σ
//    a Gaussian exceeds once in ~2e6 independent samples; r decorrelates
//    over ≈ (1 + a)/(1 − a) ticks, 11 at the default gain) plus the bias
//    bound, well below those limits.
//  - the latency. A step force F at the frame (equal K_O on every joint, so
//    F̂ is first order too) reaches F_th after t = −ln(1 − F_th/F)/K_O
//    (DetectionLatency_s), at the first tick at or after it. The force the
//    contact reaches meanwhile is the servo's stiffness times the approach:
//    a higher K_O detects sooner (t ∝ 1/K_O) but is noisier (σ_r ∝ √K_O).
//
// Allocation-free per tick after construction.

#include <string>

#include <Eigen/Core>

#include "control/damped_least_squares.h"
#include "control/nominal_dynamics.h"

namespace testbed::control {

class MomentumObserver {
 public:
  struct Options {
    /// K_O (rad/s) of every joint: 50 rad/s is a 20 ms time constant (8 Hz),
    /// five control ticks, fast against a head's 0.3 s jerks, and passes
    /// σ_r ≈ 0.32·σ_τ of the torque noise at 250 Hz.
    double gain_per_s = 50.0;
    /// Per-joint K_O (rad/s, chain order) overriding gain_per_s; empty:
    /// gain_per_s for every joint. Unequal gains make F̂'s response to a
    /// step force a mix of first-order ones.
    Eigen::VectorXd joint_gains_per_s;

    bool IsValid(std::string* why) const;
  };

  /// Observes arm `arm` of `dynamics` (which must outlive the observer and
  /// hold the arm's nominal model). Throws std::invalid_argument for invalid
  /// options or per-joint gains of the wrong size, std::out_of_range for an
  /// unknown arm.
  MomentumObserver(NominalDynamics* dynamics, int arm, Options options);

  int num_joints() const { return static_cast<int>(gains_.size()); }
  /// K_O per joint (rad/s), as Options resolved them.
  const Eigen::VectorXd& gains_per_s() const { return gains_; }

  /// Starts at the measured state: p(0) = M(q)·q̇ and r = 0; an external
  /// torque already acting then shows like a step applied at the reset.
  void Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  bool is_reset() const { return is_reset_; }

  /// One control tick of `h_s` seconds ended at the measured (q, q̇):
  /// `tau_motor` (N·m) is the joint torque the motors gave over that tick,
  /// i.e. the command sent at the previous tick (held), or the measured
  /// motor torque averaged over the tick — not the command about to be sent.
  /// Returns r, the external joint torque estimate (N·m, chain order).
  /// Throws std::logic_error before Reset(), std::invalid_argument for
  /// sizes other than num_joints() or a step that is not finite and > 0.
  const Eigen::VectorXd& Update(const Eigen::VectorXd& tau_motor, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& dq, double h_s);

  /// The last estimate r (N·m); zero after Reset().
  const Eigen::VectorXd& external_torque() const { return r_; }

 private:
  void CheckSize(const Eigen::VectorXd& v, const char* name) const;

  NominalDynamics* dynamics_;
  int arm_;
  Eigen::VectorXd gains_;
  bool is_reset_ = false;
  double h_decay_s_ = -1.0;  // the step decay_ was computed for
  Eigen::VectorXd decay_;    // a = e^{−K_O·h}
  Eigen::MatrixXd M_;
  Eigen::VectorXd p_, p_previous_, beta_, beta_previous_, mean_external_, r_;
};

/// A frame's Jacobian seen through the observer's low pass, for
/// ExternalForceAtFrame during motion. r is the low-passed J_vᵀ·F, so
/// mapping it through the current J_v is off by about the change of J_v
/// over the lag 1/K_O (5 N of a 20 N push at the YuMi's rated joint speeds,
/// tests/control/momentum_observer_test.cc); through J̃, whose column i is
/// low-passed like joint i's r, a constant force comes back exactly once
/// the rise is over (0.1 N in the same test):
///   J̃_k = a·J̃_{k−1} + (1 − a)·(J_{k−1} + J_k)/2  (a per column, as in r).
/// Allocation-free per tick after construction.
class FrameJacobianFilter {
 public:
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

  /// Filters with `observer`'s per-joint gains.
  explicit FrameJacobianFilter(const MomentumObserver& observer);

  /// Starts at the Jacobian of the state the observer was Reset() at.
  void Reset(const Jacobian& J_WF);
  /// One tick, with the Jacobian at the state Update() measured. Throws
  /// std::logic_error before Reset(), std::invalid_argument for a Jacobian
  /// of another size or a step that is not finite and > 0.
  const Jacobian& Update(const Jacobian& J_WF, double h_s);
  const Jacobian& filtered() const { return filtered_; }

 private:
  void CheckColumns(const Jacobian& J_WF) const;

  Eigen::VectorXd gains_;
  Eigen::RowVectorXd decay_;
  double h_decay_s_ = -1.0;
  bool is_reset_ = false;
  Jacobian previous_, filtered_;
};

/// The force at a frame F whose external joint torque is `tau_ext_Nm`:
/// F̂ = (J_vᵀ)⁺·τ_ext (N, in the Jacobian's frame, usually the base/world),
/// with J_v the linear rows 0–2 of `J_WF` (the project's 6×n convention:
/// rows 0–2 the frame origin's linear velocity, 3–5 the angular; MuJoCo's
/// jacp). It assumes the contact is a pure force at F's origin: a contact
/// elsewhere, or one that also pushes a moment, maps to a wrong force (the
/// torque's part J_vᵀ cannot explain is dropped). Directions the joints
/// cannot feel (singular values of J_v below 1e-6 of the largest) give 0.
/// During motion pass FrameJacobianFilter's J̃ rather than the current J.
Eigen::Vector3d ExternalForceAtFrame(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF,
                                     const Eigen::VectorXd& tau_ext_Nm);

/// The external wrench at frame F (force, then moment about F's origin; N,
/// N·m, in the Jacobian's frame) that explains `tau_ext_Nm` = Jᵀ·w. Unlike
/// ExternalForceAtFrame it does not assume the contact is at F: a force off
/// F's origin (a platform's edge against a turning head) comes back as that
/// force plus its moment, where the force alone would be misread.
///
/// Solved for (F, M/L) with `moment_arm_m` L the size of the part in contact,
/// so both unknowns are in newtons and A = [J_vᵀ, L·J_ωᵀ] in metres, by damped
/// least squares (damped_least_squares.h, ε and λ_max in metres): the plain
/// (J·Jᵀ)⁻¹·J·τ turns torque noise into kilonewtons near the wrist's
/// singular poses (1.8 kN at rest, seed 9 of yumi_head_jerk); away from
/// them (σ_min ≥ ε) it is exact.
struct WrenchEstimateOptions {
  double moment_arm_m = 0.05;
  DampingOptions damping{0.02, 0.02};
};
Eigen::Matrix<double, 6, 1> ExternalWrenchAtFrame(
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF, const Eigen::VectorXd& tau_ext_Nm,
    const WrenchEstimateOptions& options = {});

/// Covariance (N²) of ExternalForceAtFrame's F̂ for noise of r independent
/// between joints (as the motor-current noise is) with standard deviations
/// `r_std_Nm`:
/// (J_vᵀ)⁺·diag(σ²)·(J_vᵀ)⁺ᵀ.
Eigen::Matrix3d ExternalForceCovariance(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J_WF,
                                        const Eigen::VectorXd& r_std_Nm);

/// Stationary standard deviation of one joint's r when its τ_m carries
/// white noise of `torque_noise_std_Nm` per tick: σ_τ·√((1 − a)/(1 + a)),
/// a = e^{−K_O·h}.
double ResidualNoiseStd(double torque_noise_std_Nm, double gain_per_s, double h_s);

/// Time (s) a step force of `force_N` at the frame takes to lift the
/// first-order estimate to `threshold_N`: −ln(1 − F_th/F)/K_O; +∞ when
/// F ≤ F_th. The discrete observer crosses at the first tick at or after it.
double DetectionLatency_s(double threshold_N, double force_N, double gain_per_s);

}  // namespace testbed::control
