#pragma once
// Thermal drift of a simulated robot: its links grow as the arm warms up,
// every link offset and tool site scaled by 1 + α·ΔT(t) with
// ΔT(t) = ΔT_end·(1 − exp(−(t − t0)/τ)) over the world's simulated time
// (a first-order warm-up from t0, the moment it is installed). Applied as a
// kinematics hook (World::AddKinematicsHook) after any joint eccentricity,
// whose hook rewrites the same link poses every step. Only sim/ and scoring
// know these values.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "sim/world.h"

namespace testbed::sim {

struct ThermalDriftOptions {
  double expansion_per_K = 23e-6;   ///< α, linear expansion of the links (1/K)
  double delta_K = 0.0;             ///< ΔT_end, the warm-up's final temperature rise
  double time_constant_s = 1800.0;  ///< τ; 0: the whole rise at t0
};

class ThermalDrift {
 public:
  /// Every body below the robot's base body and every site on them.
  ThermalDrift(const World& world, const RobotBinding& robot, const ThermalDriftOptions& options);

  /// α·ΔT(t): the relative growth of every link at world time `t_s`.
  double Growth(double t_s) const;
  /// Scales the link offsets and sites for the world's current time. A link
  /// pose another hook rewrote since the last call is taken as the new
  /// unscaled one; one left as this wrote it is scaled from the kept one.
  void Apply(World& world);
  /// Registers Apply as a kinematics hook of `world` (keeps `self` alive).
  static void Install(World& world, std::shared_ptr<ThermalDrift> self);

 private:
  ThermalDriftOptions options_;
  double t0_s_;
  std::vector<int> bodies_, sites_;
  std::vector<Eigen::Vector3d> body_pos_, written_, site_pos_;
};

}  // namespace testbed::sim
