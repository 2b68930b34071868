#pragma once
// Scripted motion of the head the platform follows (seed 004 §3.4, §4.3: the
// styrofoam head was moved "along a predetermined path", translations and
// rotations about each axis). Offsets from the head's start pose, expressed
// in the start frame, through waypoints joined by quintic blends (at rest at
// every waypoint). Sim-side truth: only the world and the scoring see it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace testbed::sim {

/// A head motion as offsets from the head's start pose, in the start frame.
class HeadTrajectory {
 public:
  using Offset6 = Eigen::Matrix<double, 6, 1>;  ///< dx, dy, dz (m), rotation vector (rad)
  virtual ~HeadTrajectory() = default;

  virtual double duration_s() const = 0;
  /// Offset at time t (clamped to [0, duration]).
  virtual Offset6 OffsetAt(double t_s) const = 0;
  /// X_H0_H(t): translation then the rotation vector's rotation.
  Eigen::Isometry3d PoseAt(double t_s) const;
};

/// Quintic blend s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ of τ clamped to [0, 1].
double QuinticBlend(double tau);

class HeadPath : public HeadTrajectory {
 public:
  /// `waypoints` (≥ 2) and one duration (> 0) per segment; throws
  /// std::invalid_argument otherwise.
  HeadPath(std::vector<Offset6> waypoints, std::vector<double> durations_s);

  double duration_s() const override { return total_s_; }
  Offset6 OffsetAt(double t_s) const override;

 private:
  std::vector<Offset6> waypoints_;
  std::vector<double> durations_s_;
  double total_s_ = 0.0;
};

}  // namespace testbed::sim
