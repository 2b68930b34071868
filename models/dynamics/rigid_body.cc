#include "models/dynamics/rigid_body.h"

namespace testbed::models {
namespace {

// Inertia of a point mass at offset d about the reference point.
Eigen::Matrix3d Steiner(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

BodyInertia CombineWithPayload(const BodyInertia& link, const Payload& payload,
                               const Eigen::Isometry3d& X_LF) {
  if (payload.mass_kg <= 0.0) return link;
  const Eigen::Vector3d com_payload = X_LF * payload.com_F_m;
  BodyInertia out;
  out.mass_kg = link.mass_kg + payload.mass_kg;
  out.com_m = (link.mass_kg * link.com_m + payload.mass_kg * com_payload) / out.mass_kg;
  const Eigen::Matrix3d I_payload =
      X_LF.linear() * payload.inertia_F_kgm2 * X_LF.linear().transpose();
  out.inertia_kgm2 = link.inertia_kgm2 + Steiner(link.mass_kg, link.com_m - out.com_m) + I_payload +
                     Steiner(payload.mass_kg, com_payload - out.com_m);
  return out;
}

}  // namespace testbed::models
