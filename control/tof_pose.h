#pragma once
// Pose of the head relative to the camera platform from the seven ToF ranges
// (seed 004 §2.7): translations in the semicircle plane from the in-plane
// sensors, the translation normal to it as a·sin α from the extrusion
// sensor, and each rotation from a sensor pair, θ = arctan((a − b)/y)
// (eq. 2.37; the head is taken as flat between the two sensors of a pair).

#include <Eigen/Core>
#include <array>

#include "models/kinematics/camera_platform.h"

namespace testbed::control {

/// The thesis's six measured quantities in the platform frame P: x, y, z of
/// the head surface (m, up to constant offsets that the reference absorbs)
/// and θ, ψ, φ about x, y, z (rad).
using Pose6 = Eigen::Matrix<double, 6, 1>;

/// Seed 004 Table 4.1: standard deviations of x, y, z (m) and θ, ψ, φ (rad)
/// measured at rest; the median filter's σ.
Pose6 Table41Sigma();

/// Evaluates the §2.7 formulas for the platform's sensor layout
/// (models::CameraPlatformDesign documents which sensor is which):
///   x = R − (d0 + d1)/2,  ψ = arctan((d1 − d0)/s_front)
///   y = ((d4 + d5) − (d2 + d3))/4  (the two side pairs face opposite sides)
///   θ = arctan((d2 − d3)/s_side),  φ = arctan((d4 − d5)/s_yaw)
///   z = z_6 − d6·sin α
/// Ranges in m. The formulas are exact for flat surfaces normal to the rays
/// at the reference and first-order accurate for small rotations.
Pose6 PoseFromRanges(const models::CameraPlatformDesign& design,
                     const std::array<double, 7>& ranges_m);

}  // namespace testbed::control
