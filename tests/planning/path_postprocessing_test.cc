// Seed 001's shortcutting and Bézier smoothing on a 2-D point robot among
// discs (the seed's own setting): shortcutting never lengthens a path and
// keeps it valid; smoothing re-checks every curve and falls back where one
// would collide.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "planning/path_postprocessing.h"

namespace testbed::planning {
namespace {

struct Disc {
  Eigen::Vector2d c;
  double r;
};

StateValidityFn Free(std::vector<Disc> discs) {
  return [discs](const Eigen::VectorXd& q) {
    for (const Disc& d : discs) {
      if ((q.head<2>() - d.c).norm() <= d.r) return false;
    }
    return true;
  };
}

Eigen::VectorXd P2(double x, double y) {
  Eigen::VectorXd q(2);
  q << x, y;
  return q;
}

// Checks a path at a resolution 10× finer than the processing used.
bool PathIsValid(const JointPath& path, const StateValidityFn& valid) {
  for (size_t k = 1; k < path.size(); ++k) {
    if (!SegmentIsValid(path[k - 1], path[k], 0.001, valid)) return false;
  }
  return true;
}

// A random valid zig-zag from (0, 0) to (1, 0) around a disc at (0.5, 0):
// waypoints above the disc, each segment valid.
JointPath RandomDetour(std::mt19937_64& rng, const StateValidityFn& valid) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    JointPath path = {P2(0, 0)};
    for (int k = 1; k <= 8; ++k)
      path.push_back(P2(k / 9.0 + 0.05 * (u(rng) - 0.5), 0.3 + 0.4 * u(rng)));
    path.push_back(P2(1, 0));
    if (PathIsValid(path, valid)) return path;
  }
}

TEST(ShortcutTest, NeverLengthensAndStaysValid) {
  // Shortcuts are checked every 0.01 against a disc inflated by 1 mm; a chord
  // between free samples 0.01 apart can enter a disc of radius 0.2 by at most
  // 0.01²/(8·0.2) ≈ 0.06 mm, so the result is valid for the true disc at any
  // resolution.
  const StateValidityFn valid = Free({{Eigen::Vector2d(0.5, 0.0), 0.2}});
  const StateValidityFn inflated = Free({{Eigen::Vector2d(0.5, 0.0), 0.201}});
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    const JointPath raw = RandomDetour(rng, inflated);
    ShortcutStats stats;
    ShortcutOptions options;
    options.resolution_rad = 0.01;
    const JointPath shortcut = ShortcutPath(raw, inflated, rng, options, &stats);
    EXPECT_LE(PathLength(shortcut), PathLength(raw) + 1e-12);
    EXPECT_TRUE(PathIsValid(shortcut, valid));
    EXPECT_EQ(shortcut.front(), raw.front());
    EXPECT_EQ(shortcut.back(), raw.back());
    EXPECT_GT(stats.accepted, 0);
    // The optimum hugs the disc: length 2·√(0.5² − 0.2²)·… ≥ the straight
    // line 1.0; 200 shortcuts get well below the zig-zag's length.
    EXPECT_LT(PathLength(shortcut), 0.8 * PathLength(raw));
    EXPECT_GT(PathLength(shortcut), 1.0);
  }
}

TEST(ShortcutTest, FreeSpaceCollapsesToNearlyStraight) {
  const StateValidityFn valid = Free({});
  std::mt19937_64 rng(3);
  const JointPath raw = {P2(0, 0),     P2(0.2, 0.5),  P2(0.4, -0.5),
                         P2(0.6, 0.5), P2(0.8, -0.5), P2(1, 0)};
  const JointPath shortcut = ShortcutPath(raw, valid, rng);
  EXPECT_LT(PathLength(shortcut), 1.02);
}

TEST(BezierTest, SmoothsEveryCornerInFreeSpaceAndShortens) {
  const StateValidityFn valid = Free({});
  const JointPath corner = {P2(0, 0), P2(1, 0), P2(1, 1)};
  BezierStats stats;
  const JointPath smooth = BezierSmooth(corner, valid, {}, &stats);
  EXPECT_EQ(stats.corners, 1);
  EXPECT_EQ(stats.smoothed, 1);
  EXPECT_EQ(stats.fallbacks, 0);
  EXPECT_LT(PathLength(smooth), PathLength(corner));
  EXPECT_EQ(smooth.front(), corner.front());
  EXPECT_EQ(smooth.back(), corner.back());
  // The corner itself is cut: no sample is closer than 0.1 to it.
  double closest = 1e9;
  for (const auto& q : smooth) closest = std::min(closest, (q - corner[1]).norm());
  EXPECT_GT(closest, 0.1);
  // Quadratic Bézier with d = 0.45: B(½) = ¼P0 + ½b + ¼P2 lies d·√2/4 from
  // the corner along the diagonal.
  EXPECT_NEAR(closest, 0.45 * std::sqrt(2.0) / 4.0, 2e-3);
}

TEST(BezierTest, ShrinksOrFallsBackWhereACurveWouldCollide) {
  const JointPath corner = {P2(0, 0), P2(1, 0), P2(1, 1)};
  // A disc just inside the corner: the full blend (apex 0.16 from the corner)
  // hits it; halving the blend clears it.
  const StateValidityFn near = Free({{Eigen::Vector2d(0.85, 0.15), 0.08}});
  ASSERT_TRUE(PathIsValid(corner, near));
  BezierStats stats;
  JointPath smooth = BezierSmooth(corner, near, {}, &stats);
  EXPECT_EQ(stats.smoothed, 0);
  EXPECT_EQ(stats.shrunk + stats.fallbacks, 1);
  EXPECT_TRUE(PathIsValid(smooth, near));
  EXPECT_LE(PathLength(smooth), PathLength(corner) + 1e-12);
  // Two discs inside the corner, clear of both legs, that every blend
  // distance tried (0.45, 0.225, 0.1125, 0.05625) runs into: the corner stays.
  const StateValidityFn tight =
      Free({{Eigen::Vector2d(0.93, 0.07), 0.065}, {Eigen::Vector2d(0.985, 0.015), 0.012}});
  ASSERT_TRUE(PathIsValid(corner, tight));
  smooth = BezierSmooth(corner, tight, {}, &stats);
  EXPECT_EQ(stats.fallbacks, 1);
  EXPECT_TRUE(PathIsValid(smooth, tight));
  EXPECT_NEAR(PathLength(smooth), 2.0, 1e-12);
}

TEST(BezierTest, ShortcutThenSmoothStaysValidOnRandomDetours) {
  const StateValidityFn valid =
      Free({{Eigen::Vector2d(0.5, 0.0), 0.2}, {Eigen::Vector2d(0.5, 0.6), 0.1}});
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    JointPath raw;
    for (;;) {
      raw = RandomDetour(rng, Free({{Eigen::Vector2d(0.5, 0.0), 0.2}}));
      if (PathIsValid(raw, valid)) break;
    }
    ShortcutOptions options;
    options.resolution_rad = 0.002;
    const JointPath shortcut = ShortcutPath(raw, valid, rng, options);
    BezierOptions bezier;
    bezier.resolution_rad = 0.002;
    const JointPath smooth = BezierSmooth(shortcut, valid, bezier);
    EXPECT_TRUE(PathIsValid(smooth, valid));
    EXPECT_LE(PathLength(smooth), PathLength(shortcut) + 1e-12);
  }
}

}  // namespace
}  // namespace testbed::planning
