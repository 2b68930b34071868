#pragma once
// Rigid-body inertias in and out of a MuJoCo model (MuJoCo keeps principal
// moments and the orientation of the principal axes), and a payload merged
// into a body. Part of the MuJoCo adapter: the simulated world injects with
// it, a controller's nominal model mounts a known payload with it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace testbed::sim {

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

/// The model's current inertia of `body` (MuJoCo stores it as principal
/// moments and the orientation of the principal axes).
BodyInertia ReadBodyInertia(const mjModel* m, int body);
/// Writes `inertia` into the model (principal moments and axes by an
/// eigen-decomposition). Throws std::invalid_argument for a non-positive mass
/// or a tensor that is not positive definite.
void WriteBodyInertia(mjModel* m, int body, const BodyInertia& inertia);
/// The rigid union of `link` and `payload`, whose flange frame is X_LF in
/// the link frame (parallel-axis theorem).
BodyInertia CombineWithPayload(const BodyInertia& link, const Payload& payload,
                               const Eigen::Isometry3d& X_LF);

}  // namespace testbed::sim
