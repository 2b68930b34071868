#include "sim/laser_tracker.h"

#include <cmath>
#include <stdexcept>

namespace testbed::sim {

Eigen::Vector3d TrackerReading::Cartesian() const {
  return SphericalToCartesian(distance_m, azimuth_rad, elevation_rad);
}

LaserTracker::LaserTracker(const Eigen::Isometry3d& X_WS, const LaserTrackerOptions& options,
                           std::uint64_t seed, const TrackerSystematics& systematics)
    : X_WS_(X_WS), options_(options), systematics_(systematics), rng_(seed) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("laser tracker: " + why);
}

TrackerReading LaserTracker::Measure(const World& world, int site) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  TrackerReading reading;
  const Eigen::Vector3d p_W(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                            d->site_xpos[3 * site + 2]);
  const Eigen::Vector3d o_W = X_WS_.translation();
  const Eigen::Vector3d beam = p_W - o_W;
  const double range = beam.norm();
  if (range > options_.max_range_m) {
    ++out_of_range_;
    reading.status = TrackerReading::Status::kOutOfRange;
    return reading;
  }
  // Line of sight: the first geom along the beam must not come before the
  // reflector (1 mm of slack for the reflector's own nest).
  const Eigen::Vector3d u = beam / range;
  mjtNum pnt[3] = {o_W.x(), o_W.y(), o_W.z()};
  mjtNum vec[3] = {u.x(), u.y(), u.z()};
  int geom = -1;
  const mjtNum hit = mj_ray(m, d, pnt, vec, nullptr, 1, -1, &geom);
  if (hit >= 0 && hit < range - 1e-3) {
    ++blocked_;
    reading.status = TrackerReading::Status::kBlocked;
    return reading;
  }
  if (options_.reflector == ReflectorType::kStaticReflector) {
    const Eigen::Vector3d normal(d->site_xmat[9 * site + 2], d->site_xmat[9 * site + 5],
                                 d->site_xmat[9 * site + 8]);
    if (normal.dot(-u) < std::cos(options_.acceptance_half_angle_rad)) {
      ++outside_acceptance_;
      reading.status = TrackerReading::Status::kOutsideAcceptance;
      return reading;
    }
  }
  const Eigen::Vector3d p_S = X_WS_.inverse() * p_W;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double r = p_S.norm();
  const double sr = options_.distance_sigma_m + options_.distance_sigma_ppm * 1e-6 * r;
  const TrackerSystematics& e = systematics_;
  const double azimuth = std::atan2(p_S.y(), p_S.x()), elevation = std::asin(p_S.z() / r);
  reading.distance_m = r * (1.0 + 1e-6 * e.scale_ppm) + e.distance_offset_m + sr * unit(rng_);
  reading.azimuth_rad = azimuth +
                        e.azimuth_error_rad * std::sin(2.0 * azimuth + e.azimuth_phase_rad) +
                        options_.azimuth_sigma_rad * unit(rng_);
  reading.elevation_rad =
      elevation + e.elevation_error_rad * std::sin(2.0 * elevation + e.elevation_phase_rad) +
      options_.elevation_sigma_rad * unit(rng_);
  return reading;
}

}  // namespace testbed::sim
