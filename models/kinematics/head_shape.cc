#include "models/kinematics/head_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace testbed::models {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

HeadShape MakeYumiHead() {
  HeadShape h;
  h.skull_semi_axes = Eigen::Vector3d(0.092, 0.078, 0.12);
  h.plates = {
      {{0.095, 0.0, 0.04}, {0.002, 0.045, 0.045}},   // front: sensors 0, 1
      {{0.0, 0.081, 0.04}, {0.045, 0.002, 0.045}},   // left: sensors 2, 3
      {{0.0, -0.081, 0.04}, {0.045, 0.002, 0.045}},  // right: sensors 4, 5
      {{0.02, 0.0, 0.125}, {0.045, 0.045, 0.002}},   // top: sensor 6
  };
  // The plates' centres lie 0.04 m above the skull's centre.
  h.X_PH_design.translation() = Eigen::Vector3d(0.0, 0.0, -0.04);
  return h;
}

// Entry distance of the ray o + s·u into the ellipsoid Σ (x_i/a_i)² = 1.
double RayToEllipsoid(const Eigen::Vector3d& a, const Eigen::Vector3d& o,
                      const Eigen::Vector3d& u) {
  const Eigen::Vector3d os = o.cwiseQuotient(a);
  const Eigen::Vector3d us = u.cwiseQuotient(a);
  const double A = us.squaredNorm();
  const double B = 2.0 * os.dot(us);
  const double C = os.squaredNorm() - 1.0;
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return kInf;
  const double root = std::sqrt(disc);
  const double s0 = (-B - root) / (2.0 * A);
  const double s1 = (-B + root) / (2.0 * A);
  if (s0 >= 0.0) return s0;
  return s1 >= 0.0 ? s1 : kInf;
}

// Entry distance into an axis-aligned box (slab method).
double RayToBox(const HeadShape::Plate& b, const Eigen::Vector3d& o, const Eigen::Vector3d& u) {
  double near = -kInf;
  double far = kInf;
  for (int i = 0; i < 3; ++i) {
    const double lo = b.center_H[i] - b.half_size[i];
    const double hi = b.center_H[i] + b.half_size[i];
    if (std::abs(u[i]) < 1e-15) {
      if (o[i] < lo || o[i] > hi) return kInf;
      continue;
    }
    double t0 = (lo - o[i]) / u[i];
    double t1 = (hi - o[i]) / u[i];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return kInf;
  }
  if (far < 0.0) return kInf;
  return near >= 0.0 ? near : far;
}

}  // namespace

const HeadShape& YumiHeadShape() {
  static const HeadShape h = MakeYumiHead();
  return h;
}

HeadHit CastRayAtHead(const HeadShape& shape, const Eigen::Isometry3d& X_PH,
                      const Eigen::Vector3d& p_P, const Eigen::Vector3d& u_P, double max_range_m) {
  const Eigen::Matrix3d R_HP = X_PH.linear().transpose();
  const Eigen::Vector3d o = R_HP * (p_P - X_PH.translation());
  const Eigen::Vector3d u = R_HP * u_P;
  HeadHit hit{RayToEllipsoid(shape.skull_semi_axes, o, u), 0};
  for (size_t k = 0; k < shape.plates.size(); ++k) {
    const double s = RayToBox(shape.plates[k], o, u);
    if (s < hit.distance_m) hit = {s, 1 + static_cast<int>(k)};
  }
  if (!(hit.distance_m <= max_range_m)) hit = {kInf, -1};
  return hit;
}

double RayToHead(const HeadShape& shape, const Eigen::Isometry3d& X_PH,
                 const Eigen::Vector3d& p_P, const Eigen::Vector3d& u_P, double max_range_m) {
  return CastRayAtHead(shape, X_PH, p_P, u_P, max_range_m).distance_m;
}

}  // namespace testbed::models
