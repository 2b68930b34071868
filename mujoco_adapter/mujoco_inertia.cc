#include "mujoco_adapter/mujoco_inertia.h"

#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace testbed::sim {
BodyInertia ReadBodyInertia(const mjModel* m, int body) {
  BodyInertia out;
  out.mass_kg = m->body_mass[body];
  out.com_m = Eigen::Vector3d(m->body_ipos[3 * body], m->body_ipos[3 * body + 1],
                              m->body_ipos[3 * body + 2]);
  const mjtNum* q = m->body_iquat + 4 * body;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d principal(m->body_inertia[3 * body], m->body_inertia[3 * body + 1],
                                  m->body_inertia[3 * body + 2]);
  out.inertia_kgm2 = R * principal.asDiagonal() * R.transpose();
  return out;
}

void WriteBodyInertia(mjModel* m, int body, const BodyInertia& inertia) {
  if (!(inertia.mass_kg > 0.0)) {
    throw std::invalid_argument("body mass must be positive, got " +
                                std::to_string(inertia.mass_kg) + " kg");
  }
  const Eigen::Matrix3d I = 0.5 * (inertia.inertia_kgm2 + inertia.inertia_kgm2.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0)) {
    throw std::invalid_argument("body inertia must be positive definite");
  }
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);  // a rotation, not a reflection
  const Eigen::Quaterniond q(R);
  m->body_mass[body] = inertia.mass_kg;
  for (int i = 0; i < 3; ++i) {
    m->body_ipos[3 * body + i] = inertia.com_m[i];
    m->body_inertia[3 * body + i] = eig.eigenvalues()[i];
  }
  m->body_iquat[4 * body] = q.w();
  m->body_iquat[4 * body + 1] = q.x();
  m->body_iquat[4 * body + 2] = q.y();
  m->body_iquat[4 * body + 3] = q.z();
}

}  // namespace testbed::sim
