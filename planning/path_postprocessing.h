#pragma once
// Post-processing of planned joint paths (seed 001, "path shortening" and
// "smoothing using Bézier curve"): random shortcutting, then corner blending
// with quadratic Bézier curves re-checked for collision, with a fallback to
// the sharp corner where a blended piece collides.

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planning/joint_space_planner.h"

namespace testbed::planning {

using JointPath = std::vector<Eigen::VectorXd>;

/// Σ ‖q_{k+1} − q_k‖ (rad), the Euclidean joint-space length OMPL minimises.
double PathLength(const JointPath& path);

/// True if every point of the straight segment [a, b] sampled at most
/// `resolution_rad` apart (ends included) is valid.
bool SegmentIsValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution_rad,
                    const StateValidityFn& is_valid);

/// The point at arc length s along `path` (clamped to [0, length]).
Eigen::VectorXd PointAtArcLength(const JointPath& path, double s);

struct ShortcutOptions {
  int iterations = 200;  ///< "maxrep" of seed 001's PATH_SHORTCUTTING
  double resolution_rad = 0.02;
};

struct ShortcutStats {
  int attempts = 0;
  int accepted = 0;
};

/// Seed 001's PATH_SHORTCUTTING: repeatedly pick two random arc lengths
/// t1 < t2 (from `rng`) and, if the straight segment [q(t1), q(t2)] is
/// collision-free, replace the portion between them by it. By the triangle
/// inequality the length never grows; the endpoints are kept.
JointPath ShortcutPath(const JointPath& path, const StateValidityFn& is_valid, std::mt19937_64& rng,
                       const ShortcutOptions& options = {}, ShortcutStats* stats = nullptr);

struct BezierOptions {
  /// Each corner is blended over this fraction of the shorter adjacent
  /// segment (≤ 0.5, so that neighbouring blends never overlap).
  double blend_fraction = 0.45;
  /// Blend distances tried in turn, each half the previous, before falling
  /// back to the sharp corner.
  int retries = 3;
  /// Joint-space spacing of the points sampled along each curve (rad).
  double sample_spacing_rad = 0.01;
  double resolution_rad = 0.02;  ///< collision re-check resolution
};

struct BezierStats {
  int corners = 0;    ///< interior waypoints
  int smoothed = 0;   ///< blended at the full blend distance
  int shrunk = 0;     ///< blended after halving the blend distance
  int fallbacks = 0;  ///< kept sharp because every blend collided
};

/// Replaces each interior waypoint b (neighbours a, c) by the quadratic
/// Bézier B(u) = (1−u)² P0 + 2u(1−u) b + u² P2 with P0 = b − d·(b−a)/‖b−a‖,
/// P2 = b + d·(c−b)/‖c−b‖, sampled densely. Each curve (with the straight
/// pieces joining it) is re-checked at `resolution_rad`; a colliding curve is
/// retried with d/2, d/4, … and otherwise the corner is kept. The result is
/// never longer than the input (a Bézier arc is shorter than its control
/// polygon) and collision-free at the check resolution.
JointPath BezierSmooth(const JointPath& path, const StateValidityFn& is_valid,
                       const BezierOptions& options = {}, BezierStats* stats = nullptr);

}  // namespace testbed::planning
