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

#include "models/instruments/laser_tracker_datasheet.h"
#include "sim/world.h"

namespace testbed::sim {

// The datasheet (models/instruments/laser_tracker_datasheet.h), by the names
// the world's code uses.
using models::CartesianCovariance;
using models::LaserTrackerOptions;
using models::ReflectorType;
using models::SphericalToCartesian;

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

/// A tracker's systematic errors (the truth of one instrument on one day;
/// the datasheet an estimator sees holds only the noise): the ADM's zero
/// offset, a range scale error (air refraction from a wrong temperature:
/// about 0.93 ppm per kelvin, Edlén's equation) and each angle encoder's
/// second-harmonic error (an encoder's eccentricity is calibrated out; what
/// remains repeats twice per turn).
struct TrackerSystematics {
  double distance_offset_m = 0.0;
  double scale_ppm = 0.0;
  double azimuth_error_rad = 0.0;  ///< amplitude of the 2nd harmonic in azimuth
  double azimuth_phase_rad = 0.0;
  double elevation_error_rad = 0.0;  ///< amplitude of the 2nd harmonic in elevation
  double elevation_phase_rad = 0.0;
};

class LaserTracker {
 public:
  /// A station at X_WS (the truth: it has no getter, so code holding the
  /// tracker cannot read where it really stands). Throws
  /// std::invalid_argument on invalid options.
  LaserTracker(const Eigen::Isometry3d& X_WS, const LaserTrackerOptions& options,
               std::uint64_t seed, const TrackerSystematics& systematics = {});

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
  TrackerSystematics systematics_;
  std::mt19937_64 rng_;
  int blocked_ = 0;
  int outside_acceptance_ = 0;
  int out_of_range_ = 0;
};

}  // namespace testbed::sim
