#pragma once
// Rigid-body inertias in and out of a MuJoCo model (MuJoCo keeps principal
// moments and the orientation of the principal axes). Part of the MuJoCo
// adapter: the simulated world injects with it, a controller's nominal model
// mounts a known payload with it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "models/dynamics/rigid_body.h"

namespace testbed::sim {

// The plain data (models/dynamics/rigid_body.h), by the names the world's
// code uses.
using models::BodyInertia;
using models::CombineWithPayload;
using models::Payload;

/// The model's current inertia of `body` (MuJoCo stores it as principal
/// moments and the orientation of the principal axes).
BodyInertia ReadBodyInertia(const mjModel* m, int body);
/// Writes `inertia` into the model (principal moments and axes by an
/// eigen-decomposition). Throws std::invalid_argument for a non-positive mass
/// or a tensor that is not positive definite.
void WriteBodyInertia(mjModel* m, int body, const BodyInertia& inertia);

}  // namespace testbed::sim
