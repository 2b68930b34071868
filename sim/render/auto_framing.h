#pragma once
// Auto-framing: a free camera, at a given azimuth and elevation, placed so
// that the frame holds the robots, the instruments and what the overlay
// draws, as large as it fits.

#include <array>
#include <optional>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/render/camera_spec.h"
#include "sim/render/overlay.h"

namespace testbed::sim {

/// What a framed view must hold.
struct FramingRequest {
  /// Robot base bodies: each robot's geoms count as the rings they sweep
  /// about the base's vertical axis (a first-joint rotation stays in frame).
  std::vector<int> swept_bases;
  std::optional<std::array<double, 3>> lookat;  ///< fixed look-at point, else centred
  std::optional<double> distance;               ///< fixed distance, else the smallest that fits
  double azimuth_deg = 135.0;
  double elevation_deg = -20.0;
  double aspect = 4.0 / 3.0;  ///< frame width / height
  double margin = 0.05;       ///< share of the frame left free on each side
};

/// A ball the frame must hold (world frame, m).
struct FramedBall {
  std::array<double, 3> centre;
  double radius;
};

/// Every visible geom of the model (MuJoCo's default groups 0-2, not
/// transparent; planes excluded: a floor has no extent to frame) as its
/// bounding ball, a swept robot's as 16 balls on the ring it sweeps about
/// its base, and the overlay's markers and line points.
std::vector<FramedBall> VisibleBalls(const mjModel* m, const mjData* d,
                                     const std::vector<int>& swept_bases, const Overlay& overlay);

/// The camera: looking along (azimuth, elevation) at the balls' centre on
/// the image plane (or the fixed look-at), at the smallest distance (or the
/// fixed one) at which every ball falls inside the model's vertical field of
/// view (<visual><global fovy>) and the horizontal one `aspect` gives, less
/// the margin. No balls: the look-at (or the origin) at 2 m.
FreeCamera FramingCamera(const mjModel* m, const std::vector<FramedBall>& balls,
                         const FramingRequest& request);

}  // namespace testbed::sim
