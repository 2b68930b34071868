#include "planning/path_postprocessing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::planning {
namespace {

// Cumulative arc length at each waypoint.
std::vector<double> ArcLengths(const JointPath& path) {
  std::vector<double> s(path.size(), 0.0);
  for (size_t k = 1; k < path.size(); ++k) s[k] = s[k - 1] + (path[k] - path[k - 1]).norm();
  return s;
}

void RemoveDuplicates(JointPath* path) {
  JointPath out;
  for (const Eigen::VectorXd& q : *path) {
    if (out.empty() || (q - out.back()).norm() > 1e-12) out.push_back(q);
  }
  if (out.size() == 1 && path->size() > 1) out.push_back(path->back());
  *path = std::move(out);
}

}  // namespace

double PathLength(const JointPath& path) {
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

bool SegmentIsValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution_rad,
                    const StateValidityFn& is_valid) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution_rad)));
  for (int k = 0; k <= steps; ++k) {
    const double u = static_cast<double>(k) / steps;
    if (!is_valid(a + u * (b - a))) return false;
  }
  return true;
}

Eigen::VectorXd PointAtArcLength(const JointPath& path, double s) {
  if (path.empty()) throw std::invalid_argument("PointAtArcLength: empty path");
  if (s <= 0.0) return path.front();
  double acc = 0.0;
  for (size_t k = 1; k < path.size(); ++k) {
    const double len = (path[k] - path[k - 1]).norm();
    if (acc + len >= s && len > 0.0)
      return path[k - 1] + ((s - acc) / len) * (path[k] - path[k - 1]);
    acc += len;
  }
  return path.back();
}

JointPath ShortcutPath(const JointPath& input, const StateValidityFn& is_valid,
                       std::mt19937_64& rng, const ShortcutOptions& options, ShortcutStats* stats) {
  JointPath path = input;
  RemoveDuplicates(&path);
  ShortcutStats local;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int rep = 0; rep < options.iterations && path.size() > 2; ++rep) {
    const std::vector<double> s = ArcLengths(path);
    const double total = s.back();
    double t1 = unit(rng) * total;
    double t2 = unit(rng) * total;
    if (t1 > t2) std::swap(t1, t2);
    // Segment index containing each arc length.
    const size_t i1 = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), t1) - s.begin()) - 1;
    const size_t i2 = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), t2) - s.begin()) - 1;
    if (i1 >= path.size() - 1 || i2 <= i1) continue;  // same segment: nothing to gain
    ++local.attempts;
    const Eigen::VectorXd a = PointAtArcLength(path, t1);
    const Eigen::VectorXd b = PointAtArcLength(path, t2);
    // Only accept a strict improvement of the replaced portion.
    const double old_length = (t2 - t1);
    if ((b - a).norm() >= old_length - 1e-12) continue;
    if (!SegmentIsValid(a, b, options.resolution_rad, is_valid)) continue;
    JointPath next;
    next.insert(next.end(), path.begin(), path.begin() + static_cast<long>(i1) + 1);
    next.push_back(a);
    next.push_back(b);
    next.insert(next.end(), path.begin() + static_cast<long>(i2) + 1, path.end());
    RemoveDuplicates(&next);
    path = std::move(next);
    ++local.accepted;
  }
  if (stats != nullptr) *stats = local;
  return path;
}

JointPath BezierSmooth(const JointPath& input, const StateValidityFn& is_valid,
                       const BezierOptions& options, BezierStats* stats) {
  if (!(options.blend_fraction > 0.0 && options.blend_fraction <= 0.5)) {
    throw std::invalid_argument("BezierSmooth: blend_fraction must be in (0, 0.5]");
  }
  JointPath path = input;
  RemoveDuplicates(&path);
  BezierStats local;
  if (path.size() < 3) {
    if (stats != nullptr) *stats = local;
    return path;
  }
  JointPath out;
  out.push_back(path.front());
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    ++local.corners;
    const Eigen::VectorXd& a = path[k - 1];
    const Eigen::VectorXd& b = path[k];
    const Eigen::VectorXd& c = path[k + 1];
    const double la = (b - a).norm();
    const double lc = (c - b).norm();
    const Eigen::VectorXd ua = (b - a) / la;
    const Eigen::VectorXd uc = (c - b) / lc;
    double d = options.blend_fraction * std::min(la, lc);
    bool done = false;
    for (int attempt = 0; attempt <= options.retries && !done; ++attempt, d *= 0.5) {
      const Eigen::VectorXd p0 = b - d * ua;
      const Eigen::VectorXd p2 = b + d * uc;
      // The control polygon is 2d long; sample the curve finely along it.
      const int m = std::max(4, static_cast<int>(std::ceil(2.0 * d / options.sample_spacing_rad)));
      JointPath curve;
      curve.reserve(static_cast<size_t>(m) + 1);
      for (int i = 0; i <= m; ++i) {
        const double u = static_cast<double>(i) / m;
        curve.push_back((1 - u) * (1 - u) * p0 + 2 * u * (1 - u) * b + u * u * p2);
      }
      // Re-check the straight piece into the curve and the curve itself.
      bool ok = SegmentIsValid(out.back(), p0, options.resolution_rad, is_valid);
      for (int i = 0; ok && i < m; ++i)
        ok = SegmentIsValid(curve[i], curve[i + 1], options.resolution_rad, is_valid);
      if (!ok) continue;
      out.insert(out.end(), curve.begin(), curve.end());
      if (attempt == 0)
        ++local.smoothed;
      else
        ++local.shrunk;
      done = true;
    }
    if (!done) {
      // Fallback: the original sharp corner (its straight pieces were valid).
      out.push_back(b);
      ++local.fallbacks;
    }
  }
  out.push_back(path.back());
  RemoveDuplicates(&out);
  if (stats != nullptr) *stats = local;
  return out;
}

}  // namespace testbed::planning
