#pragma once
// Rigid-body inertias and payloads as plain data, shared by the simulated
// world (which injects them into MuJoCo), the controllers' nominal models
// and the estimators (an elastostatic calibration's load model): Eigen only.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace testbed::models {

/// Mass, centre of mass and rotational inertia (about the COM) of one rigid
/// body, both in the body's own frame.
struct BodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
};

/// A rigid load mounted on the flange; COM and inertia in the flange frame.
struct Payload {
  double mass_kg = 0.0;
  Eigen::Vector3d com_F_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_F_kgm2 = Eigen::Matrix3d::Zero();  ///< about its COM
};

/// The rigid union of `link` and `payload`, whose flange frame is X_LF in
/// the link frame (parallel-axis theorem).
BodyInertia CombineWithPayload(const BodyInertia& link, const Payload& payload,
                               const Eigen::Isometry3d& X_LF);

}  // namespace testbed::models
