#pragma once
// A laser tracker's datasheet as plain data: its noise, reflector type,
// acceptance cone and range, and the Cartesian covariance of a reading that
// follows from them. What an estimator may know of the instrument (the
// station pose is not part of it); the simulated tracker (sim/laser_tracker.h)
// draws its readings from the same figures.

#include <string>

#include <Eigen/Core>

namespace testbed::models {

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

/// Spherical → Cartesian in the station frame, and the Cartesian covariance of
/// a reading at that point for the given noise (first-order propagation).
Eigen::Vector3d SphericalToCartesian(double r, double azimuth, double elevation);
Eigen::Matrix3d CartesianCovariance(const LaserTrackerOptions& noise, const Eigen::Vector3d& p_S);

}  // namespace testbed::models
