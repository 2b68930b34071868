#include "sim/render/auto_framing.h"

#include <algorithm>
#include <cmath>

namespace testbed::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRingBalls = 16;

// The swept base whose subtree holds `body`, or -1.
int SweptBaseOf(const mjModel* m, int body, const std::vector<int>& bases) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (std::find(bases.begin(), bases.end(), b) != bases.end()) return b;
  }
  return -1;
}

double Dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::vector<FramedBall> VisibleBalls(const mjModel* m, const mjData* d,
                                     const std::vector<int>& swept_bases, const Overlay& overlay) {
  std::vector<FramedBall> balls;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_group[g] > 2 || m->geom_rgba[4 * g + 3] == 0.0f)
      continue;
    const double* c = d->geom_xpos + 3 * g;
    const double r = m->geom_rbound[g];
    const int base = SweptBaseOf(m, m->geom_bodyid[g], swept_bases);
    if (base < 0) {
      balls.push_back({{c[0], c[1], c[2]}, r});
      continue;
    }
    // The ring a rotation about the base's vertical axis sweeps.
    const double* o = d->xpos + 3 * base;
    const double ring = std::hypot(c[0] - o[0], c[1] - o[1]);
    for (int k = 0; k < kRingBalls; ++k) {
      const double phi = 2.0 * kPi * k / kRingBalls;
      balls.push_back({{o[0] + ring * std::cos(phi), o[1] + ring * std::sin(phi), c[2]}, r});
    }
  }
  for (const Marker& marker : overlay.markers) balls.push_back({marker.pos, marker.radius});
  for (const Polyline& line : overlay.polylines) {
    for (const auto& p : line.points) balls.push_back({p, 0.0});
  }
  return balls;
}

FreeCamera FramingCamera(const mjModel* m, const std::vector<FramedBall>& balls,
                         const FramingRequest& request) {
  FreeCamera camera;
  camera.azimuth_deg = request.azimuth_deg;
  camera.elevation_deg = request.elevation_deg;
  camera.lookat = request.lookat.value_or(std::array<double, 3>{0.0, 0.0, 0.0});
  camera.distance = request.distance.value_or(2.0);
  if (balls.empty()) return camera;
  // MuJoCo's free camera: forward (cos e cos a, cos e sin a, sin e), up
  // (-sin e cos a, -sin e sin a, cos e), right = forward x up.
  const double a = request.azimuth_deg * kPi / 180.0, e = request.elevation_deg * kPi / 180.0;
  const double f[3] = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  const double u[3] = {-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
  const double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                       f[0] * u[1] - f[1] * u[0]};
  if (!request.lookat) {
    // Centred on the image plane: the middle of the balls' extents along
    // right, up and forward.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const FramedBall& b : balls) {
      const double along[3] = {Dot(b.centre.data(), r), Dot(b.centre.data(), u),
                               Dot(b.centre.data(), f)};
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], along[i] - b.radius);
        hi[i] = std::max(hi[i], along[i] + b.radius);
      }
    }
    for (int i = 0; i < 3; ++i) {
      camera.lookat[i] =
          0.5 * ((lo[0] + hi[0]) * r[i] + (lo[1] + hi[1]) * u[i] + (lo[2] + hi[2]) * f[i]);
    }
  }
  if (request.distance) return camera;
  const double fill = 1.0 - 2.0 * request.margin;
  const double tan_v = std::tan(0.5 * m->vis.global.fovy * kPi / 180.0) * fill;
  const double tan_h = tan_v * request.aspect;
  // A ball at p (relative to the look-at) sits at depth distance + p.f and
  // needs |p.r| + radius <= depth tan_h and |p.u| + radius <= depth tan_v.
  double distance = 0.0;
  for (const FramedBall& b : balls) {
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = b.centre[i] - camera.lookat[i];
    const double need = std::max((std::abs(Dot(p, r)) + b.radius) / tan_h,
                                 (std::abs(Dot(p, u)) + b.radius) / tan_v);
    distance = std::max(distance, need - Dot(p, f) + b.radius);
  }
  camera.distance = std::max(distance, 0.1);
  return camera;
}

}  // namespace testbed::sim
