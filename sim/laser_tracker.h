#pragma once
// A virtual laser tracker: a station somewhere in the world measuring the
// centre of reflector sites in its own frame, in spherical coordinates
// (absolute distance meter + two angle encoders), with seeded noise, a line
// of sight checked against the scene, and a static reflector's acceptance
// cone (or an active target that always faces the beam).

#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/world.h"

namespace testbed::sim {

enum class ReflectorType {
  kStaticReflector,  ///< SMR in a nest: readable only within its acceptance cone
  kActiveTarget,     ///< motorised target that turns to face the tracker
};

/// The tracker's datasheet: noise, reflector, range. What an estimator may
/// know; the station pose is not part of it.
struct LaserTrackerOptions {
  /// Distance noise σ = distance_sigma_m + distance_sigma_ppm·1e-6·r. The
  /// defaults follow the seed-002 tracker: 1.5 ppm, i.e. 3.75 µm at 2.5 m.
  double distance_sigma_m = 0.0;
  double distance_sigma_ppm = 1.5;
  /// Angle encoder noise σ (rad) for azimuth and elevation; 1.5 µrad gives
  /// the same 3.75 µm transverse at 2.5 m.
  double azimuth_sigma_rad = 1.5e-6;
  double elevation_sigma_rad = 1.5e-6;
  ReflectorType reflector = ReflectorType::kStaticReflector;
  /// Half-angle of a static reflector's acceptance cone about its site +z.
  double acceptance_half_angle_rad = 30.0 * 3.14159265358979323846 / 180.0;
  double max_range_m = 15.0;  ///< API laser tracker 3 range (seed 002)

  bool IsValid(std::string* why) const;
};

/// One reading. When `status` is not kOk the coordinates are meaningless.
struct TrackerReading {
  enum class Status { kOk, kBlocked, kOutsideAcceptance, kOutOfRange };
  Status status = Status::kOk;
  double distance_m = 0.0;
  double azimuth_rad = 0.0;    ///< about the station z axis, from x
  double elevation_rad = 0.0;  ///< above the station x-y plane
  bool ok() const { return status == Status::kOk; }
  /// The measured point in the station frame.
  Eigen::Vector3d Cartesian() const;
};

/// Spherical → Cartesian in the station frame, and the Cartesian covariance of
/// a reading at that point for the given noise (first-order propagation).
Eigen::Vector3d SphericalToCartesian(double r, double azimuth, double elevation);
Eigen::Matrix3d CartesianCovariance(const LaserTrackerOptions& noise, const Eigen::Vector3d& p_S);

class LaserTracker {
 public:
  /// A station at X_WS (the truth: it has no getter, so code holding the
  /// tracker cannot read where it really stands). Throws
  /// std::invalid_argument on invalid options.
  LaserTracker(const Eigen::Isometry3d& X_WS, const LaserTrackerOptions& options,
               std::uint64_t seed);

  const LaserTrackerOptions& options() const { return options_; }
  /// Restarts the noise sequence, so that each user of a shared tracker gets
  /// readings independent of how many readings others took before.
  void Reseed(std::uint64_t seed) { rng_.seed(seed); }

  /// Measures the centre of `site` (a reflector) in the world's current state
  /// (kinematics must be current). Counts every reading that fails.
  TrackerReading Measure(const World& world, int site);

  int blocked_count() const { return blocked_; }
  int outside_acceptance_count() const { return outside_acceptance_; }
  int out_of_range_count() const { return out_of_range_; }

 private:
  Eigen::Isometry3d X_WS_;
  LaserTrackerOptions options_;
  std::mt19937_64 rng_;
  int blocked_ = 0;
  int outside_acceptance_ = 0;
  int out_of_range_ = 0;
};

}  // namespace testbed::sim
