#include "models/instruments/laser_tracker_datasheet.h"

#include <cmath>

namespace testbed::models {

bool LaserTrackerOptions::IsValid(std::string* why) const {
  if (distance_sigma_m < 0 || distance_sigma_ppm < 0 || azimuth_sigma_rad < 0 ||
      elevation_sigma_rad < 0) {
    *why = "noise standard deviations must be >= 0";
    return false;
  }
  if (!(acceptance_half_angle_rad > 0 && acceptance_half_angle_rad <= 3.14159265358979323846 / 2)) {
    *why = "acceptance half-angle must be in (0, 90] degrees";
    return false;
  }
  if (!(max_range_m > 0)) {
    *why = "max range must be > 0";
    return false;
  }
  return true;
}

Eigen::Vector3d SphericalToCartesian(double r, double azimuth, double elevation) {
  return r * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                             std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

Eigen::Matrix3d CartesianCovariance(const LaserTrackerOptions& noise, const Eigen::Vector3d& p_S) {
  const double r = p_S.norm();
  const double az = std::atan2(p_S.y(), p_S.x());
  const double el = std::asin(p_S.z() / r);
  // Columns: ∂p/∂r, ∂p/∂az, ∂p/∂el.
  Eigen::Matrix3d J;
  J.col(0) = SphericalToCartesian(1.0, az, el);
  J.col(1) = r * Eigen::Vector3d(-std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), 0.0);
  J.col(2) =
      r * Eigen::Vector3d(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  const double sr = noise.distance_sigma_m + noise.distance_sigma_ppm * 1e-6 * r;
  const Eigen::Vector3d var(sr * sr, noise.azimuth_sigma_rad * noise.azimuth_sigma_rad,
                            noise.elevation_sigma_rad * noise.elevation_sigma_rad);
  return J * var.asDiagonal() * J.transpose();
}

}  // namespace testbed::models
