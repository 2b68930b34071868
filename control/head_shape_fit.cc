#include "control/head_shape_fit.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <utility>

namespace testbed::control {
namespace {

// Up to seven rows, on the stack (the controller calls this every sample).
using RangeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;
using RangeJacobian = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 7, 6>;

Eigen::Isometry3d HeadInPlatform(const models::HeadShape& shape, const Pose6& d) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.translation() = d.head<3>();
  delta.linear() = (Eigen::AngleAxisd(d[5], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(d[4], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(d[3], Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  return delta * shape.X_PH_design;
}

// Residuals predicted − measured of the valid rays; a ray that misses the
// model where the sensor saw a target counts as reaching the range limit,
// so that the fit is pushed towards poses in which the ray hits.
int Residuals(const models::CameraPlatformDesign& design, const models::HeadShape& shape,
              const std::array<double, 7>& ranges, const std::array<bool, 7>& valid,
              const Pose6& d, double max_range, RangeVector* r) {
  const std::array<double, 7> predicted = PredictRanges(design, shape, d, max_range);
  int n = 0;
  for (size_t i = 0; i < 7; ++i) n += valid[i] ? 1 : 0;
  r->resize(n);
  n = 0;
  for (size_t i = 0; i < 7; ++i) {
    if (!valid[i]) continue;
    const double p = std::isfinite(predicted[i]) ? predicted[i] : max_range;
    (*r)[n++] = p - ranges[i];
  }
  return n;
}

}  // namespace

bool HeadFitOptions::IsValid(std::string* why) const {
  if (!(max_range_m > 0.0)) {
    *why = "max_range_m must be > 0";
    return false;
  }
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  if (!(consistent_rms_m > 0.0)) {
    *why = "consistent_rms_m must be > 0";
    return false;
  }
  return true;
}

std::array<double, 7> PredictRanges(const models::CameraPlatformDesign& design,
                                    const models::HeadShape& shape, const Pose6& displacement,
                                    double max_range_m) {
  const Eigen::Isometry3d X_PH = HeadInPlatform(shape, displacement);
  std::array<double, 7> r{};
  for (size_t i = 0; i < 7; ++i) {
    const models::TofMount& s = design.sensors[i];
    r[i] = models::RayToHead(shape, X_PH, s.p_PS, s.ray_P, max_range_m);
  }
  return r;
}

Pose6 DesignPose(const models::CameraPlatformDesign& design, const models::HeadShape& shape,
                 double max_range_m) {
  return PoseFromRanges(design, PredictRanges(design, shape, Pose6::Zero(), max_range_m));
}

HeadFit FitHeadPose(const models::CameraPlatformDesign& design, const models::HeadShape& shape,
                    const std::array<double, 7>& ranges_m, const std::array<bool, 7>& valid,
                    const Pose6& start, const HeadFitOptions& options) {
  HeadFit fit;
  const double max_range = options.max_range_m;
  RangeVector r;
  RangeVector r_try;
  RangeJacobian J;
  Pose6 d = start;
  const int n = Residuals(design, shape, ranges_m, valid, d, max_range, &r);
  fit.rays = n;
  J.resize(n, 6);
  double cost = r.squaredNorm();
  // Levenberg–Marquardt with a forward-difference Jacobian: the ranges are
  // piecewise smooth (a ray crossing an edge jumps), and 1 µm / 1 µrad
  // steps resolve the smooth pieces far below the sensors' 1 mm steps.
  double lambda = 1e-3;
  constexpr double kStep = 1e-6;
  bool converged = false;
  for (int it = 0; it < options.max_iterations && n >= 6 && !converged; ++it) {
    for (int k = 0; k < 6; ++k) {
      Pose6 dk = d;
      dk[k] += kStep;
      Residuals(design, shape, ranges_m, valid, dk, max_range, &r_try);
      J.col(k) = (r_try - r) / kStep;
    }
    const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
    const Pose6 g = J.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Eigen::Matrix<double, 6, 6> A = JtJ;
      A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-9).matrix();
      const Pose6 step = -A.ldlt().solve(g);
      const Pose6 d_try = d + step;
      Residuals(design, shape, ranges_m, valid, d_try, max_range, &r_try);
      const double c = r_try.squaredNorm();
      if (c < cost) {
        converged = step.norm() < 1e-9;
        d = d_try;
        r = r_try;
        cost = c;
        lambda = std::max(lambda / 10.0, 1e-9);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  fit.displacement = d;
  fit.pose = DesignPose(design, shape, max_range) + d;
  fit.residual_rms_m = n > 0 ? std::sqrt(cost / n) : std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_PH = HeadInPlatform(shape, d);
  fit.on_plates = true;
  for (size_t i = 0; i < 7; ++i) {
    if (!valid[i]) continue;
    const models::TofMount& s = design.sensors[i];
    const models::HeadHit hit = models::CastRayAtHead(shape, X_PH, s.p_PS, s.ray_P, max_range);
    fit.on_plates = fit.on_plates && hit.part == 1 + shape.sensor_plate[i];
  }
  fit.consistent =
      n == 7 && fit.on_plates && fit.residual_rms_m <= options.consistent_rms_m;
  return fit;
}

HeadPoseEstimator::HeadPoseEstimator(const models::CameraPlatformDesign& design,
                                     models::HeadShape shape, HeadFitOptions options)
    : design_(design), shape_(std::move(shape)), options_(options) {
  design_pose_ = DesignPose(design_, shape_, options_.max_range_m);
}

HeadFit HeadPoseEstimator::Fit(const std::array<double, 7>& ranges_m,
                               const std::array<bool, 7>& valid) const {
  // From the last consistent pose first: the head moves a few degrees
  // between samples, and far from the design pose seven ranges can admit a
  // second exact pose (6° of pitch off from about 20° of turn), which continuity
  // rules out. Without one, or when that fit fails, from the formulas'
  // pose, which is accurate near the design pose, where tracking starts.
  HeadFit best;
  best.residual_rms_m = std::numeric_limits<double>::infinity();
  if (have_last_) best = FitHeadPose(design_, shape_, ranges_m, valid, last_, options_);
  if (!best.consistent) {
    const Pose6 flat = PoseFromRanges(design_, ranges_m) - design_pose_;
    const HeadFit from_flat = FitHeadPose(design_, shape_, ranges_m, valid,
                                          flat.allFinite() ? flat : Pose6::Zero(), options_);
    if (from_flat.consistent || from_flat.residual_rms_m < best.residual_rms_m) best = from_flat;
  }
  return best;
}

void HeadPoseEstimator::Accept(const HeadFit& fit) {
  last_ = fit.displacement;
  have_last_ = true;
}

HeadFit HeadPoseEstimator::Estimate(const std::array<double, 7>& ranges_m,
                                    const std::array<bool, 7>& valid) {
  const HeadFit fit = Fit(ranges_m, valid);
  if (fit.consistent) Accept(fit);
  return fit;
}

}  // namespace testbed::control
