#pragma once
// Decorations drawn on top of the simulated scene: beams, paths, markers,
// and text in the frame's corners.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace testbed::sim {

/// How Polyline::width is interpreted.
enum class LineWidthUnit {
  /// Screen pixels: drawn as unlit OpenGL lines (mjGEOM_LINE), so the line
  /// keeps its on-screen width at any distance; good for beams and rays.
  kPixels,
  /// Metres: drawn as lit capsule tubes (mjGEOM_CAPSULE) whose diameter is
  /// `width`, so they shrink with distance and are occluded like solid objects.
  kMeters,
};

/// A connected chain of straight segments through `points` (world frame, m).
/// Fewer than two points draw nothing. Each segment becomes one scene geom.
struct Polyline {
  std::vector<std::array<double, 3>> points;          ///< world frame, m
  std::array<float, 4> rgba{1.0f, 0.0f, 0.0f, 1.0f};  ///< colour, each in [0, 1]
  double width = 2.0;                                 ///< see width_unit (> 0)
  LineWidthUnit width_unit = LineWidthUnit::kPixels;
};

/// A small sphere, e.g. a target, a waypoint or a measured point.
struct Marker {
  std::array<double, 3> pos{0.0, 0.0, 0.0};           ///< centre, world frame, m
  double radius = 0.01;                               ///< m (> 0)
  std::array<float, 4> rgba{1.0f, 1.0f, 0.0f, 1.0f};  ///< colour, each in [0, 1]
};

/// Text drawn over the finished frame with MuJoCo's own font (mjr_overlay):
/// one block per corner, lines separated by '\n', on MuJoCo's translucent
/// backing. An empty string draws nothing in that corner.
struct TextOverlay {
  std::string top_left;
  std::string top_right;
  std::string bottom_left;
  std::string bottom_right;

  bool empty() const {
    return top_left.empty() && top_right.empty() && bottom_left.empty() && bottom_right.empty();
  }
};

/// Everything a caller can add to a frame. Overlay geoms are appended to the
/// MuJoCo scene after the model's own geoms, so they are depth-tested against
/// the scene (hidden behind walls) like any other geometry. The renderer's
/// scene has a fixed capacity (OffscreenRenderer::Options::max_scene_geoms);
/// if the model's geoms plus GeomCount() do not fit, Render throws
/// std::length_error rather than silently dropping anything.
struct Overlay {
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  /// Show MuJoCo's own rangefinder rays (mjVIS_RANGEFINDER): a line from each
  /// rangefinder site along its +z axis, as long as the measured distance, so
  /// the mjData must hold current sensor values (after mj_forward/mj_step).
  bool show_rangefinder_rays = false;
  /// Drawn in screen space after the scene, so never hidden by geometry.
  TextOverlay text;

  /// Number of scene geoms this overlay adds (one per segment and marker).
  std::size_t GeomCount() const {
    std::size_t n = markers.size();
    for (const Polyline& p : polylines) {
      if (p.points.size() >= 2) n += p.points.size() - 1;
    }
    return n;
  }
};

}  // namespace testbed::sim
