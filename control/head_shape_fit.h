#pragma once
// The head's pose from the seven ToF ranges by fitting the head's surface
// model (models/kinematics/head_shape.h) instead of the §2.7 flat-surface
// formulas: the pose that makes the rays cast at the model reproduce the
// measured ranges, by Levenberg–Marquardt on the six pose coordinates. The
// formulas hold while every ray stays on its plate and the angles are small;
// a head turning faster than the platform follows tilts the plates by 20°
// and more, moves rays onto other faces, and the formulas then report a
// pose tens of degrees from the truth that still looks plausible. The fit
// knows which face each ray meets, and its residual says when no pose
// explains the ranges (seven ranges, six unknowns: one degree of freedom
// to check with, in y, which both side pairs see).
//
// What it cannot do: x, z and the pitch rest on three rays only (the front
// pair and the extrusion sensor), and from about 20° of turn on they admit
// a second exact pose some 6° of pitch away, on the plates and with zero
// residual (tests/control/head_shape_fit_test.cc). So the controller's
// default (pose_model flat_checked) keeps the formulas' pose and uses the
// fit to judge each sample; its own pose is the head_shape option.
//
// The pose is reported in the formulas' coordinates, so it can replace
// them: PoseFromRanges at the design pose plus the displacement (x, y, z,
// θ, ψ, φ) of X_PH = T(x, y, z) · Rz(φ) Ry(ψ) Rx(θ) · X_PH_design, i.e. the
// head turned about the platform's origin (the centre of the semicircle,
// in the plates' plane) and moved: there a rotation moves no plate along
// its normal to first order, so the sensors' angle noise (3–6° per sample,
// Table 4.1) does not leak into the position, as it would about the
// skull's centre (0.09 m · 0.09 rad = 8 mm). The platform's own velocity,
// taken at that origin, is what the observer subtracts axis by axis.

#include <array>
#include <string>

#include "control/tof_pose.h"
#include "models/kinematics/camera_platform.h"
#include "models/kinematics/head_shape.h"

namespace testbed::control {

struct HeadFitOptions {
  double max_range_m = 0.150;  ///< the sensors' range: farther is no target
  int max_iterations = 20;
  /// The RMS range residual (m) above which no pose explains the ranges.
  /// The sensors' noise (≈ 1.1 mm each, 1 mm steps) leaves one redundant
  /// range: the RMS of a consistent fit is about 1.1·√(1/7) ≈ 0.4 mm, and
  /// 99.9 % of χ²(1) is 10.8 σ², an RMS of 1.24 σ ≈ 1.4 mm.
  double consistent_rms_m = 0.0015;

  bool IsValid(std::string* why) const;
};

struct HeadFit {
  Pose6 pose = Pose6::Zero();       ///< in PoseFromRanges' coordinates
  Pose6 displacement = Pose6::Zero();  ///< (x, y, z, θ, ψ, φ), see above
  double residual_rms_m = 0.0;
  int rays = 0;  ///< valid ranges used
  /// Every valid ray meets its own plate at the fitted pose. Off its plate a
  /// ray meets the skull or another plate, where the model is least like a
  /// real head and other poses explain the ranges as well.
  bool on_plates = false;
  /// All seven rays valid and on their plates, and the residual within
  /// consistent_rms_m: some pose explains the sample (see above for why it
  /// need not be the only one).
  bool consistent = false;
};

/// The ranges the sensors would read with the head displaced by
/// `displacement` from its design pose (+∞: no target).
std::array<double, 7> PredictRanges(const models::CameraPlatformDesign& design,
                                    const models::HeadShape& shape, const Pose6& displacement,
                                    double max_range_m);

/// PoseFromRanges at the head's design pose: the origin of the fit's poses.
Pose6 DesignPose(const models::CameraPlatformDesign& design, const models::HeadShape& shape,
                 double max_range_m);

/// Fits the displacement from `start` to the ranges of the sensors marked
/// valid. Fewer than six valid ranges cannot fix six coordinates: the
/// result is then not consistent.
HeadFit FitHeadPose(const models::CameraPlatformDesign& design, const models::HeadShape& shape,
                    const std::array<double, 7>& ranges_m, const std::array<bool, 7>& valid,
                    const Pose6& start, const HeadFitOptions& options);

/// The fit as the controller runs it on every new sample: from the last
/// consistent fit (continuity), else from the flat formulas' pose.
class HeadPoseEstimator {
 public:
  HeadPoseEstimator(const models::CameraPlatformDesign& design, models::HeadShape shape,
                    HeadFitOptions options);
  /// Fits without remembering: Accept() a fit to continue from it.
  HeadFit Fit(const std::array<double, 7>& ranges_m, const std::array<bool, 7>& valid) const;
  void Accept(const HeadFit& fit);
  /// Fit, then Accept if consistent.
  HeadFit Estimate(const std::array<double, 7>& ranges_m, const std::array<bool, 7>& valid);
  void Reset() { have_last_ = false; }

 private:
  models::CameraPlatformDesign design_;
  models::HeadShape shape_;
  HeadFitOptions options_;
  Pose6 design_pose_;
  Pose6 last_ = Pose6::Zero();
  bool have_last_ = false;
};

}  // namespace testbed::control
