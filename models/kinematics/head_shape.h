#pragma once
// Surface model of the head the camera platform follows (seed 004 §2.7: the
// ToF sensors look at flat plates fixed to the head; §5 notes that the flat-
// surface formulas fail once the rays leave the plates). In a TMS session
// this is the subject's head model from the MRI scan with the plates
// registered to it; here it is the head of models/yumi_head.xml, which
// tests/control/head_shape_fit_test.cc checks against the MJCF geoms. The
// estimator sees only this model, the platform design and the ranges.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace testbed::models {

struct HeadShape {
  /// A flat plate: an axis-aligned box in the head frame H.
  struct Plate {
    Eigen::Vector3d center_H = Eigen::Vector3d::Zero();
    Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  };
  Eigen::Vector3d skull_semi_axes = Eigen::Vector3d::Zero();  ///< ellipsoid centred at H
  std::vector<Plate> plates;
  /// The plate each ToF sensor is registered on (index into `plates`): the
  /// pose is measurable only while every ray meets its own plate.
  std::array<int, 7> sensor_plate = {0, 0, 1, 1, 2, 2, 3};
  /// The head frame in the platform frame when the head sits where the
  /// design puts it (the plates in the semicircle plane): the origin of the
  /// pose the estimator fits.
  Eigen::Isometry3d X_PH_design = Eigen::Isometry3d::Identity();
};

/// The head of models/yumi_head.xml under the YuMi's camera platform.
const HeadShape& YumiHeadShape();

/// Where a ray meets the head: its distance (+∞: no hit within range) and
/// the part it meets first (−1: none, 0: the skull, 1 + k: plate k).
struct HeadHit {
  double distance_m = 0.0;
  int part = -1;
};
HeadHit CastRayAtHead(const HeadShape& shape, const Eigen::Isometry3d& X_PH,
                      const Eigen::Vector3d& p_P, const Eigen::Vector3d& u_P, double max_range_m);

/// Distance along the ray p + s·u (platform frame, u unit) to the head's
/// surface when the head frame is at X_PH, or +∞ if the ray misses it
/// within max_range_m. Rays starting inside a shape see its far side, as a
/// ToF sensor would not: callers keep the sensors outside the head.
double RayToHead(const HeadShape& shape, const Eigen::Isometry3d& X_PH,
                 const Eigen::Vector3d& p_P, const Eigen::Vector3d& u_P, double max_range_m);

}  // namespace testbed::models
