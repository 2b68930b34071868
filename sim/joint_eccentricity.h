#pragma once
// Joint eccentricity and backlash of a simulated robot (seed 002 §6): each
// rotary joint's five motion errors — radial δx, δy, axial δz and the sways
// εx, εy of its axis — as periodic functions of the joint angle (eq. 12–17),
// plus an optional backlash (a direction-dependent offset of the link
// against its encoder). Applied in MuJoCo by rewriting every link body's pose
// in its parent from the current joint state before each mj_step /
// mj_forward (World::AddKinematicsHook), so the reflector the tracker sees
// really moves. Only sim/ and scoring know these values.

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"
#include "sim/world.h"

namespace testbed::sim {

/// One motion error as a function of the joint angle θ (rad):
/// e(θ) = D + Σ_k A_k · sin(2π/T_k · θ + φ_k) (seed 002 eq. 12; the seed uses
/// one term with T = 2π; more harmonics are allowed here). Units: m for the
/// δ errors, rad for the ε errors.
inline constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

struct PeriodicError {
  struct Term {
    double amplitude = 0.0;      ///< A
    double period_rad = kTwoPi;  ///< T
    double phase_rad = 0.0;      ///< φ
    /// A·sin(2π/T·θ + φ).
    double At(double theta_rad) const {
      return amplitude * std::sin(kTwoPi / period_rad * theta_rad + phase_rad);
    }
  };
  double offset = 0.0;  ///< D
  std::vector<Term> terms;

  double Evaluate(double theta_rad) const;
};

/// Index of the five errors, in the order of the seed's parameter vector X.
enum MotionError : int { kDeltaX = 0, kDeltaY = 1, kDeltaZ = 2, kEpsilonX = 3, kEpsilonY = 4 };
inline constexpr int kNumMotionErrors = 5;
/// "dx", "dy", "dz", "ex", "ey".
const char* MotionErrorName(int k);

/// The motion errors of one joint.
struct JointMotionErrors {
  std::array<PeriodicError, kNumMotionErrors> errors;
  /// Total play (rad): the link sits −b/2 behind the encoder after a
  /// positive motion and +b/2 after a negative one (0 before any motion).
  double backlash_rad = 0.0;
  /// σ (rad) of where the link comes to rest against its encoder, drawn
  /// anew each time the joint starts a motion: friction and play leave the
  /// link at a slightly different angle after every move, which is what a
  /// robot's pose repeatability (ISO 9283) measures. 0: perfectly repeatable.
  double rest_scatter_rad = 0.0;
};

/// The error transform of seed 002 eq. 10 without the joint rotation itself,
/// MT_x·MT_y·MT_z·MG_εx·MG_εy = T(δx, δy, δz)·Rx(εx)·Ry(εy): the moving frame
/// of a joint is X_J·E·Rz(θ) instead of X_J·Rz(θ), with X_J the joint frame
/// (origin on the nominal axis, z along it; DH frame j−1 for joint j).
Eigen::Isometry3d MotionErrorTransform(double dx, double dy, double dz, double ex, double ey);

/// The state-dependent injection for one robot. Joint i's errors are
/// evaluated at its joint coordinate q_i (the encoder angle, table
/// convention) and act in the joint frame after_{i−1}·before_i of the chain
/// the simulated robot actually has.
class JointEccentricity {
 public:
  /// `actual`: the chain the world's model currently realises (nominal, or
  /// the one ApplyActualGeometry wrote); throws std::invalid_argument if the
  /// sizes do not match or the model's link poses are not that chain's.
  /// `direction_threshold_rad_s`: joint speed above which a joint counts as
  /// moving (the backlash side switches, a new rest scatter is drawn).
  /// `scatter_seed` seeds the rest-scatter draws.
  JointEccentricity(const World& world, const RobotBinding& robot,
                    const models::KinematicChain& actual, std::vector<JointMotionErrors> errors,
                    double direction_threshold_rad_s = 1e-3, std::uint64_t scatter_seed = 0);

  /// Rewrites every link body's pose from the current qpos / qvel (the hook).
  void Apply(World& world);
  /// Registers Apply as a kinematics hook of `world` (keeps `self` alive).
  static void Install(World& world, std::shared_ptr<JointEccentricity> self);

  const std::vector<JointMotionErrors>& errors() const { return errors_; }
  /// −1, 0 or +1: the side the backlash of joint i is on.
  int backlash_direction(int i) const { return direction_[static_cast<size_t>(i)]; }

 private:
  const RobotBinding* robot_;
  std::vector<JointMotionErrors> errors_;
  double threshold_;
  std::vector<int> body_;
  std::vector<Eigen::Isometry3d> X_PJ_;  ///< joint frame in the parent body
  std::vector<double> theta0_;
  std::vector<int> direction_;
  std::vector<bool> moving_;
  std::vector<double> scatter_rad_;  ///< current rest offset per joint
  std::mt19937_64 rng_;
  // Each error prepared for Apply's 1 kHz evaluation: terms of period 2π as
  // (A·cos φ, A·sin φ), so that one sin/cos of the joint angle serves all of
  // them (A·sin(θ + φ) = A·cos φ·sin θ + A·sin φ·cos θ); other periods as given.
  struct PreparedError {
    double offset = 0.0;
    std::vector<std::array<double, 2>> unit_period;
    std::vector<PeriodicError::Term> other;
    double Evaluate(double theta, double sin_theta, double cos_theta) const;
  };
  std::vector<std::array<PreparedError, kNumMotionErrors>> prepared_;
};

}  // namespace testbed::sim
